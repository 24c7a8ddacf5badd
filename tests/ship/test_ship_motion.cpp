// The Bullet ship: prescribed speed followed to round-off, thrust against resistance against
// the closed-form approach and the T = R(V) speed, degrees of freedom held, and free heave on
// the Wigley hull (floating draft, natural period, energy).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "peri/boundary.hpp"
#include "ship/hydrostatics.hpp"
#include "ship/parametric_hull.hpp"
#include "ship/ship_motion.hpp"
#include "ship/wigley_hull.hpp"
#include "tolerance.hpp"

using namespace periship::ship;
using periship::test::near_rel;

namespace {

constexpr double kRho = 1000.0, kG = 9.81;

// A coarse container model hull in surge: enough for the kinematics, which ignore its shape.
ShipBodyConfig container_body(double mass, bool kinematic, Dofs dofs = Dofs::Surge) {
  const ContainerHullParams p = ContainerHullParams::table1(4.3671, 0.2);
  ShipBodyConfig c;
  c.hull = container_hull(p);
  c.mass = mass;
  c.centre_of_mass = Vec3(0, 0, 0.15);
  c.inertia = Vec3(10, 300, 300);
  c.hull_origin = Vec3(1.0, 2.0, -p.draft);
  c.kinematic = kinematic;
  c.dofs = dofs;
  return c;
}

// The Wigley hull free in all six degrees of freedom, with mass rho V(mass_draft) (the closed
// form, or the mesh's own volume as in a run) and released with its keel at z = -release_draft.
ShipBodyConfig wigley_body(const WigleyParams& p, double mass_draft, double release_draft, bool closed_form_mass) {
  ShipBodyConfig c;
  c.hull = wigley_hull(p);
  Pose level;
  level.translation = Vec3(0, 0, -mass_draft);
  c.mass = kRho * (closed_form_mass ? wigley_volume(p, mass_draft) : hydrostatics(c.hull, level).volume);
  c.centre_of_mass = Vec3(0, 0, 0.6 * p.draft);  // below the metacentre (KM = 5/8 T + 9 B^2/(105 T))
  c.inertia = c.mass * Vec3(std::pow(0.4 * p.breadth, 2), std::pow(0.25 * p.length, 2), std::pow(0.25 * p.length, 2));
  c.hull_origin = Vec3(0, 0, -release_draft);
  c.dofs = Dofs::All;
  c.hydrostatics = true;
  c.water_density = kRho;
  c.gravity = kG;
  return c;
}

MotionConfig thrust_motion(double thrust, const ResistanceModel& r) {
  MotionConfig m;
  m.mode = MotionMode::Thrust;
  m.thrust = {{0.0}, {thrust}};
  m.resistance = r;
  return m;
}

ResistanceModel quadratic(double speed, double force) {
  ResistanceModel r;
  r.kind = ResistanceKind::Quadratic;
  r.reference_speed = speed;
  r.reference_force = force;
  return r;
}

// Heave energy: (1/2)(m + a) w^2 + m g z_G - rho g V z_B (z from the water plane): its
// z-derivative is m g - rho g V, minus the net vertical force, so it is exactly conserved
// by the continuous motion.
double heave_energy(const ShipBody& b) {
  const ShipBodyConfig& c = b.config();
  const Pose p = b.pose();
  const Hydrostatics h = hydrostatics(b.body_mesh(), p);
  const double w = b.linear_velocity().z();
  return 0.5 * (c.mass + c.added_mass_heave) * w * w + c.mass * c.gravity * p.translation.z() -
         c.water_density * c.gravity * h.volume * h.centre_of_buoyancy.z();
}

struct HeaveRun {
  double period = 0.0;        // mean of the upward zero crossings' intervals
  double mean_draft = 0.0;    // midway between the extremes of the keel depth
  double energy_error = 0.0;  // max |E - E0| / (1/2 k z0^2)
  double first_period_error = 0.0, last_period_error = 0.0;
};

HeaveRun run_heave(const WigleyParams& p, double dt, double added_mass_coefficient, int periods) {
  const double z0 = 0.01 * p.draft;  // released 1 % of T above the floating position
  ShipBodyConfig c = wigley_body(p, p.draft, p.draft - z0, false);
  c.added_mass_heave = added_mass_coefficient * c.mass;
  ShipBody b(c);
  const double k = kRho * kG * 2.0 / 3.0 * p.length * p.breadth;
  const double t_n = 2 * std::numbers::pi * std::sqrt((c.mass + c.added_mass_heave) / k);
  const int steps = static_cast<int>(periods * t_n / dt);
  const double e0 = heave_energy(b), scale = 0.5 * k * z0 * z0;
  HeaveRun r;
  std::vector<double> crossings;
  double prev = b.hull_pose().translation.z() + p.draft, lo = 1e9, hi = -1e9;
  for (int i = 1; i <= steps; ++i) {
    b.step(dt);
    const double zeta = b.hull_pose().translation.z() + p.draft;  // rise above the design floating position
    if (prev < 0 && zeta >= 0) crossings.push_back(b.time() - dt * zeta / (zeta - prev));
    prev = zeta;
    lo = std::min(lo, zeta);
    hi = std::max(hi, zeta);
    const double err = std::abs(heave_energy(b) - e0) / scale;
    r.energy_error = std::max(r.energy_error, err);
    if (b.time() < t_n) r.first_period_error = std::max(r.first_period_error, err);
    if (b.time() > (periods - 1) * t_n) r.last_period_error = std::max(r.last_period_error, err);
  }
  r.period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  r.mean_draft = p.draft - 0.5 * (lo + hi);
  return r;
}

}  // namespace

TEST(PrescribedSpeed, FollowedToRoundOffWhateverTheForces) {
  MotionConfig m;
  m.mode = MotionMode::PrescribedSpeed;
  m.speed = 0.5;
  m.ramp_time = 2.0;
  Ship s(container_body(355.0, true), m);
  const Pose start = s.body().pose();
  const double dt = 0.01;
  double worst_v = 0, worst_x = 0;
  for (int i = 1; i <= 1000; ++i) {
    s.body().apply_external_wrench(Vec3(-1e6, 3e5, 2e5), Vec3(1e5, -1e5, 1e5));  // ice cannot slow it
    const double t0 = s.time();
    s.step(dt);
    // Bullet's velocity of a kinematic body is the step's mean: (X(t+dt) - X(t)) / dt.
    const double mean = (s.prescribed_travel(t0 + dt) - s.prescribed_travel(t0)) / dt;
    worst_v = std::max(worst_v, std::abs(s.body().linear_velocity().x() - mean) / m.speed);
    worst_x = std::max(worst_x, std::abs(s.travel() - s.prescribed_travel(s.time())));
    EXPECT_EQ(s.body().pose().translation.y(), start.translation.y());
    EXPECT_EQ(s.body().pose().translation.z(), start.translation.z());
    EXPECT_EQ(s.body().angular_velocity().norm(), 0.0);
  }
  std::printf("prescribed speed: max |v - mean U| / U = %.2e, max |x - X| = %.2e m\n", worst_v, worst_x);
  // Round-off only: the velocity differences positions of up to 6 m (ulp 8.9e-16 m) over one
  // step of U dt = 5 mm, 2 ulps / (U dt) = 3.6e-13 of U at most (measured 4.4e-14): 5e-13.
  EXPECT_LT(worst_v, 5e-13);
  // A difference of two positions of up to 6 m: a few ulps (measured 2.2e-16 m): 4e-15 m.
  EXPECT_LT(worst_x, 4e-15);
  // Past the ramp, U itself: measured 2.1e-14 of U; the round-off bound above, 5e-13.
  EXPECT_TRUE(near_rel(s.body().linear_velocity().x(), 0.5, 5e-13));
  EXPECT_TRUE(near_rel(s.body().velocity_at(Vec3(3, 1, 0)).x(), 0.5, 5e-13));
  // U (t - ramp/2): measured 1.9e-14; t is a sum of 1000 steps of 10 ms, each rounded by up to
  // ulp(10 s) / 2, so 8.9e-13 s or 1e-13 of the travel at most.
  EXPECT_TRUE(near_rel(s.travel(), 0.5 * (10.0 - 1.0), 1e-13));
  EXPECT_EQ(s.body().last_external_wrench().force.x(), -1e6);  // recorded as given, not applied
}

TEST(Thrust, ApproachFollowsClosedFormForQuadraticResistance) {
  // (m + a) dV/dt = T - c V^2  ->  V = V_inf tanh(c V_inf t / (m + a)), V_inf = sqrt(T / c).
  // Bullet's semi-implicit Euler is first order in the velocity: the error halves with dt.
  const double m = 100.0, a = 0.1 * m, c = 10.0, T = 10.0, v_inf = std::sqrt(T / c);
  auto max_error = [&](double dt) {
    ShipBodyConfig cfg = container_body(m, false);
    cfg.added_mass_surge = a;
    Ship s(cfg, thrust_motion(T, quadratic(1.0, c)));
    double err = 0.0;
    while (s.time() < 60.0 - 1e-9) {
      s.step(dt);
      err = std::max(err, std::abs(s.surge_speed() - v_inf * std::tanh(c * v_inf * s.time() / (m + a))) / v_inf);
    }
    return err;
  };
  const double e1 = max_error(0.01), e2 = max_error(0.005);
  std::printf("thrust, quadratic R: max |V - V_exact| / V_inf = %.3e (dt 10 ms), %.3e (5 ms), ratio %.4f\n", e1, e2, e1 / e2);
  // measured 1.67e-4: the scheme's first-order error at 10 ms, deterministic; 2e-4 (+20 %).
  EXPECT_LT(e1, 2e-4);
  // First order: measured 2.0003, the O(dt^2) remainder 3e-4 of it; 0.01 (second order gives 4).
  EXPECT_NEAR(e1 / e2, 2.0, 0.01);
}

TEST(Thrust, SettlesWhereThrustEqualsIttcResistance) {
  // The container model (Table 1) at 3 N thrust, ITTC-1957 with k = 0.2 and the hull's S.
  ResistanceModel r;
  r.wetted_area = 3.2988;
  r.length = 4.3671;
  r.form_factor = 0.2;
  const double T = 3.0;
  // The oracle, written out here from ITTC-1957 in fresh water at 15 C (the model's defaults:
  // 1000 kg/m^3, 1.1386e-6 m^2/s) and solved by Newton's method, independent of the model's own
  // bisection: R(V) = rho/2 S V^2 (1 + k) 0.075 / (log10(V L / nu) - 2)^2.
  auto ittc = [&](double v) {
    const double l = std::log10(v * 4.3671 / 1.1386e-6) - 2.0;
    return 0.5 * 1000.0 * 3.2988 * v * v * 1.2 * 0.075 / (l * l);
  };
  double v_bal = 0.5;
  for (int it = 0; it < 50; ++it) {
    const double h = 1e-7 * v_bal, slope = (ittc(v_bal + h) - ittc(v_bal - h)) / (2.0 * h);
    v_bal -= (ittc(v_bal) - T) / slope;
  }
  EXPECT_TRUE(near_rel(ittc(v_bal), T, 1e-14));  // converged: Newton to round-off
  // The model's balance speed is the same root: bisection to 1e-15 of the speed; 1e-13.
  EXPECT_TRUE(near_rel(r.balance_speed(T), v_bal, 1e-13));
  Ship s(container_body(355.0, false), thrust_motion(T, r));
  while (s.time() < 600.0 - 1e-9) s.step(0.01);
  std::printf("thrust, ITTC-1957: V = %.6f m/s against %.6f (T = R): %.2e\n", s.surge_speed(), v_bal,
              s.surge_speed() / v_bal - 1);
  // measured 7.3e-7: what is left after 600 s of the approach from rest, whose time constant
  // (m + a) / R'(V) is 39 s (15 of them); the step itself has T = R(V) as its fixed point. 3e-6.
  EXPECT_TRUE(near_rel(s.surge_speed(), v_bal, 3e-6));
  // R' V / R = 1.9: measured 1.3e-6, the same tail; 5e-6.
  EXPECT_TRUE(near_rel(s.last_resistance(), T, 5e-6));
}

TEST(Resistance, IttcLineValues) {
  // C_F = 0.075 / (log10 Re - 2)^2: at Re = 1e7, 0.075 / 25 = 0.003. These lines measure 0
  // (exact); the tolerances allow a few ulps of log10 and pow from another libm.
  EXPECT_TRUE(near_rel(ResistanceModel::ittc1957_cf(1e7), 0.003, 1e-14));
  ResistanceModel r;
  r.wetted_area = 2.0;
  r.length = 1.1386;  // Re = V L / nu = 1e6 at V = 1 m/s
  r.form_factor = 0.5;
  EXPECT_TRUE(near_rel(r(1.0), 0.5 * 1000 * 2.0 * 1.0 * 1.5 * 0.075 / 16.0, 1e-14));
  EXPECT_TRUE(near_rel(r(-1.0), -r(1.0), 1e-15));  // opposes the motion
  ResistanceModel table;
  table.kind = ResistanceKind::Table;
  table.speeds = {0.5, 1.0};
  table.forces = {2.0, 6.0};
  EXPECT_TRUE(near_rel(table(0.25), 1.0, 1e-15));  // from R(0) = 0
  EXPECT_TRUE(near_rel(table(0.75), 4.0, 1e-15));
  EXPECT_TRUE(near_rel(table(2.0), 24.0, 1e-15));  // V^2 beyond the table
  TimeCurve step{{0, 10, 10, 20}, {1, 1, 3, 3}};
  EXPECT_EQ(step(9.999), 1.0);
  EXPECT_EQ(step(10.0), 3.0);
  EXPECT_EQ(step(50.0), 3.0);
}

TEST(Dofs, HeldDegreesOfFreedomStayHeld) {
  {
    ShipBody b(container_body(100.0, false, Dofs::Surge));
    for (int i = 0; i < 100; ++i) {
      b.apply_external_wrench(Vec3(10, 50, 70), Vec3(5, 6, 7));
      b.step(0.01);
    }
    // F t / m: measured 6.9e-16; 100 additions of F dt / m round to at most 100 ulps, 2e-14.
    EXPECT_TRUE(near_rel(b.linear_velocity().x(), 10.0 / 100.0 * 1.0, 1e-13));
    EXPECT_EQ(b.linear_velocity().y(), 0.0);
    EXPECT_EQ(b.linear_velocity().z(), 0.0);  // gravity too: no hydrostatics in surge
    EXPECT_EQ(b.angular_velocity().norm(), 0.0);
  }
  {
    ShipBody b(container_body(100.0, false, Dofs::SurgeSwayYaw));
    for (int i = 0; i < 100; ++i) {
      b.apply_external_wrench(Vec3(0, 50, 70), Vec3(5, 6, 0.3));
      b.step(0.01);
    }
    // F t / m and tau t / I_zz: measured 6.7e-16 and 2.0e-15; 100 steps' round-off, as above.
    EXPECT_TRUE(near_rel(b.linear_velocity().y(), 50.0 / 100.0 * 1.0, 1e-13));
    EXPECT_EQ(b.linear_velocity().z(), 0.0);
    EXPECT_TRUE(near_rel(b.angular_velocity().z(), 0.3 / 300.0 * 1.0, 1e-13));
    EXPECT_EQ(b.angular_velocity().x(), 0.0);
    EXPECT_EQ(b.angular_velocity().y(), 0.0);
  }
}

TEST(Heave, FloatsAtTheDraftWhereDisplacementEqualsMass) {
  // Mass rho V(0.8 T) from the closed form, released at T, heave damped (ratio 0.5): it must
  // come to rest where the mesh displaces its mass, and that is near 0.8 T.
  const WigleyParams p{1.0, 0.1, 0.0625, 0.09375, 0.005};
  ShipBodyConfig c = wigley_body(p, 0.8 * p.draft, p.draft, true);
  const double k = kRho * kG * 2.0 / 3.0 * p.length * p.breadth;
  c.heave_damping = 2 * 0.5 * std::sqrt(k * c.mass);
  ShipBody b(c);
  while (b.time() < 3.0) b.step(0.002);
  const double draft = -b.hull_pose().translation.z();
  double lo = 0.5 * p.draft, hi = p.draft;  // the draft where the mesh displaces m / rho (bisection)
  for (int i = 0; i < 100; ++i) {
    Pose level;
    level.translation = Vec3(0, 0, -0.5 * (lo + hi));
    (kRho * hydrostatics(c.hull, level).volume < c.mass ? lo : hi) = 0.5 * (lo + hi);
  }
  std::printf("floating draft %.10f m against %.10f (mesh): %.2e, %.6f (closed form): %.2e\n", draft, lo, draft / lo - 1,
              0.8 * p.draft, draft / (0.8 * p.draft) - 1);
  // measured 8.9e-14: the damping leaves exp(-zeta omega t) = 2e-12 of the 12.5 mm drop after
  // 3 s, 5e-13 of the draft; 2e-12.
  EXPECT_TRUE(near_rel(draft, lo, 2e-12));
  // measured 1.04e-3: the 5 mm mesh's volume deficit (0.15 % at T) on the draft at 0.8 T; 1.5e-3.
  EXPECT_TRUE(near_rel(draft, 0.8 * p.draft, 1.5e-3));
  // measured 1.1e-13 m/s: the same decay of the 0.2 m/s peak speed (4e-13); 1e-12.
  EXPECT_LT(std::abs(b.linear_velocity().z()), 1e-12);
  // measured 1.6e-15 rad/s: nothing but round-off of the mesh sums turns the symmetric hull; 1e-13.
  EXPECT_LT(b.angular_velocity().norm(), 1e-13);
}

TEST(Heave, NaturalPeriodAndEnergy) {
  // T_n = 2 pi sqrt((m + a) / (rho g A_wp)): with the mesh's m = rho V and A_wp (the oracle of
  // the dynamics), and with the closed forms V = 4/9 L B T, A_wp = 2/3 L B (of the hull).
  const WigleyParams p{1.0, 0.1, 0.0625, 0.09375, 0.01};
  const double m = kRho * 4.0 / 9.0 * p.length * p.breadth * p.draft;  // the closed-form mass, for the oracle
  const double k = kRho * kG * 2.0 / 3.0 * p.length * p.breadth;
  Pose level;
  level.translation = Vec3(0, 0, -p.draft);
  const Hydrostatics mesh = hydrostatics(wigley_hull(p), level);
  const double m_mesh = kRho * mesh.volume, k_mesh = kRho * kG * mesh.waterplane_area;
  for (const double a : {0.0, 1.0}) {
    const double t_n = 2 * std::numbers::pi * std::sqrt(m * (1 + a) / k);
    const double t_mesh = 2 * std::numbers::pi * std::sqrt(m_mesh * (1 + a) / k_mesh);
    const HeaveRun r = run_heave(p, t_n / 400, a, 10);
    std::printf(
        "heave (a = %.1f m): period %.5f s against %.5f (mesh): %.2e, %.5f (closed form): %.2e; mean draft error %.2e; "
        "energy error %.2e of (1/2) k z0^2, last/first period %.5f\n",
        a, r.period, t_mesh, r.period / t_mesh - 1, t_n, r.period / t_n - 1, r.mean_draft / p.draft - 1, r.energy_error,
        r.last_period_error / r.first_period_error);
    // measured +1.4e-4: the mesh's sections are straight between vertex levels, so A_wp falls
    // linearly below the waterline (wall-sided above), a one-sided softening whose period shift
    // goes as triangle size x amplitude (halving either halves it); 2e-4.
    EXPECT_TRUE(near_rel(r.period, t_mesh, 2e-4));
    // measured -0.241 %: the 10 mm mesh holds 0.52 % less than 4/9 L B T, so the mass and, by
    // its square root, the period are short by that (-0.26 %); 0.3 %.
    EXPECT_TRUE(near_rel(r.period, t_n, 3e-3));
    // Oscillates about the design draft (the mass comes from the same mesh): measured 1.2e-6 T
    // midway between the extremes, the one-sided softening again (it goes as z0^2); 3e-6 T.
    EXPECT_NEAR(r.mean_draft, p.draft, 3e-6 * p.draft);
    // No drift: measured last/first period's energy error 1.00003; 1.01 (a first-order
    // non-symplectic step would grow the energy every period).
    EXPECT_LT(r.last_period_error, 1.01 * r.first_period_error);
  }
  // Symplectic Euler conserves a modified energy; the true one then swings by the x v dt term,
  // (1/2) omega dt of (1/2) k z0^2 at its largest.
  const double t_n = 2 * std::numbers::pi * std::sqrt(m / k);
  const HeaveRun coarse = run_heave(p, t_n / 200, 0.0, 5), fine = run_heave(p, t_n / 400, 0.0, 5);
  std::printf("heave energy error: %.4e (T/200, against %.4e), %.4e (T/400, against %.4e)\n", coarse.energy_error,
              std::numbers::pi / 200, fine.energy_error, std::numbers::pi / 400);
  // measured +1.8 % (T/200) and +1.0 % (T/400) over that leading term: the O(dt^2) rest, the
  // mesh's mass (omega 0.26 % high) and the waterline softening; 3 %.
  EXPECT_TRUE(near_rel(coarse.energy_error, std::numbers::pi / 200, 0.03));
  EXPECT_TRUE(near_rel(fine.energy_error, std::numbers::pi / 400, 0.03));
}

TEST(Thrust, RampStartsTheThrustSmoothly) {
  MotionConfig m = thrust_motion(8.0, quadratic(1.0, 10.0));
  m.ramp_time = 10.0;
  Ship s(container_body(100.0, false), m);
  while (s.time() < 5.0 - 1e-9) s.step(0.01);
  s.step(0.01);  // the step from t = 5 s uses T r(5 s) = T / 2
  // measured 2.0e-14: t = 5 s is a sum of 500 steps of 10 ms, each rounded by at most half an
  // ulp of 5 s (4.4e-14 of it in all); 1e-13.
  EXPECT_TRUE(near_rel(s.last_thrust(), 4.0, 1e-13));
  EXPECT_EQ(s.thrust_at(20.0), 8.0);  // past the ramp: T itself (measured exact)
}
