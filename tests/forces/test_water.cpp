// The water: floating at the equilibrium draft (eqs 14-16), heave with and without drag,
// zero horizontal force at rest, and a pushed floe slowing down as its drag law predicts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tolerance.hpp"
#include "water_support.hpp"

using namespace periship;
using periship::test::FloatingFloe;
using periship::test::near_rel;

namespace {

forces::WaterSpec still_water(bool drag) {
  forces::WaterSpec s;
  s.drag = drag;
  return s;
}
double equilibrium_draft(const forces::WaterSpec& s) { return FloatingFloe::kThickness * 900.0 / s.density; }
// Heave period of a floating block, 2 pi sqrt(draft / g) (no added mass in this model).
double heave_period(const forces::WaterSpec& s) {
  return 2 * std::numbers::pi * std::sqrt(equilibrium_draft(s) / s.gravity_accel);
}

struct HeaveRecord {
  double mean_bottom_late = 0.0;    // mean lower-face height over the last two periods
  double amplitude_early = 0.0;     // half the range of the lower face over the first period
  double amplitude_late = 0.0;      // ... over the last period
  double late_time = 0.0;           // middle of the last period, s
  double worst_energy_error = 0.0;  // max |E - E0|
};

// Releases a floe 4 cm above its equilibrium and follows its heave for `periods` periods.
HeaveRecord heave(int layers, bool drag, double periods, double dt_fraction = 0.8) {
  const auto spec = still_water(drag);
  const double rest = -equilibrium_draft(spec);
  FloatingFloe f(layers, rest + 0.04, spec, dt_fraction);
  const double period = heave_period(spec);
  const long steps = static_cast<long>(std::ceil(periods * period / f.dt));
  const double e0 = f.energy();
  HeaveRecord r;
  double lo_early = 1e9, hi_early = -1e9, lo_late = 1e9, hi_late = -1e9, late_sum = 0.0;
  long late_n = 0;
  for (long n = 1; n <= steps; ++n) {
    f.verlet->step(f.dt);
    const double t = n * f.dt, b = f.bottom();
    if (t <= period) {
      lo_early = std::min(lo_early, b);
      hi_early = std::max(hi_early, b);
    }
    if (t >= (periods - 1) * period) {
      lo_late = std::min(lo_late, b);
      hi_late = std::max(hi_late, b);
    }
    if (t >= (periods - 2) * period) {
      late_sum += b;
      ++late_n;
    }
    if (!drag && n % 20 == 0) r.worst_energy_error = std::max(r.worst_energy_error, std::abs(f.energy() - e0));
  }
  r.mean_bottom_late = late_sum / late_n;
  r.amplitude_early = 0.5 * (hi_early - lo_early);
  r.amplitude_late = 0.5 * (hi_late - lo_late);
  r.late_time = (periods - 0.5) * period;
  return r;
}

}  // namespace

// The floe settles at draft h rho_i / rho_w (required within 2 %) for dx = h/2, h/4.
// Drag damps the heave as quadratic damping must: only the wet lower face of area S drags,
// F = -c |w| w with c = 1/4 rho_w C_d S, and the energy balance over a cycle gives
// da/dt = -(4 / 3 pi) (c / m) omega a^2, so a(t) = a0 / (1 + kappa a0 t).
TEST(Water, AReleasedFloeSettlesAtTheEquilibriumDraftAndItsHeaveDecays) {
  const auto spec = still_water(true);
  const double draft = equilibrium_draft(spec);
  const double omega = 2 * std::numbers::pi / heave_period(spec);
  const double c_over_m = 0.25 * spec.density * spec.form_drag_coefficient / (900.0 * FloatingFloe::kThickness);
  const double kappa = 4.0 / (3.0 * std::numbers::pi) * c_over_m * omega;
  for (const int layers : {2, 4}) {
    const HeaveRecord r = heave(layers, true, 12.0);
    SCOPED_TRACE("layers " + std::to_string(layers));
    std::printf("[measured] layers %d: draft error %.2e, late amplitude %.5f m vs decay law %.5f m\n", layers,
                -r.mean_bottom_late / draft - 1, r.amplitude_late, 0.04 / (1 + kappa * 0.04 * r.late_time));
    // measured 4.3e-5 and 2.2e-5 (the mean over two periods of a heave still decaying from
    // 0.024 m); 5e-4 (12x) is 2e-4 m, well inside the 2 % a case needs
    EXPECT_TRUE(near_rel(-r.mean_bottom_late, draft, 5e-4));
    // measured 0.90 % for both; 2 %: the cycle-averaged decay law is approximate while a changes within a cycle.
    EXPECT_TRUE(near_rel(r.amplitude_late, 0.04 / (1 + kappa * 0.04 * r.late_time), 0.02));
    EXPECT_LT(r.amplitude_late, 0.7 * r.amplitude_early);  // measured 0.60: the drag does damp it
  }
}

// Without drag the heave does not decay, and the energy (kinetic + elastic + the potential of
// gravity and buoyancy) is conserved to second order: halving the step quarters the error.
TEST(Water, WithoutDragTheHeaveKeepsItsEnergyToSecondOrder) {
  const HeaveRecord coarse = heave(2, false, 3.0, 0.8);
  const HeaveRecord fine = heave(2, false, 3.0, 0.4);
  // measured 2.4e-6; 1e-4: an energy error of 4e-5 of the heave energy (below) is 2e-5 in amplitude, 5x
  EXPECT_TRUE(near_rel(coarse.amplitude_late, coarse.amplitude_early, 1e-4));
  // measured 4.7e-5: released 4 cm above the rest draft; 1e-3 allows the floe's elastic
  // settling under its weight (~1e-5 m, 2.5e-4 of 4 cm) with 4x
  EXPECT_TRUE(near_rel(coarse.amplitude_early, 0.04, 1e-3));
  // The heave energy is 1/2 rho_w g A_wp a^2 = 8 J; measured 3.9e-5 of it, 1e-4 (2.6x).
  const double heave_energy = 0.5 * 1025 * 9.81 * 1.0 * 0.04 * 0.04;
  EXPECT_LT(coarse.worst_energy_error, 1e-4 * heave_energy);
  const double order = std::log2(coarse.worst_energy_error / fine.worst_energy_error);
  std::printf("[measured] heave energy error %.3e J (dt) and %.3e J (dt/2): order %.2f; amplitude %.5f -> %.5f m\n",
              coarse.worst_energy_error, fine.worst_energy_error, order, coarse.amplitude_early, coarse.amplitude_late);
  // measured 1.99; +-0.1 (20x the deviation) still fails a first-order error by far
  EXPECT_NEAR(order, 2.0, 0.1) << coarse.worst_energy_error << " vs " << fine.worst_energy_error;
}

TEST(Water, AFloeAtRestInCalmWaterFeelsNoHorizontalForceAndDoesNotDrift) {
  const auto spec = still_water(true);
  FloatingFloe f(2, -equilibrium_draft(spec), spec);
  const auto force = f.water->net_force(f.solid.points, f.solid.bonds);
  EXPECT_EQ(force[0], 0.0);
  EXPECT_EQ(force[1], 0.0);
  // At the equilibrium draft the vertical force balances to round-off (weight 4414.5 N):
  // measured 0, 1e-9 of the weight for another order of the sums.
  EXPECT_NEAR(force[2], 0.0, 1e-9 * f.mass() * 9.81);
  const double x0 = f.mean(f.solid.points.x), y0 = f.mean(f.solid.points.y);
  f.run_for(2.0);
  // measured 3.3e-16 and 1.1e-16 m (round-off of the mean); 1e-12 m for another machine's
  EXPECT_NEAR(f.mean(f.solid.points.x), x0, 1e-12);
  EXPECT_NEAR(f.mean(f.solid.points.y), y0, 1e-12);
  // Heave stays within the floe's elastic settling under its own weight (~1e-5 m at E = 18 MPa):
  // measured 3.5e-6 m, 1e-5 m (3x).
  EXPECT_NEAR(f.bottom(), -equilibrium_draft(spec), 1e-5);
}

// A floe pushed along x at v0 and released: m dv/dt = -a v - b v^2 with skin drag
// a = rho_w k_s A_bottom and form drag b = 2 * 1/4 rho_w C_d (W * draft) on its two x faces.
// Closed form: v(t) = alpha v0 e^{-alpha t} / (alpha + beta v0 (1 - e^{-alpha t})),
// alpha = a / m, beta = b / m.
TEST(Water, APushedFloeSlowsDownAsItsDragLawPredicts) {
  const auto spec = still_water(true);
  const double draft = equilibrium_draft(spec), v0 = 0.5;
  FloatingFloe f(2, -draft, spec);
  for (auto& v : f.solid.points.vx) v = v0;
  const double m = f.mass();
  const double alpha = spec.density * spec.skin_drag_velocity * FloatingFloe::kSide * FloatingFloe::kSide / m;
  const double beta = 2 * 0.25 * spec.density * spec.form_drag_coefficient * FloatingFloe::kSide * draft / m;
  double t = 0.0;
  for (const double t_check : {1.0, 3.0, 6.0}) {
    f.run_for(t_check - t);
    t = t_check;
    const double e = std::exp(-alpha * t);
    const double exact = alpha * v0 * e / (alpha + beta * v0 * (1 - e));
    // measured 1.5e-4 at most; 1e-3 (7x): the floe is not quite rigid and pitches slightly
    // under the drag on its lower face, which the closed form leaves out.
    std::printf("[measured] pushed floe t = %.0f s: v = %.6f m/s, closed form %.6f m/s\n", t, f.mean(f.solid.points.vx), exact);
    EXPECT_TRUE(near_rel(f.mean(f.solid.points.vx), exact, 1e-3)) << "t = " << t;
  }
}

TEST(Water, ASwitchedOffEffectIsAbsent) {
  forces::WaterSpec spec;
  spec.buoyancy = false;
  spec.drag = false;
  FloatingFloe f(2, 0.0, spec);
  const auto force = f.water->net_force(f.solid.points, f.solid.bonds);
  EXPECT_TRUE(near_rel(force[2], -f.mass() * spec.gravity_accel, 1e-12));  // weight alone; measured 0, 1e-12 for round-off
  spec.gravity = false;
  spec.buoyancy = true;
  FloatingFloe g(2, -1.0, spec);  // fully under: buoyancy rho_w g V
  EXPECT_TRUE(near_rel(g.water->net_force(g.solid.points, g.solid.bonds)[2], 1025 * 9.81 * 0.5, 1e-12));  // measured 0
}

// Drag acts on the velocity relative to the current: a floe at rest in a current of 0.3 m/s
// along y is carried off, its lag w = c - v obeying the law of the pushed floe above.
TEST(Water, ACurrentCarriesAFloeAlongAsTheDragLawPredicts) {
  auto spec = still_water(true);
  spec.current = {0.0, 0.3, 0.0};
  const double draft = equilibrium_draft(spec), c = 0.3;
  FloatingFloe f(2, -draft, spec);
  const double m = f.mass();
  const double alpha = spec.density * spec.skin_drag_velocity * FloatingFloe::kSide * FloatingFloe::kSide / m;
  const double beta = 2 * 0.25 * spec.density * spec.form_drag_coefficient * FloatingFloe::kSide * draft / m;
  f.run_for(4.0);
  const double e = std::exp(-alpha * 4.0);
  const double lag = alpha * c * e / (alpha + beta * c * (1 - e));
  // measured 1.1e-4; 1e-3 (9x), as for the pushed floe above
  EXPECT_TRUE(near_rel(f.mean(f.solid.points.vy), c - lag, 1e-3));
  EXPECT_NEAR(f.mean(f.solid.points.vx), 0.0, 1e-12);  // nothing pushes it across the current; measured 1e-17
}
