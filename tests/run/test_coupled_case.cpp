// Coupled ship-ice runs through the command line: a prescribed-speed ship through a small
// rubble field, where the ice's momentum must be the hull's impulse plus the water's, and the
// exchange case, where the Wigley stem splits the floe it strikes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cli_support.hpp"
#include "impulse_balance.hpp"
#include "tolerance.hpp"

using namespace periship::test;

namespace {

// Every dataset of results.h5 finite (no NaN or infinity anywhere in the histories).
void expect_all_finite(const H5Contents& h5) {
  ASSERT_FALSE(h5.empty());
  for (const auto& [name, values] : h5)
    for (const double x : values) ASSERT_TRUE(std::isfinite(x)) << name;
}

// Runs bow_pushes_floe.yaml with a history row at every step; `sets` adds --set options.
H5Contents run_bow_case(const std::filesystem::path& out, const std::string& sets) {
  const Outcome o = run_periship("run " + source_path("cases/coupling/bow_pushes_floe.yaml") + " --out " + out.string() +
                                 " --quiet --set output.history_every=1" + sets);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  return read_all_datasets((out / "results.h5").string());
}

// The history row at which the bow's first strike ends: the first row without contact after the first with.
std::size_t end_of_first_strike(const H5Contents& h5) {
  const auto n = history_column(h5, "ice_load", "contact_points");
  const auto first = std::find_if(n.begin(), n.end(), [](double c) { return c > 0; });
  return static_cast<std::size_t>(std::find(first, n.end(), 0.0) - n.begin());
}

}  // namespace

TEST(CoupledCase, InARubbleTransitTheIcesMomentumIsTheHullsImpulsePlusTheWaters) {
  const auto out = fresh_dir("rubble_transit");
  const Outcome o = run_periship("run " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + out.string() +
                                 " --quiet --set solver.end_time=1.2 --set output.history_every=1");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_GT(summary_value(out, "points"), 1000);  // the ~1,800-point field of the case (1,844)
  const H5Contents h5 = read_all_datasets((out / "results.h5").string());
  expect_all_finite(h5);
  // d(ice momentum) = hull impulse + water impulse (gravity, buoyancy, drag); bonds, fracture
  // and ice-ice contact are internal, no boundary holds the ice.
  const ImpulseBalance b = impulse_balance(h5, summary_value(out, "time_step_s"));
  ASSERT_GT(b.rows, 10000u) << "a history row at every step";
  for (int a = 0; a < 3; ++a) {
    // Measured 7.3e-12, 6.0e-12, 2.8e-12 kg m/s against the largest gross impulse, 3,801 N s
    // (1.9e-15 of it): round-off; 1e-12 allows 500x.
    EXPECT_LE(b.worst[a], 1e-12 * b.scale) << "axis " << a;
    // The ledger's own sum of the hull's half kicks on the ice is the recorded load's trapezoid
    // sum, at round-off (the same rule, summed apart); 1e-12 as above.
    EXPECT_LE(b.worst_ledger[a], 1e-12 * b.scale) << "axis " << a;
  }
  // The balance is tested with the hull in the ice: it gave 1,095 N s ahead (a precondition).
  EXPECT_GT(b.contact[0], 500.0);
  // Negative control: the water took 192 N s of x momentum; a balance without it misses by that.
  EXPECT_GT(std::abs(b.momentum_change[0] - b.contact[0]), 100.0);
  // Energy: E + fracture - E0 - (hull work + drag work) is the integration error at the
  // fracture events: measured 0.51 % of the work put in, 0.21 % at safety factor 0.3; 2 %.
  EXPECT_LT(summary_value(out, "ledger.energy_residual_relative"), 0.02);
  EXPECT_LT(summary_value(out, "ledger.drag_work_J"), 0.0);  // still water only takes energy (-446 J measured)
}

TEST(CoupledCase, TheWigleyStemSplitsTheFloeAtItsFirstStrikeAndPassesBetweenTheHalves) {
  const auto out = fresh_dir("bow_pushes_floe");
  const H5Contents h5 = run_bow_case(out, "");
  expect_all_finite(h5);
  // Prescribed, whatever the ice does: the speed is U itself past the ramp (measured exact);
  // 1e-9 allows the ramp's rounding.
  EXPECT_TRUE(near_rel(summary_value(out, "ship.final_speed_m_per_s"), 1.0, 1e-9));
  // The floe's 608 kg m/s (0.34 m/s) at 3 s is the hull's 879 N s less the water's 270 N s.
  const ImpulseBalance b = impulse_balance(h5, summary_value(out, "time_step_s"));
  ASSERT_GT(b.rows, 10000u);
  // Measured 2.4e-12, 3.7e-13, 2.1e-13 kg m/s against a gross 1,757 N s (1.4e-15): round-off; 1e-12.
  for (int a = 0; a < 3; ++a) EXPECT_LE(b.worst[a], 1e-12 * b.scale) << "axis " << a;
  const periship::io::Json ledger = summary_json(out).at("ledger");
  // The summary's figure is that sum (the ship is driven: no momentum of its own).
  EXPECT_TRUE(near_rel(ledger.at("momentum_kg_m_per_s").at(0).get<double>(), b.contact[0] + b.water[0], 1e-12));
  // Why 0.34 m/s and not the bow's 1 m/s: the first strike (32 ms) breaks bonds as it loads the
  // floe, the load stops growing at 68 kN, and the floe leaves at 0.43 m/s (an unbreakable one
  // at 1.97 m/s: the next test). Measured 19.9 % of the bonds broken by its end (16.0 %, in a
  // 19 ms strike, at safety factor 0.3: the fracture path moves with the step).
  const std::size_t strike = end_of_first_strike(h5);
  ASSERT_LT(strike, b.rows);
  EXPECT_GT(history_column(h5, "coupled", "broken_bond_fraction")[strike], 0.1);
  const double strike_speed = history_column(h5, "coupled", "ice_mean_velocity_x_m_per_s")[strike];
  EXPECT_LT(strike_speed, 0.5);  // measured 0.435 m/s (0.367 at safety factor 0.3)
  // The bow then slides between the halves instead of pushing them: at 3 s it is 1.50 m past
  // the floe's rear (measured), where a pushed floe would stay ahead of it.
  const auto& last = h5.at("snapshots/000003/position");  // 4 snapshots: the last at 3 s
  double rear = INFINITY;
  for (std::size_t i = 0; i < last.size(); i += 3) rear = std::min(rear, last[i]);
  const double bow = history_column(h5, "coupled", "ship_x_m").back() + 5.0;  // the hull's origin + L/2
  EXPECT_GT(bow - rear, 1.0);
  // Energy: the residual is the integration error at the fracture events: measured 4.7 %, 1.8 %
  // at safety factor 0.3 (1.0e-5 without fracture); 15 %, as the fracture path moves with rounding.
  EXPECT_LT(summary_value(out, "ledger.energy_residual_relative"), 0.15);
}

TEST(CoupledCase, AnUnbreakableFloeLeavesTheWigleyBowAtAboutTwiceItsSpeed) {
  // Negative control of the split: the same strike with fracture off is an elastic impact of a
  // floe on a bow moving at U = 1 m/s, which sends a rigid floe off at 2U.
  const auto out = fresh_dir("bow_pushes_unbreakable_floe");
  const H5Contents h5 = run_bow_case(out, " --set material.failure=none --set solver.end_time=0.8");
  const ImpulseBalance b = impulse_balance(h5, summary_value(out, "time_step_s"));
  ASSERT_GT(b.rows, 1000u);
  // Measured 4.8e-12 kg m/s against a gross 7,150 N s (7e-16): round-off; 1e-12.
  for (int a = 0; a < 3; ++a) EXPECT_LE(b.worst[a], 1e-12 * b.scale) << "axis " << a;
  const std::size_t strike = end_of_first_strike(h5);
  ASSERT_LT(strike, b.rows);
  EXPECT_EQ(history_column(h5, "coupled", "broken_bond_fraction")[strike], 0.0);
  // Measured 1.973 m/s, 1.36 % short of 2U: the water's 24 N s over the 34 ms contact (-0.66 %)
  // and the 32 J of vibration the stem leaves in the floe (3.5 % of M U^2 / 2, about -0.9 %); 2 %.
  EXPECT_TRUE(near_rel(history_column(h5, "coupled", "ice_mean_velocity_x_m_per_s")[strike], 2.0, 0.02));
}
