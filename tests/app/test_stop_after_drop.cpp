// solver.stop_after_drop ends a run once the specimen has failed, not on the load's swing in
// the first stress waves.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"
#include "temp_files.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

TEST(StopAfterDrop, WaitsForFracture) {
  // A small beam in three-point bending: the load at the loader rises, then falls to under
  // 30 % of that first peak as the stress wave spreads along the beam, long before any bond
  // breaks (before the fix the run stopped there, after 155 steps with no damage).
  const auto file = periship::test::temp_path("periship_case_stop_", "case.yaml");
  std::ofstream(file) << R"(name: stop_after_drop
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
 const auto out = fresh_dir("stop");
  const Outcome o = run_periship("run " + file.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::stringstream text;
  text << std::ifstream(out / "summary.json").rdbuf();
  const std::string s = text.str();
  const double damage = std::stod(s.substr(s.find("\"damage_fraction\":") + 18));
  EXPECT_GT(damage, 0.0) << s;  // it ran until bonds broke
}
