// solver.stop_after_drop ends a run once the specimen has failed, not on the load's swing in
// the first stress waves. The oracle is the rule itself, replayed on the run's own history:
// the run must end at the first sampled row where bonds have broken and the load is under
// stop_after_drop times its peak so far, and not at an earlier row where only the load rule holds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "cli_support.hpp"
#include "h5_compare.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

namespace {

// A small beam in three-point bending: the load at the loader rises, then falls to under 30 %
// of that first peak as the stress wave spreads along the beam, long before any bond breaks.
const std::string kBeam = R"(name: stop_after_drop
bodies:
  - shape: box
    min: [0, 0, 0]
    max: [200 mm, 20 mm, 20 mm]
    spacing: 5 mm
regions:
  - name: pin
    min: [10 mm, 0, 0]
    max: [15 mm, 20 mm, 5 mm]
  - name: roller
    min: [185 mm, 0, 0]
    max: [190 mm, 20 mm, 5 mm]
  - name: loader
    min: [95 mm, 0, 15 mm]
    max: [105 mm, 20 mm, 20 mm]
conditions:
  - region: pin
    kind: fixed
  - region: roller
    kind: fixed
    components: z
  - region: loader
    kind: velocity
    components: z
    velocity: [0, 0, -0.05 m/s]
    ramp_time: 0.1 ms
solver:
  end_time: 20 ms
  stop_after_drop: 0.3
output:
  history_every: 5
  snapshots: 0
analysis:
  kind: bending
  region: loader
  span: 175 mm
  width: 20 mm
  height: 20 mm
)";

constexpr double kEndTime = 20e-3, kDrop = 0.3;

}  // namespace

TEST(StopAfterDrop, EndsAtTheFirstSampleWhereBondsHaveBrokenAndTheLoadHasFallen) {
  const auto out = fresh_dir("stop");
  const Outcome o = run_periship("run " + write_case("stop_after_drop", kBeam).string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const H5Contents h = read_all_datasets((out / "results.h5").string());
  const auto& load = h.at("history/loads/load_N");
  const auto& broken = h.at("history/loads/broken_bond_fraction");
  const auto& time = h.at("history/loads/time_s");
  ASSERT_GT(load.size(), 10u);
  // Replay the rule on every sampled row (the run samples and decides on the same rows).
  double peak = 0.0;
  std::size_t stop_row = load.size(), swing_row = load.size();
  for (std::size_t r = 0; r < load.size(); ++r) {
    peak = std::max(peak, load[r]);
    const bool fallen = peak > 0.0 && load[r] < kDrop * peak;
    if (fallen && broken[r] == 0.0 && swing_row == load.size()) swing_row = r;
    if (fallen && broken[r] > 0.0) {
      stop_row = r;
      break;
    }
  }
  ASSERT_LT(stop_row, load.size()) << "the run never met its stop condition";
  EXPECT_EQ(stop_row, load.size() - 1) << "the run went on past the row where it should have stopped";
  // The swing: an earlier row meets the load rule with no bond broken, so a stop on the load
  // alone would have ended the run there.
  EXPECT_LT(swing_row, stop_row) << "the case no longer tests the fracture condition";
  // It ended early: at the stop row, well before end_time (4.5 ms of 20 ms measured).
  EXPECT_LT(time.back(), 0.5 * kEndTime);
  EXPECT_EQ(summary_value(out, "sim_time_s"), time.back());
  EXPECT_GT(summary_value(out, "damage_fraction"), 0.0);
}

TEST(StopAfterDrop, WithoutItTheSameBeamRunsToItsEndTime) {
  // The negative control: the same case with stop_after_drop 0 (off) is not stopped by its
  // load drop; it runs to end_time (shortened here to 6 ms, past the stop above).
  const auto out = fresh_dir("stop_off");
  const Outcome o = run_periship("run " + write_case("stop_after_drop_off", kBeam).string() + " --out " + out.string() +
                                 " --quiet --set solver.stop_after_drop=0 --set solver.end_time=6ms");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double dt = summary_value(out, "time_step_s");
  EXPECT_EQ(summary_value(out, "steps"), std::ceil(6e-3 / dt - 1e-9));
  EXPECT_GT(summary_value(out, "damage_fraction"), 0.0) << "the beam must have broken within the shortened run";
}
