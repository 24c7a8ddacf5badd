// A field that never ends (field/floe_recycler.hpp) in a coupled run: past the channel's end
// the bow still sails into the channel's field, the ice's impulse and energy balances hold with
// what the recycled floes take out, runs repeat bitwise on other thread counts (and resume
// bitwise: test_resume.cpp), and `check` refuses a channel too short to recycle.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cli_support.hpp"
#include "h5_compare.hpp"
#include "impulse_balance.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

namespace {

const std::string kEndless = source_path("cases/coupling/endless_transit.yaml");

// Points of a snapshot's positions (x, y, z per point) with x in [lo, lo + width).
std::size_t points_in_strip(const std::vector<double>& xyz, double lo, double width) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < xyz.size(); i += 3) n += xyz[i] >= lo && xyz[i] < lo + width;
  return n;
}

}  // namespace

// The 4 m hull (bow at x + 2 m) sails 16 m through a 16 m channel (x from 2.1 m): from 18.1 m
// on it meets recycled floes only.
TEST(EndlessField, AheadOfTheBowTheFieldIsTheChannelsAgainAndTheIcesBalancesHold) {
  const auto out = fresh_dir("endless_transit");
  const Outcome o = run_periship("run " + kEndless + " --out " + out.string() +
                                 " --quiet --set solver.end_time=8s --set output.history_every=1");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const H5Contents h5 = read_all_datasets((out / "results.h5").string());
  // A floe counts as struck once each time it comes back (measured 16 + 1 of 29 + 16).
  EXPECT_LE(summary_value(out, "hull_floe_contacts.floes_struck"),
            summary_value(out, "recycling.floes") + summary_value(out, "recycling.floes_recycled"));
  // The floes of the channel's first half or so are back ahead (measured 16 of 29).
  EXPECT_GE(summary_value(out, "recycling.floes_recycled"), 0.4 * summary_value(out, "recycling.floes"));
  // Ahead of the bow, from the landing line (2 m: two mean floe sizes) to 8 m, the field holds
  // the points of the built field's strip at the same place less whole periods (16 m): the floes
  // come back in their built shapes. Measured 173, 178, 173 against 171, 175, 171 at 4, 8 and
  // 12 s (floes the bow pushed on); 5 %.
  const std::vector<double>& built = h5.at("snapshots/000000/position");
  for (const char* snap : {"000001", "000002", "000003"}) {
    const std::string group = std::string("snapshots/") + snap;
    ASSERT_TRUE(h5.count(group + "/position")) << group;
    const double lo = h5.at(group + "/hull_translation")[0] + 2.0 + 2.0;  // the bow's x + 2 m
    const double periods = std::floor((lo - 2.1) / 16.0);
    const std::size_t expected = points_in_strip(built, lo - periods * 16.0, 6.0) +
                                 points_in_strip(built, lo - (periods + 1) * 16.0, 6.0);
    const std::size_t now = points_in_strip(h5.at(group + "/position"), lo, 6.0);
    EXPECT_NEAR(static_cast<double>(now), static_cast<double>(expected), 0.05 * static_cast<double>(expected)) << group;
    // Negative control: at 8 s the strip (from 19.7 m) lies wholly past the channel's end.
    if (std::string(snap) == "000003") {
      EXPECT_GT(expected, 100u) << "the strip must hold ice to compare";
    }
  }
  // The ice's momentum changes by the hull's and the water's impulses plus what the recycled
  // floes took out, at round-off (measured as for the rubble transit); 1e-12 of the gross.
  const ImpulseBalance b = impulse_balance(h5, summary_value(out, "time_step_s"));
  ASSERT_GT(b.rows, 100000u) << "a history row at every step";
  for (int a = 0; a < 3; ++a) EXPECT_LE(b.worst[a], 1e-12 * b.scale) << "axis " << a;
  // Negative control: the floes took out 324 kg m/s along x (measured).
  EXPECT_GT(std::abs(history_column(h5, "coupled", "recycled_momentum_x_kg_m_per_s").back()), 100.0);
  // Energy: the residual is the step's error at the fracture events (measured 9.3 %, 4.2 % at
  // half the step); 20 %. The floes took out 1.6 kJ, 52 % of the residual's scale: unbooked,
  // the residual would be far beyond the tolerance.
  const double relative = summary_value(out, "ledger.energy_residual_relative");
  EXPECT_LT(relative, 0.2);
  const double scale = std::abs(summary_value(out, "ledger.energy_residual_J")) / relative;
  EXPECT_GT(summary_value(out, "ledger.recycled_J"), 0.4 * scale);
}

TEST(EndlessField, ARunIsBitwiseTheSameOnOneAndTwoThreadsWithSleepingFloes) {
  const std::string args = "run " + kEndless + " --quiet --set solver.end_time=4s --set sleeping.enabled=true" +
                           " --set sleeping.check_every=20";
  const auto one = fresh_dir("endless_1"), three = fresh_dir("endless_2");
  ASSERT_EQ(run_periship(args + " --out " + one.string() + " --threads 1").exit_code, 0);
  ASSERT_EQ(run_periship(args + " --out " + three.string() + " --threads 2").exit_code, 0);
  const H5Contents a = read_all_datasets((one / "results.h5").string()), b = read_all_datasets((three / "results.h5").string());
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [dataset, values] : a) EXPECT_TRUE(b.count(dataset) && values == b.at(dataset)) << dataset << " differs";
  EXPECT_GE(summary_value(one, "recycling.floes_recycled"), 1.0);
  EXPECT_GE(summary_value(one, "sleeping.sleeps"), 1.0);
}

TEST(EndlessField, CheckRefusesAChannelTooShortAFieldWithoutAShipAndABowStartingInIt) {
  // 16 m hold the 4 m hull, 0.5 m behind it and four floe sizes (1 m each); 8 m do not.
  const auto dir = fresh_dir("endless_short");
  Outcome o = run_periship("run " + kEndless + " --out " + dir.string() + " --set bodies[0].channel.length=8m");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("key 'bodies[0].recycle_behind'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("accepted: a channel of at least 8.5 m"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir)) << "nothing is written for bad input";
  o = run_periship("check " + source_path("cases/rubble/small_field.yaml") + " --set bodies[0].recycle_behind=1m");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("the case needs a ship"), std::string::npos) << o.output;
  // A bow that starts in the channel (at 3 m, the channel from 2.1 m) would cut a hole that
  // comes back every period.
  o = run_periship("check " + kEndless + " --set ship.start_x=1m");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("accepted: ship.start_x <= 0.1 m"), std::string::npos) << o.output;
  EXPECT_EQ(run_periship("check " + kEndless).exit_code, 0);
}
