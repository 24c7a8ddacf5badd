// Sleeping floes in a whole run. The oracle is full peridynamics: the same case run with every
// floe awake. A floe that slept and was woken by the approaching bow loads the hull as the
// floe that never slept does; on a ship-in-rubble transit part of the ice sleeps, only the
// awake points' bonds are computed, the awake fraction is in summary.json and results.h5, and
// the energy balance still closes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cli_support.hpp"
#include "h5_compare.hpp"
#include "tolerance.hpp"

using namespace periship::test;

namespace {
const std::string kTransit = "run " + source_path("cases/coupling/rubble_transit.yaml") +
                             " --quiet --set solver.end_time=1.2s --set bodies[0].channel.x_min=5.0m --out ";
}

TEST(SleepingRun, AShipInRubbleFeelsTheSameIceLoadWithSleepingFloesAndComputesFewerBonds) {
  const auto full = fresh_dir("sleep_full"), sleepy = fresh_dir("sleep_on");
  ASSERT_EQ(run_periship(kTransit + full.string()).exit_code, 0);
  const Outcome o = run_periship(kTransit + sleepy.string() + " --set sleeping.enabled=true");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  // No floe that slept reaches the hull in these 1.2 s (those it meets are within the 2 m
  // activation distance from the start), so the ice the hull meets moves as in full
  // peridynamics, point by point. Measured identical to the bit; 1e-9 allows the sum of the
  // points' hull forces to follow the awake set's chunks, which feeds nothing back (the ship's
  // speed is prescribed). The load of a floe that slept and woke is tested on its own below.
  for (const char* figure : {"ice_force_peak_N.total", "ice_force_mean_N.total", "ice_force_mean_N.x"})
    EXPECT_TRUE(near_rel(summary_value(sleepy, figure), summary_value(full, figure), 1e-9)) << figure;
  const double awake = summary_value(sleepy, "mean_awake_fraction");
  EXPECT_GT(awake, 0.05);
  EXPECT_LT(awake, 0.8) << "most of the field is away from the bow and should sleep";
  EXPECT_GE(summary_value(sleepy, "sleeps"), 5.0);
  EXPECT_GE(summary_value(sleepy, "wakes"), 1.0) << "the bow must wake floes on its way";
  EXPECT_EQ(summary_value(full, "mean_awake_fraction"), 1.0);
  // Bonds computed: those of the awake points, every step.
  const double updates = summary_value(sleepy, "bond_updates"), all = summary_value(full, "bond_updates");
  EXPECT_LT(updates, (awake + 0.1) * all);
  EXPECT_GT(updates, (awake - 0.1) * all);
  // The energy balance, with what sleeping dropped booked: as close as full peridynamics'.
  const double work = summary_value(sleepy, "work_magnitude_J");
  EXPECT_LT(std::abs(summary_value(sleepy, "energy_residual_J")),
            std::abs(summary_value(full, "energy_residual_J")) + 0.01 * work);
  // results.h5: the awake fraction over time, all awake at the start.
  const H5Contents h = read_all_datasets((sleepy / "results.h5").string());
  ASSERT_TRUE(h.count("history/coupled/awake_fraction"));
  const auto& f = h.at("history/coupled/awake_fraction");
  ASSERT_GT(f.size(), 3u);
  EXPECT_EQ(f.front(), 1.0);
  EXPECT_LT(*std::min_element(f.begin(), f.end()), 0.5);
  EXPECT_LE(*std::max_element(f.begin(), f.end()), 1.0);
}

namespace {
// The bow meets one floating floe (cases/coupling/bow_pushes_floe.yaml) placed 1.5 m farther
// ahead, so that it falls asleep at once, drifts as a rigid body under the water's forces, and
// is woken 0.5 m before the bow reaches it (woken at 1.43 s, first contact at 2.16 s).
std::string floe_ahead(double x_min) {
  const double x_max = x_min + 2.0;
  return "run " + source_path("cases/coupling/bow_pushes_floe.yaml") + " --quiet --threads 1" +
         " --set solver.end_time=3s --set output.history_every=10" + " --set bodies[0].min=[" + std::to_string(x_min) +
         ",-1,-0.43902] --set bodies[0].max=[" + std::to_string(x_max) + ",1,0.06098] --out ";
}
const std::string kWakeEarly = " --set sleeping.enabled=true --set sleeping.activation_distance=0.5m";

// The time of a's first broken bond (its coupled history's broken_bond_fraction), s.
double first_break_time(const std::filesystem::path& a) {
  const H5Contents h = read_all_datasets((a / "results.h5").string());
  const auto& broken = h.at("history/coupled/broken_bond_fraction");
  const auto first = std::find_if(broken.begin(), broken.end(), [](double f) { return f > 0.0; });
  EXPECT_NE(first, broken.end()) << "the strike must break bonds";
  return first == broken.end() ? INFINITY : h.at("history/coupled/time_s")[static_cast<std::size_t>(first - broken.begin())];
}

// The largest difference between two load histories before `until` (s), over the larger
// history's peak (of the whole run).
double load_history_gap(const std::filesystem::path& a, const std::filesystem::path& b, double until = INFINITY) {
  const H5Contents ha = read_all_datasets((a / "results.h5").string());
  const auto& fa = ha.at("history/ice_load/force_x_N");
  const auto& ta = ha.at("history/ice_load/time_s");
  const auto fb = read_all_datasets((b / "results.h5").string()).at("history/ice_load/force_x_N");
  EXPECT_EQ(fa.size(), fb.size());
  double gap = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < std::min(fa.size(), fb.size()); ++k) {
    if (ta[k] < until) gap = std::max(gap, std::abs(fa[k] - fb[k]));
    peak = std::max({peak, std::abs(fa[k]), std::abs(fb[k])});
  }
  return gap / peak;
}
}  // namespace

TEST(SleepingRun, AFloeThatSleptAndWokeLoadsTheHullAsAFloeThatNeverSlept) {
  const auto full = fresh_dir("woken_full"), woken = fresh_dir("woken_on"), shifted = fresh_dir("woken_shifted");
  ASSERT_EQ(run_periship(floe_ahead(6.8) + full.string()).exit_code, 0);
  const Outcome o = run_periship(floe_ahead(6.8) + woken.string() + kWakeEarly);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  // It slept, woke, and was awake when the hull first touched it.
  EXPECT_EQ(summary_value(woken, "sleeps"), 1.0);
  EXPECT_EQ(summary_value(woken, "wakes"), 1.0);
  const H5Contents h = read_all_datasets((woken / "results.h5").string());
  const auto& awake = h.at("history/coupled/awake_fraction");
  const auto& t_state = h.at("history/coupled/time_s");
  const auto& load = h.at("history/ice_load/force_x_N");
  const auto& t_load = h.at("history/ice_load/time_s");
  const auto first_contact = std::find_if(load.begin(), load.end(), [](double f) { return f != 0.0; });
  ASSERT_NE(first_contact, load.end()) << "the bow must reach the floe";
  const double contact_time = t_load[static_cast<std::size_t>(first_contact - load.begin())];
  double asleep_time = 0.0, woke_time = -1.0;
  for (std::size_t k = 1; k < awake.size(); ++k) {
    if (awake[k] == 0.0) asleep_time += t_state[k] - t_state[k - 1];
    if (awake[k] == 1.0 && awake[k - 1] == 0.0) woke_time = t_state[k];
  }
  EXPECT_GT(asleep_time, 1.0) << "the floe must sleep for most of the approach";
  EXPECT_GT(woke_time, 0.0);
  EXPECT_LT(woke_time, contact_time);
  // Its load history is full peridynamics' until the first bond breaks, to 6.8e-6 of the 67 kN
  // peak, measured (0.7-2.1e-5 at safety factors 0.4-0.8): the floe woke without the vibration
  // it had when it fell asleep (7e-5 J dropped); 1e-3 allows 50x that. After the first break the
  // paths part, as a bond at its limit breaks a step sooner or later (measured 4e-5 to 0.1 of
  // the peak over the whole run at safety factors 0.8 to 0.4), so the comparison stops there.
  const double breaks = first_break_time(full);
  EXPECT_GT(breaks, contact_time) << "the comparison spans the first contact";
  EXPECT_LT(load_history_gap(full, woken, breaks), 1e-3);
  // The negative control: the floe that never slept, started 1 mm farther ahead, is told apart
  // by the same check (0.158 measured), so a woken floe 1 mm out of place would fail it.
  ASSERT_EQ(run_periship(floe_ahead(6.801) + shifted.string()).exit_code, 0);
  EXPECT_GT(load_history_gap(full, shifted, breaks), 1e-2);
}

TEST(SleepingRun, IsRefusedWithoutAShipNamingTheKey) {
  const auto dir = fresh_dir("sleep_no_ship");
  const Outcome o = run_periship("run " + source_path("cases/rubble/small_field.yaml") + " --set sleeping.enabled=true --out " +
                                 dir.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("sleeping.enabled"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "results.h5"));
}

namespace {
// Rubble packed to C = 0.9, so floes touch far from the bow from the start.
const std::string kPacked = "run " + source_path("cases/coupling/rubble_transit.yaml") +
                            " --quiet --set solver.end_time=0.8s --set bodies[0].channel.x_min=5.0m"
                            " --set bodies[0].concentration=0.9 --set sleeping.enabled=true --set sleeping.check_every=20 --out ";
}  // namespace

TEST(SleepingRun, TouchingFloesMovedRigidlyComputeFewerBondsAndTheHullFeelsTheSameIce) {
  const auto full = fresh_dir("packed_full"), asleep = fresh_dir("packed_sleep"), rigid = fresh_dir("packed_rigid");
  ASSERT_EQ(run_periship(kPacked + full.string() + " --set sleeping.enabled=false").exit_code, 0);
  ASSERT_EQ(run_periship(kPacked + asleep.string()).exit_code, 0);
  const Outcome o = run_periship(kPacked + rigid.string() + " --set sleeping.rigid_touching=true");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  // Touching floes far from the bow turn rigid and stay in the passes: the awake fraction rises
  // above sleeping alone's, the deforming fraction (whose bonds are computed) falls below it.
  EXPECT_GE(summary_value(rigid, "rigid_turns"), 5.0);  // measured 9
  const double deforming = summary_value(rigid, "mean_deforming_fraction");
  EXPECT_LT(deforming, summary_value(asleep, "mean_awake_fraction"));
  EXPECT_GT(summary_value(rigid, "mean_awake_fraction"), deforming);
  const double updates = summary_value(rigid, "bond_updates"), all = summary_value(full, "bond_updates");
  // The deforming points' bonds, every step (surface points have fewer: measured 0.330 of all
  // bonds for 0.315 of the points).
  EXPECT_LT(updates, (deforming + 0.1) * all);
  EXPECT_GT(updates, (deforming - 0.1) * all);
  EXPECT_LT(updates, summary_value(asleep, "bond_updates"));
  // The bow meets only ice within 2 m, in peridynamics in all three runs; the floes beyond push
  // back through the contacts nearly alike, rigid or elastic. Measured: the mean load 0.05 %
  // from sleeping alone's, the peak 1e-6; 1 % (20x the mean's). (With an activation distance of 0.5 m
  // the peak rises 17 %: the bow then crushes floes against a pack that cannot give.)
  for (const char* figure : {"ice_force_mean_N.total", "ice_force_peak_N.total"})
    EXPECT_TRUE(near_rel(summary_value(rigid, figure), summary_value(asleep, figure), 0.01)) << figure;
  // The energy balance, with what the transitions dropped booked: as close as full
  // peridynamics', within 1 % of the work.
  const double work = summary_value(rigid, "work_magnitude_J");
  EXPECT_LT(std::abs(summary_value(rigid, "energy_residual_J")),
            std::abs(summary_value(full, "energy_residual_J")) + 0.01 * work);
  const H5Contents h = read_all_datasets((rigid / "results.h5").string());
  ASSERT_TRUE(h.count("history/coupled/deforming_fraction"));
  const auto& f = h.at("history/coupled/deforming_fraction");
  const auto& a = h.at("history/coupled/awake_fraction");
  for (std::size_t k = 0; k < f.size(); ++k) EXPECT_LE(f[k], a[k]) << "row " << k;
  EXPECT_FALSE(read_all_datasets((asleep / "results.h5").string()).count("history/coupled/deforming_fraction"))
      << "no rigid floes, no deforming fraction";
}
