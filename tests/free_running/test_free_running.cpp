// The free-running resistance against the prescribed-speed one (docs/free-running.md), on the
// reduced case cases/free_running/reduced_c60.yaml (ctest -L free_running, 1.5-2 min on one
// thread for its three runs):
//   1. pilot: the ship at a prescribed 2 m/s; T = its window's R_ice + <R_ow>;
//   2. free: the ship under thrust T, starting 0.4 m/s slower (the speed a free ship gains while
//      its bow enters the field), so that it reaches the window near the speed T balances. It
//      must keep a nearly steady speed V over the window and obey Newton's law there:
//      T - <R_ow> + <F_x> = (m + a_x) dV/dt, with F_x the contact load it measured itself;
//   3. partner: the ship at a prescribed V over the same field and window; its mean ice force is
//      the oracle for the free ship's R_ice = T - R_ow(V).
// A free ship that does not feel the ice it pushes (or feels it wrongly) drifts away from the
// pilot's speed, fails the steadiness check, and meets a different resistance at its own speed.
// The long runs of docs/free-running.md hold the partner within 15 % and the inertia within 5 %;
// on this 6.5 m window one realization scatters more (the bounds below say by how much).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "run/cli_support.hpp"
#include "tolerance.hpp"

using namespace periship::test;

namespace {

const std::string kCase = source_path("cases/free_running/reduced_c60.yaml");
constexpr double kWindowEnd = 13.0;                    // the case's analysis.to_x, m
constexpr double kPilotSpeed = 2.0, kEntryGain = 0.4;  // m/s (above)

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// The end time that brings a ship from x = 0 at speed v past the window's end, with a margin.
std::string end_time(double v, double margin) { return number(margin * (kWindowEnd + 0.25) / v); }

std::string prescribed(double v) {
  return " --set ship.mode=prescribed_speed --set ship.thrust=~ --set ship.speed=" + number(v) +
         " --set solver.end_time=" + end_time(v, 1.0);
}

Outcome run(const std::filesystem::path& dir, const std::string& sets) {
  return run_periship("run " + kCase + " --out " + dir.string() + " --threads 1 --quiet" + sets);
}

TEST(FreeRunning, IceResistanceMatchesThePrescribedSpeedRun) {
  const double v0 = kPilotSpeed;
  const auto pilot = fresh_dir("fr_pilot"), free = fresh_dir("fr_free"), partner = fresh_dir("fr_partner");
  Outcome o = run(pilot, prescribed(v0));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double thrust = summary_value(pilot, "ice_resistance_N") + summary_value(pilot, "window_mean_open_water_resistance_N");
  ASSERT_GT(thrust, 0.0);

  const double v_start = kPilotSpeed - kEntryGain;
  o = run(free, " --set ship.thrust=" + number(thrust) + " --set ship.speed=" + number(v_start) +
                    " --set solver.end_time=" + end_time(v_start, 1.05));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  ASSERT_TRUE(summary_json(free).value(periship::io::Json::json_pointer("/resistance/window_complete"), false))
      << summary_text(free);
  const double v = summary_value(free, "window_mean_speed_m_per_s");
  const double r_ice = summary_value(free, "ice_resistance_N");
  // Steady: |(m + a_x) dV/dt| / R_ice measured 0.9 % (4.5, 12.9 and 17.4 % at safety factor 0.8, on
  // rounding-level variants of the arithmetic: the chaotic contact reshuffled); 25 % still rejects the
  // 26 % (at 0.8) of a window shorter than the speed's relaxation length m V^2 / (b R_ice) ~ 10 m,
  // where the ship still accelerates.
  EXPECT_LT(std::abs(summary_value(free, "inertia_fraction")), 0.25) << "the speed is not steady over the window";
  // Newton's law over the window with the load the contact measured (not R_ice, which is defined
  // from T): 1 % of T is the half-kick sampling of the load at history rows.
  EXPECT_LT(std::abs(summary_value(free, "surge_balance_residual_N")), 0.01 * thrust);

  o = run(partner, prescribed(v));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double oracle = summary_value(partner, "ice_resistance_N");
  // One realization on this window: five fields (seeds 1-5) gave -3.4, +0.1, -5.8 (this seed),
  // +28.9 and +10.2 %, sd 14 % (seeds 4 and 5 fail the steadiness check above, at 30 and 49 %);
  // 40 % is over two sd and still fails a ship blind to the ice (-100 %).
  EXPECT_TRUE(near_rel(r_ice, oracle, 0.40)) << "free running at " << v << " m/s under " << thrust << " N";
  std::cout << "free running: T = " << thrust << " N, V = " << v << " m/s, inertia fraction "
            << summary_value(free, "inertia_fraction") << ", R_ice = " << r_ice << " N; prescribed at V: " << oracle << " N ("
            << 100.0 * (r_ice / oracle - 1.0) << " %)\n";
  for (const auto& d : {pilot, free, partner}) std::filesystem::remove_all(d);
}

}  // namespace
