// The resistance window (run/resistance_window.hpp) against samples whose figures are known in
// closed form: a speed rising linearly (the least-squares slope is exact), a thrust, an
// oscillating ice load, and a quadratic open-water resistance R = F (V / V_ref)^2.
#include "run/resistance_window.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tolerance.hpp"

using periship::run::ResistanceWindow;
using periship::test::near_rel;

namespace {

constexpr double kDt = 1e-3, kV0 = 1.5, kSlope = 0.02, kThrust = 1000.0, kMass = 3000.0;

periship::ship::ResistanceModel quadratic() {
  periship::ship::ResistanceModel r;
  r.kind = periship::ship::ResistanceKind::Quadratic;
  r.reference_speed = 1.0;
  r.reference_force = 40.0;
  return r;
}

// Feeds steps k in [first, last): V = V0 + slope t, x the exact integral, F_x = -900 - 300 sin.
void feed(ResistanceWindow& w, int first, int last) {
  for (int k = first; k < last; ++k) {
    const double t = k * kDt, v = kV0 + kSlope * t, x = kV0 * t + 0.5 * kSlope * t * t;
    w.add(t, x, v, -900.0 - 300.0 * std::sin(7.0 * t), kThrust, quadratic()(v));
  }
}

// The samples inside [from_x, to_x), summed directly.
struct Expected {
  double n = 0, mean_v = 0, mean_f = 0, first_t = -1;
};
Expected expected(double from_x, double to_x, int steps) {
  Expected e;
  for (int k = 0; k < steps; ++k) {
    const double t = k * kDt, v = kV0 + kSlope * t, x = kV0 * t + 0.5 * kSlope * t * t;
    if (x < from_x || x >= to_x) continue;
    if (e.first_t < 0) e.first_t = t;
    e.n += 1;
    e.mean_v += v;
    e.mean_f += -900.0 - 300.0 * std::sin(7.0 * t);
  }
  e.mean_v /= e.n;
  e.mean_f /= e.n;
  return e;
}

// A number of the summary by key; NaN if absent or not a number.
double number(const periship::io::Json& j, const std::string& key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

TEST(ResistanceWindow, ThrustModeFiguresAgainstClosedForms) {
  const int steps = 12000;  // 12 s: x from 0 to 19.4 m, the window [7, 17) inside
  ResistanceWindow w(7.0, 17.0);
  feed(w, 0, steps);
  const auto j = w.summary(quadratic(), kMass, true);
  const Expected e = expected(7.0, 17.0, steps);
  EXPECT_EQ(j.at("window_complete"), true) << j;
  EXPECT_EQ(number(j, "window_samples"), e.n);
  // The sums below measure 0 (the same samples summed in the same order); 1e-12 allows another
  // summation order over the 6,060 samples.
  EXPECT_TRUE(near_rel(number(j, "window_start_s"), e.first_t, 1e-12));
  EXPECT_TRUE(near_rel(number(j, "window_mean_speed_m_per_s"), e.mean_v, 1e-12));
  // Exact for linear V(t) but for round-off: measured 2.7e-13, the least-squares sums over
  // t = 4.5 to 10.6 s cancelling about 3 digits; 1e-11.
  EXPECT_TRUE(near_rel(number(j, "window_speed_slope_m_per_s2"), kSlope, 1e-11));
  EXPECT_TRUE(near_rel(number(j, "inertia_force_N"), kMass * kSlope, 1e-11));
  const double r_ow = quadratic()(e.mean_v);
  EXPECT_TRUE(near_rel(number(j, "open_water_resistance_N"), r_ow, 1e-12));
  EXPECT_TRUE(near_rel(number(j, "ice_resistance_N"), kThrust - r_ow, 1e-12));  // R_ice = T - R_ow(V)
  EXPECT_TRUE(near_rel(number(j, "window_mean_ice_force_x_N"), e.mean_f, 1e-12));
  EXPECT_TRUE(near_rel(number(j, "inertia_fraction"), kMass * kSlope / (kThrust - r_ow), 1e-11));  // the slope's 2.7e-13
}

TEST(ResistanceWindow, PrescribedModeIsTheMeanIceLoad) {
  ResistanceWindow w(7.0, 17.0);
  feed(w, 0, 12000);
  EXPECT_TRUE(
      near_rel(number(w.summary(quadratic(), kMass, false), "ice_resistance_N"), -expected(7.0, 17.0, 12000).mean_f, 1e-12));
}

TEST(ResistanceWindow, IncompleteWhenTheShipStopsShort) {
  ResistanceWindow w(7.0, 17.0);
  feed(w, 0, 6000);  // x reaches 9.4 m
  EXPECT_EQ(w.summary(quadratic(), kMass, true).at("window_complete"), false);
  ResistanceWindow never(30.0, 40.0);
  feed(never, 0, 6000);
  EXPECT_EQ(never.summary(quadratic(), kMass, true).at("window_samples"), 0);
}

TEST(ResistanceWindow, StateRoundTripGivesTheSameFigures) {
  ResistanceWindow whole(7.0, 17.0), first(7.0, 17.0), resumed(7.0, 17.0);
  feed(whole, 0, 12000);
  feed(first, 0, 7000);
  resumed.restore(first.state());
  feed(resumed, 7000, 12000);
  EXPECT_EQ(resumed.summary(quadratic(), kMass, true).dump(), whole.summary(quadratic(), kMass, true).dump());
  EXPECT_THROW(resumed.restore({1.0, 2.0}), std::runtime_error);
}

}  // namespace
