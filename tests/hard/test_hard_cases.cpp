// The hard cases (cases/hard, ctest -L hard): each runs to its end and stays physically sane.
// Oracles: exit code 0 (the run guard stops NaN, runaway speeds and energy growth with exit
// 3); the fastest ice point under 5 U + 2 m/s, U the ship's speed (a floe struck by a rigid
// bow at U leaves at up to 2 U, and small fragments broken off fly faster); the energy
// balance E + fracture - E0 - W against the work put in; the deepest hull contact inside the
// contact radius r_sh (no point crosses the hull's surface); the damage fraction finite and
// in [0, 1]. Three of them run again with sleeping floes woken only 0.5 m from the hull: the
// same checks, and floes must sleep. The measured figures below are of the 11 runs' summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run/cli_support.hpp"

using namespace periship::test;

namespace {

class HardCase : public ::testing::TestWithParam<std::string> {};

TEST_P(HardCase, StaysStableAndPhysical) {
  const std::string param = GetParam();
  const bool sleeping = param.ends_with("_sleeping");
  const std::string name = sleeping ? param.substr(0, param.size() - 9) : param;
  const std::string extra = sleeping ? " --set sleeping.enabled=true --set sleeping.activation_distance=0.5m" : "";
  const auto dir = fresh_dir("hard_" + param);
  const Outcome o = run_periship("run " + source_path("cases/hard/" + name + ".yaml") + extra + " --out " + dir.string() +
                                 " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double ship_speed = std::abs(summary_value(dir, "final_speed_m_per_s"));
  const double fastest = summary_value(dir, "max_point_speed_m_per_s");
  EXPECT_TRUE(std::isfinite(fastest));
  // measured 0.44 U (thrust_step) to 4.7 U (finest_spacing, fragments of dx = 0.125 m), at
  // most 0.75 of the bound; an explosion reaches hundreds of m/s, far beyond it
  EXPECT_LT(fastest, 5.0 * ship_speed + 2.0) << "ship at " << ship_speed << " m/s";
  const double residual = summary_value(dir, "energy_residual_J"), work = summary_value(dir, "work_magnitude_J");
  const double initial = summary_value(dir, "initial_energy_J");
  EXPECT_TRUE(std::isfinite(residual));
  // |residual| / W measured 1.4 % (stiff_contact) to 4.3 % (thrust_step), the sleeping variants
  // within 0.24 points of their full runs: the step's error (the cases have no contact damping or
  // friction); 10 % (2.3x the worst) leaves room for a fracture path that differs with rounding
  EXPECT_LT(std::abs(residual), 0.10 * work + 1e-3 * std::abs(initial)) << "work put in " << work << " J";
  // The physical limit (a point at r_sh inside the contact radius touches the hull's surface);
  // measured worst 0.016 r_sh (finest_spacing), 0.0007 r_sh for stiff_contact
  EXPECT_LT(summary_value(dir, "max_penetration_m"), summary_value(dir, "hull_contact_radius_m"));
  const double damage = summary_value(dir, "damage_fraction");
  EXPECT_TRUE(std::isfinite(damage));
  // A fraction, by definition in [0, 1]; measured 1.1 % (large_floes) to 4.8 % (pile_up):
  // every case breaks ice, so above 0, and far below 1 (an exploding lattice breaks it all)
  EXPECT_GT(damage, 0.0);
  EXPECT_LE(damage, 1.0);
  // measured 6.6e4 N (thin_ice) to 5.7e5 N (fast_dense): hull and ice did meet
  EXPECT_GT(summary_value(dir, "ice_force_peak_N.total"), 0.0) << "the case must bring hull and ice into contact";
  if (sleeping) {
    // measured 10 to 16 floes put to sleep
    EXPECT_GE(summary_value(dir, "sleeps"), 1.0) << "floes must sleep for the variant to test them";
  }
  if (name == "overlap_start") {
    // How the overlap was resolved: the points the bow started inside were cut away (said on
    // stderr and counted), and none is inside the hull at the end.
    EXPECT_GT(summary_value(dir, "points_cut_by_hull"), 0.0);  // measured 12 points
    EXPECT_NE(o.output.find("the hull starts inside the ice"), std::string::npos) << o.output;
    // measured 0 (no point in contact at the end): none is left inside
    EXPECT_LT(summary_value(dir, "final_max_penetration_m"), summary_value(dir, "hull_contact_radius_m"));
  }
}

INSTANTIATE_TEST_SUITE_P(Hard, HardCase,
                         ::testing::Values("fast_dense", "large_floes", "finest_spacing", "overlap_start", "stiff_contact",
                                           "thin_ice", "pile_up", "thrust_step", "fast_dense_sleeping", "pile_up_sleeping",
                                           "thrust_step_sleeping"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
