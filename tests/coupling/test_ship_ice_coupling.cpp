// The substep protocol against the conservation laws: a free ship hit by
// a floe conserves momentum (linear and angular) and energy; a floe pushed against a resting
// hull is held by a contact force equal to the push.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "coupling_support.hpp"
#include "memory_state.hpp"
#include "peri/measures.hpp"
#include "tolerance.hpp"

using namespace periship;
using periship::test::CoupledBox;
using periship::test::near_rel;
using ship::Vec3;
using test::vec;

namespace {

Vec3 angular_momentum(const CoupledBox& s) {
  Vec3 l = Vec3::Zero();
  const auto& p = s.ice.points;
  for (std::size_t i = 0; i < p.size(); ++i)
    l += s.ice.material.density * p.volume[i] * Vec3(p.x[i], p.y[i], p.z[i]).cross(Vec3(p.vx[i], p.vy[i], p.vz[i]));
  const auto& b = s.ship->body();
  const auto pose = b.pose();
  const Eigen::Matrix3d inertia = pose.rotation * b.config().inertia.asDiagonal() * pose.rotation.transpose();
  return l + pose.translation.cross(b.mass() * b.linear_velocity()) + inertia * b.angular_velocity();
}

struct Hit {
  double worst_momentum = 0, worst_angular = 0, worst_energy = 0;
  double ship_speed_after = 0, floe_speed_after = 0, peak_force = 0;
  double kept = 0;          // energy beyond the two bodies' x translation after the strike, J
  double ship_turning = 0;  // of it: the ship's rotation (and any y, z motion), J
  std::size_t touching_after = 0;
};

constexpr double kShipMass = 2000.0, kFloeMass = 900.0 * 0.5, kFloeSpeed = -1.0;  // kg, kg (rho V), m/s

// A floe at 1 m/s strikes the hull's +x face off-centre (so the ship also turns).
Hit strike(double dt_fraction) {
  CoupledBox s(true, kShipMass, Vec3(3.3, 0.2, 0.1), Vec3(kFloeSpeed, 0.0, 0.0), {}, dt_fraction);
  s.start();
  const Vec3 p0 = vec(s.coupling->ledger().initial_momentum), l0 = angular_momentum(s);
  const double e0 = s.coupling->ledger().initial_energy, scale = p0.norm();
  Hit h;
  const long steps = static_cast<long>(std::ceil(1.0 / s.dt));
  for (long n = 0; n < steps; ++n) {
    s.coupling->substep(s.dt);
    s.coupling->update_momenta();
    const auto& led = s.coupling->ledger();
    h.worst_momentum = std::max(h.worst_momentum, (vec(led.ice_momentum) + vec(led.ship_momentum) - p0).norm() / scale);
    h.worst_angular = std::max(h.worst_angular, (angular_momentum(s) - l0).norm() / (scale * 1.0));
    h.peak_force = std::max(h.peak_force, s.coupling->contact().on_ship.force.norm());
    if (n % 10 == 0) {
      s.coupling->update_energies();
      h.worst_energy = std::max(h.worst_energy, std::abs(s.coupling->ledger().residual()) / e0);
    }
  }
  h.ship_speed_after = s.ship->body().linear_velocity().x();
  h.floe_speed_after = peri::momentum(s.ice.points, s.ice.material.density)[0] / kFloeMass;
  s.coupling->update_energies();
  const double ship_x = 0.5 * kShipMass * h.ship_speed_after * h.ship_speed_after;
  h.kept = s.coupling->ledger().total_energy() - ship_x - 0.5 * kFloeMass * h.floe_speed_after * h.floe_speed_after;
  h.ship_turning = s.coupling->ledger().ship_kinetic - ship_x;
  h.touching_after = s.coupling->contact().points_in_contact;
  return h;
}

}  // namespace

// Linear momentum to round-off at every step, angular momentum too (the ship may rotate),
// energy within 1 % and second order in the step. The speeds after follow the collision's
// closed form for the masses m_s = 2000 kg and m_f = 450 kg: with momentum kept and the
// coefficient of restitution e set by the energy the bodies keep beyond their x translation
// (E_k: the ship's turn and the floe's spin and vibration; the contact has no damping),
//   e^2 = 1 - E_k / (1/2 mu v0^2), mu = m_s m_f / (m_s + m_f),
//   v_ship = m_f v0 (1 + e) / (m_s + m_f),   v_floe = (m_f - e m_s) v0 / (m_s + m_f).
// Measured E_k = 24.3 J of 225 J (13.4 J in the ship's turn), e = 0.931: the ship leaves at
// -0.3546 m/s, not the -0.3673 m/s of a head-on elastic strike of rigid bodies (e = 1).
TEST(ShipIceCoupling, AFreeShipHitByAFloeConservesMomentumAndEnergy) {
  const Hit a = strike(0.5), b = strike(0.25);
  const double mu = kShipMass * kFloeMass / (kShipMass + kFloeMass);
  const double e = std::sqrt(1.0 - a.kept / (0.5 * mu * kFloeSpeed * kFloeSpeed));
  const double ship_closed = kFloeMass * kFloeSpeed * (1.0 + e) / (kShipMass + kFloeMass);
  const double floe_closed = (kFloeMass - e * kShipMass) * kFloeSpeed / (kShipMass + kFloeMass);
  std::printf(
      "[measured] strike: momentum %.2e, angular %.2e, energy %.2e (dt) %.2e (dt/2) ratio %.2f; "
      "ship %.5f m/s (closed form %.5f), floe %.5f m/s (%.5f) after, e = %.4f, kept %.2f J (ship's turn %.2f J); "
      "peak force %.0f N\n",
      a.worst_momentum, a.worst_angular, a.worst_energy, b.worst_energy, a.worst_energy / b.worst_energy, a.ship_speed_after,
      ship_closed, a.floe_speed_after, floe_closed, e, a.kept, a.ship_turning, a.peak_force);
  ASSERT_EQ(a.touching_after, 0u) << "the floe must have left the hull";
  // The worst energy error (2.1e-3 of 225 J) moves e by up to 1.4e-3, the ship's speed by 7e-4
  // and the floe's, 2.7x more sensitive to e, by 2e-3. Ship: measured 4.2e-4, tolerance 2e-3.
  EXPECT_TRUE(near_rel(a.ship_speed_after, ship_closed, 2e-3));
  // Floe: measured 1.1e-3, tolerance 4e-3 (2x its share of the energy error)
  EXPECT_TRUE(near_rel(a.floe_speed_after, floe_closed, 4e-3));
  // Negative control: the rigid head-on closed form (e = 1, nothing kept) is 3.5 % off.
  EXPECT_FALSE(near_rel(a.ship_speed_after, 2.0 * kFloeMass * kFloeSpeed / (kShipMass + kFloeMass), 2e-3));
  // measured 8.9e-16; 1e-13: round-off summed over the 1.6e3 steps, in another order on another machine
  EXPECT_LT(a.worst_momentum, 1e-13);
  // measured 1.7e-13 (positions of order 3 m times momenta); 2e-12 for another machine's round-off
  EXPECT_LT(a.worst_angular, 2e-12);
  // measured 2.1e-3; 4e-3 (2x): the step's error, repeatable up to round-off, and second order below
  EXPECT_LT(a.worst_energy, 4e-3);
  // measured 4.05 (3.09 from dt/2 to dt/4: the contact force's kink at s = r_sh spoils the
  // order); +-1 covers both, and fails a first-order error (ratio 2)
  EXPECT_NEAR(a.worst_energy / b.worst_energy, 4.0, 1.0);
}

// A floe pushed against a resting hull by a steady 200 N comes to rest against it; the contact
// force then balances the push. Normal damping (zeta = 1) lets the floe settle. Its 4 x 2 facing
// points share the push through springs of k = c_sh V^2 / r_sh each (the force law of eq 23,
// V = dx^3), so at rest they sit push / (8 k) inside the contact radius; on the way in, the
// floe arrives with at most the push's work over the 0.1 m gap, W = 20 J, which undamped
// rigid floes would store in the 8 springs at a depth sqrt(2 W / (8 k)).
TEST(ShipIceCoupling, AFloePushedAgainstARestingHullIsHeldByAnEqualContactForce) {
  coupling::HullContactOptions contact;
  contact.damping_ratio = 1.0;
  CoupledBox s(false, 2000.0, Vec3(3.1, 0.5, 0.25), Vec3::Zero(), contact);
  const double push = 200.0, volume = 1.0 * 1.0 * 0.5;
  peri::BoundaryCondition bc;
  bc.kind = peri::ConditionKind::BodyForce;
  bc.region = "floe";
  for (std::size_t i = 0; i < s.ice.points.size(); ++i) bc.points.push_back(static_cast<std::int32_t>(i));
  bc.value = {-push / volume, 0.0, 0.0};
  bc.ramp_time = 0.2;
  s.conditions.push_back(bc);
  s.start();
  const long steps = static_cast<long>(std::ceil(3.0 / s.dt));
  const long window = static_cast<long>(std::ceil(1.0 / s.dt));
  Vec3 sum = Vec3::Zero();
  double deepest = 0.0;
  for (long n = 0; n < steps; ++n) {
    s.coupling->substep(s.dt);
    deepest = std::max(deepest, s.coupling->contact().max_penetration);
    if (n >= steps - window) sum += s.coupling->contact().on_ship.force;
  }
  const Vec3 mean = sum / static_cast<double>(window);
  const double c_sh = contact.stiffness_factor *
                      peri::micromodulus(s.ice.material, s.ice.family.horizon_factor * CoupledBox::kDx);
  const double v = CoupledBox::kDx * CoupledBox::kDx * CoupledBox::kDx, k = c_sh * v * v / s.hull->contact_radius();
  const double at_rest = push / (8.0 * k), rigid_overshoot = std::sqrt(2.0 * push * 0.1 / (8.0 * k));
  const double final_depth = s.coupling->contact().max_penetration;
  std::printf(
      "[measured] pressed floe: mean contact force (%.3f, %.3f, %.3f) N for a %.0f N push; "
      "depth at rest %.4e m (closed form %.4e m, %zu points), deepest %.3e m (rigid undamped %.3e m)\n",
      mean.x(), mean.y(), mean.z(), push, final_depth, at_rest, s.coupling->contact().points_in_contact, deepest,
      rigid_overshoot);
  // measured 3.6e-4: what is left of the settling over the last second; 2e-3 (5x), it is repeatable
  EXPECT_TRUE(near_rel(mean.x(), -push, 2e-3));  // the hull is pushed along -x
  // measured 3.6e-14 and 1.7e-14 N (the symmetric load's round-off); 1e-12 of the push allows
  // another machine's round-off over the 4.9e3 steps
  EXPECT_NEAR(mean.y(), 0.0, 1e-12 * push);
  EXPECT_NEAR(mean.z(), 0.0, 1e-12 * push);
  ASSERT_EQ(s.coupling->contact().points_in_contact, 8u);
  // measured 3.9 % above the even share (the floe's give loads the 8 points a little unevenly
  // and this is the deepest of them); 8 % (2x)
  EXPECT_TRUE(near_rel(final_depth, at_rest, 0.08));
  // measured 0.57 of the undamped rigid depth: damping and the floe's give keep it below
  EXPECT_LT(deepest, rigid_overshoot);
}

using periship::test::MemoryState;

// The substep is the list docs/design.md prints, in that order; a stage the scene does not call
// for (ice-ice contact, water, boundary conditions, sleeping floes) is not in it.
TEST(ShipIceCoupling, TheSubstepIsTheOrderedListOfTheStagesTheSceneCallsFor) {
  CoupledBox s(true, kShipMass, Vec3(3.3, 0.2, 0.1), Vec3(kFloeSpeed, 0.0, 0.0));
  s.start();
  EXPECT_EQ(s.coupling->stages().describe(),
            "integration {ice}\n"
            "ship half kick [ice_contact_impulse, ship_contact_impulse]\n"
            "ship (Bullet) [propulsion_work] {ship}\n"
            "bonds {bonds}\n"
            "ship-ice contact {hull_contact} (hull_contact_J)\n"
            "integration\n"
            "ship half kick [ice_contact_impulse, ship_contact_impulse]\n"
            "ledger [driven_work, drag_work, contact_dissipation] {ledger}\n");
}

// Each stage saves its own state under its key; restored into a second coupling of the same
// scene, the two go on bitwise alike (a floe striking a free ship, so every stage's state counts).
TEST(ShipIceCoupling, AStateSavedByTheStagesAndRestoredContinuesBitwise) {
  CoupledBox a(true, kShipMass, Vec3(3.3, 0.2, 0.1), Vec3(kFloeSpeed, 0.0, 0.0));
  CoupledBox b(true, kShipMass, Vec3(3.3, 0.2, 0.1), Vec3(kFloeSpeed, 0.0, 0.0));
  a.start();
  b.start();
  for (int n = 0; n < 100000 && a.coupling->contact().points_in_contact == 0; ++n) a.coupling->substep(a.dt);
  for (int n = 0; n < 20; ++n) a.coupling->substep(a.dt);
  ASSERT_GT(a.coupling->contact().points_in_contact, 0u) << "the floe must be touching when saved";
  MemoryState saved;
  a.coupling->stages().save(saved);
  EXPECT_TRUE(saved.has("ship.pose_rotation") && saved.has("ledger.propulsion_work") && saved.has("bonds.stiffness"));
  b.coupling->stages().restore(saved);
  for (int n = 0; n < 200; ++n) {
    a.coupling->substep(a.dt);
    b.coupling->substep(b.dt);
  }
  EXPECT_EQ(a.ice.points.x, b.ice.points.x);
  EXPECT_EQ(a.ice.points.vx, b.ice.points.vx);
  EXPECT_EQ(a.ship->body().linear_velocity(), b.ship->body().linear_velocity());
  EXPECT_EQ(a.coupling->ledger().propulsion_work, b.coupling->ledger().propulsion_work);
  EXPECT_EQ(a.coupling->ledger().ship_contact_impulse, b.coupling->ledger().ship_contact_impulse);
}
