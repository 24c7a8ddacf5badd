// The hard cases of issue 8 (cases/hard, ctest -L hard): each runs to its end and stays
// physically sane. Oracles: exit code 0 (the run guard stops NaN, runaway speeds and energy
// growth with exit 3); the fastest ice point under 5 U + 2 m/s, U the ship's speed (a floe
// struck by a rigid bow at U leaves at up to 2 U, and small fragments broken off fly faster:
// measured up to 4.8 U at dx = 0.125 m; an explosion reaches hundreds of m/s); the
// energy balance within 15 % of the work put in (E + fracture - E0 - W, measured 2-6 %);
// the deepest hull contact inside the contact radius r_sh (no point crosses the hull's
// surface); the damage fraction finite and in [0, 1]. Three of them run again with sleeping
// floes (issue 7) woken only 0.5 m from the hull: the same checks, and floes must sleep.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/cli_support.hpp"

using namespace periship::test;

namespace {

class HardCase : public ::testing::TestWithParam<std::string> {};

TEST_P(HardCase, StaysStableAndPhysical) {
  const std::string param = GetParam();
  const bool sleeping = param.ends_with("_sleeping");
  const std::string name = sleeping ? param.substr(0, param.size() - 9) : param;
  const std::string extra = sleeping ? " --set sleeping.enabled=true --set sleeping.activation_distance=0.5m" : "";
  const auto dir = fresh_dir("hard_" + param);
  const Outcome o =
      run_periship("run " + source_path("cases/hard/" + name + ".yaml") + extra + " --out " + dir.string() + " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double ship_speed = std::abs(summary_value(dir, "final_speed_m_per_s"));
  const double fastest = summary_value(dir, "max_point_speed_m_per_s");
  EXPECT_TRUE(std::isfinite(fastest));
  EXPECT_LT(fastest, 5.0 * ship_speed + 2.0) << "ship at " << ship_speed << " m/s";
  const double residual = summary_value(dir, "energy_residual_J"), work = summary_value(dir, "work_magnitude_J");
  const double initial = summary_value(dir, "initial_energy_J");
  EXPECT_TRUE(std::isfinite(residual));
  EXPECT_LT(std::abs(residual), 0.15 * work + 1e-3 * std::abs(initial)) << "work put in " << work << " J";
  EXPECT_LT(summary_value(dir, "max_penetration_m"), summary_value(dir, "hull_contact_radius_m"));
  const double damage = summary_value(dir, "damage_fraction");
  EXPECT_TRUE(std::isfinite(damage));
  EXPECT_GE(damage, 0.0);
  EXPECT_LE(damage, 1.0);
  EXPECT_GT(summary_value(dir, "ice_force_peak_N.total"), 0.0) << "the case must bring hull and ice into contact";
  if (sleeping) {
    EXPECT_GE(summary_value(dir, "sleeps"), 1.0) << "floes must sleep for the variant to test them";
  }
  if (name == "overlap_start") {
    // How the overlap was resolved: the points the bow started inside were cut away (said on
    // stderr and counted), and none is inside the hull at the end.
    EXPECT_GT(summary_value(dir, "points_cut_by_hull"), 0.0);
    EXPECT_NE(o.output.find("the hull starts inside the ice"), std::string::npos) << o.output;
    EXPECT_LT(summary_value(dir, "final_max_penetration_m"), summary_value(dir, "hull_contact_radius_m"));
  }
}

INSTANTIATE_TEST_SUITE_P(Issue8, HardCase,
                         ::testing::Values("fast_dense", "large_floes", "finest_spacing", "overlap_start", "stiff_contact",
                                           "thin_ice", "pile_up", "thrust_step", "fast_dense_sleeping", "pile_up_sleeping",
                                           "thrust_step_sleeping"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
