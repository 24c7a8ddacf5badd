// Boundary conditions (peri/boundary.hpp): the half-cosine ramp and its integral, which
// components a condition holds, prescribed motion, reactions, the power and kinetic energy of
// the ledger's boundary work (peri::Ledger), and body forces, each against a closed form, a hand
// sum or a conservation law.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "numerics/ramp.hpp"
#include "peri/boundary.hpp"
#include "peri/lattice.hpp"
#include "peri/ledger.hpp"
#include "peri/measures.hpp"
#include "peri/solid.hpp"
#include "peri/stable_time_step.hpp"
#include "peri/verlet.hpp"
#include "tolerance.hpp"

using namespace periship::peri;
using periship::numerics::ramp_factor;
using periship::numerics::ramp_integral;
using periship::test::near_rel;

namespace {

// A block of unit spacing, n points along each side, elastic bonds.
Solid block(int nx, int ny, int nz) {
  Solid s;
  s.material.youngs_modulus = 1.0e9;
  s.fracture = false;
  fill_box(s.points, Box{{0, 0, 0}, {double(nx), double(ny), double(nz)}}, 1.0, 0);
  s.build_bonds();
  return s;
}

BoundaryCondition condition(ConditionKind kind, std::vector<std::int32_t> points, std::array<bool, 3> components, Vec3 value,
                            double ramp_time) {
  BoundaryCondition bc;
  bc.kind = kind;
  bc.points = std::move(points);
  bc.components = components;
  bc.value = value;
  bc.ramp_time = ramp_time;
  return bc;
}

// A block nx points long (block(nx, 3, 2)) held fixed at its x = 0 layer and pulled along x at
// v, ramped over T, at its far layer; the pull prescribes the `pulled` components.
std::vector<BoundaryCondition> fixed_and_pulled(const Solid& s, int nx, double v, double T, std::array<bool, 3> pulled) {
  const double far = static_cast<double>(nx);
  return {condition(ConditionKind::Fixed, points_in_box(s.points, Box{{0, 0, 0}, {1, 3, 2}}), {true, true, true}, {0, 0, 0}, 0),
          condition(ConditionKind::Velocity, points_in_box(s.points, Box{{far - 1, 0, 0}, {far, 3, 2}}), pulled, {v, 0, 0}, T)};
}

double total_energy(const Solid& s) {
  return kinetic_energy(s.points, s.material.density) + elastic_energy(s.points, s.bonds, s.material.law);
}

}  // namespace

TEST(Conditions, FixedHoldsOnlyItsNamedComponents) {
  Solid s = block(4, 3, 2);
  auto& p = s.points;
  const auto region = points_in_box(p, Box{{0, 0, 0}, {1, 3, 2}});  // the x = 0.5 layer: 6 points
  ASSERT_EQ(region.size(), 6u);
  const std::vector<BoundaryCondition> bcs{condition(ConditionKind::Fixed, region, {true, false, true}, {0, 0, 0}, 0)};
  // Every point moved and moving in every direction.
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] += 0.01;
    p.y[i] += 0.02;
    p.z[i] += 0.03;
    p.vx[i] = 1;
    p.vy[i] = 2;
    p.vz[i] = 3;
  }
  constrain_positions(p, bcs, 0.5);
  constrain_velocities(p, bcs, 0.5);
  std::vector<bool> in(p.size(), false);
  for (const auto i : region) in[i] = true;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.x[i], in[i] ? p.x0[i] : p.x0[i] + 0.01) << i;
    EXPECT_EQ(p.y[i], p.y0[i] + 0.02) << i;  // y is not held, even in the region
    EXPECT_EQ(p.z[i], in[i] ? p.z0[i] : p.z0[i] + 0.03) << i;
    EXPECT_EQ(p.vx[i], in[i] ? 0.0 : 1.0) << i;
    EXPECT_EQ(p.vy[i], 2.0) << i;
    EXPECT_EQ(p.vz[i], in[i] ? 0.0 : 3.0) << i;
  }
}

TEST(Conditions, ConstrainedComponentsFlagExactlyTheHeldOnes) {
  Solid s = block(4, 3, 2);
  const auto& p = s.points;
  const auto left = points_in_box(p, Box{{0, 0, 0}, {1, 3, 2}});
  const auto right = points_in_box(p, Box{{3, 0, 0}, {4, 3, 2}});
  const auto middle = points_in_box(p, Box{{1.2, 0, 0}, {2.8, 3, 2}});
  const std::vector<BoundaryCondition> bcs{
      condition(ConditionKind::Fixed, left, {false, true, false}, {0, 0, 0}, 0),
      condition(ConditionKind::Velocity, right, {true, false, true}, {1, 2, 3}, 0.1),
      condition(ConditionKind::BodyForce, middle, {true, true, true}, {5, 5, 5}, 0)};  // never a constraint
  const auto flags = constrained_components(p.size(), bcs);
  ASSERT_EQ(flags.size(), 3 * p.size());
  std::size_t held = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Hand rule from the positions: left layer y only, right layer x and z, nothing else.
    const bool l = p.x0[i]<1, r = p.x0[i]> 3;
    EXPECT_EQ(flags[3 * i + 0], r ? 1 : 0) << i;
    EXPECT_EQ(flags[3 * i + 1], l ? 1 : 0) << i;
    EXPECT_EQ(flags[3 * i + 2], r ? 1 : 0) << i;
    held += flags[3 * i] + flags[3 * i + 1] + flags[3 * i + 2];
  }
  EXPECT_EQ(held, left.size() + 2 * right.size());
}

TEST(Conditions, PullingOneEndMovesItByTheRampIntegralAndLeavesItsOtherComponentsFree) {
  // A 10 x 3 x 2 bar, one end layer fixed, the other pulled along x at v with a ramp: the
  // pulled points sit at x0 + v D(t) with velocity v r(t) at every step, while their y and z
  // follow the body (the Poisson contraction moves them).
  Solid s = block(10, 3, 2);
  const double v = 0.05, T = 0.02;
  const std::vector<BoundaryCondition> bcs = fixed_and_pulled(s, 10, v, T, {true, false, false});
  VerletIntegrator verlet(s, bcs);
  verlet.start(0.0);
  const double dt = 0.8 * stable_time_step(s.points, s.bonds, s.material.density);
  double lateral = 0.0;
  for (int n = 0; n < 80; ++n) {
    verlet.step(dt);
    const double t = verlet.time(), D = ramp_integral(t, T), r = ramp_factor(t, T);
    for (const auto i : bcs[1].points) {
      ASSERT_EQ(s.points.x[i], s.points.x0[i] + v * D) << "step " << n;  // the same expression: exact
      ASSERT_EQ(s.points.vx[i], r * v) << "step " << n;
      lateral = std::max(lateral, std::abs(s.points.y[i] - s.points.y0[i]) + std::abs(s.points.z[i] - s.points.z0[i]));
    }
    for (const auto i : bcs[0].points) ASSERT_EQ(s.points.y[i], s.points.y0[i]);
  }
  // The free components did move: Poisson contraction ~ nu * strain * half-width = 0.25 * 1e-4 * 1.
  EXPECT_GT(lateral, 1e-7);
}

TEST(Conditions, RegionForceIsTheVolumeWeightedSumOfForceDensities) {
  Solid s = block(5, 4, 2);
  auto& p = s.points;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> d(-1, 1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.fx[i] = d(rng);
    p.fy[i] = d(rng);
    p.fz[i] = d(rng);
    p.volume[i] = 1.0 + 0.1 * static_cast<double>(i % 3);  // unequal volumes: V_i must weigh in
  }
  const std::vector<std::int32_t> region{0, 3, 7, 11, 30, 39};
  const Vec3 f = region_force(p, region);
  Vec3 hand{0, 0, 0};
  for (const auto i : region) {
    hand[0] += p.volume[i] * p.fx[i];
    hand[1] += p.volume[i] * p.fy[i];
    hand[2] += p.volume[i] * p.fz[i];
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(f[c], hand[c], 1e-14) << c;  // the same sum, maybe reordered
  EXPECT_EQ(region_force(p, {}), (Vec3{0, 0, 0}));
}

TEST(Conditions, ReactionsOfTheTwoEndsOfASlowPullBalanceAndStoreFuOverTwo) {
  // A bar fixed at one end and pulled slowly at the other (v = 1e-3 m/s, the ramp ~10 wave
  // transits long), then held: the bond-force reactions of the two ends are equal and
  // opposite, and the pulled end's reaction F and travel u give the stored elastic energy,
  // F u / 2 (Clapeyron, linear elasticity), which is summed from the bond stretches alone.
  Solid s = block(12, 3, 2);
  const double v = 1e-3, T = 0.1;
  std::vector<BoundaryCondition> bcs = fixed_and_pulled(s, 12, v, T, {true, true, true});
  // A body force on the pulled end too: it must not enter the reaction (a reaction is the
  // bond force only, verlet.hpp), so that the load on a loaded region is the body's answer.
  bcs.push_back(condition(ConditionKind::BodyForce, bcs[1].points, {true, true, true}, {1e3, 0, 0}, 0));
  VerletIntegrator verlet(s, bcs);
  verlet.start(0.0);
  const double dt = 0.8 * stable_time_step(s.points, s.bonds, s.material.density);
  while (verlet.time() < 2 * T) verlet.step(dt);
  const Vec3 fixed = verlet.reactions()[0], pulled = verlet.reactions()[1];
  const double u = v * ramp_integral(verlet.time(), T);
  const double stored = elastic_energy(s.points, s.bonds, s.material.law);
  // measured 8e-5; 1e-3 allows the stress waves a pull of 10 transits leaves behind
  EXPECT_TRUE(near_rel(-0.5 * pulled[0] * u, stored, 1e-3)) << -0.5 * pulled[0] * u / stored;
  // measured 1.2e-4 of the load; 1e-3 allows the same waves' inertia
  EXPECT_NEAR(fixed[0] + pulled[0], 0.0, 1e-3 * std::abs(pulled[0])) << (fixed[0] + pulled[0]) / pulled[0];
  // The force arrays after the step do hold the body force (6 points x 1e3 N/m^3 x 1 m^3, a
  // twentieth of the load): the reaction is their sum less it, to the round-off of the load.
  const Vec3 with_body_force = region_force(s.points, bcs[1].points);
  EXPECT_NEAR(with_body_force[0] - pulled[0], 6e3, 1e-9 * std::abs(pulled[0]));
}

TEST(Conditions, BoundaryPowerIsMinusReactionDotPrescribedVelocityPlusBodyForcePower) {
  Solid s = block(4, 3, 2);
  auto& p = s.points;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = 0.1 * i;
    p.vy[i] = -0.2 + 0.01 * i;
    p.vz[i] = 0.3;
    p.volume[i] = 1.0 + 0.5 * static_cast<double>(i % 2);
  }
  const double T = 0.4, t = 0.1, r = ramp_factor(t, T);
  const std::vector<BoundaryCondition> bcs{
      condition(ConditionKind::Fixed, {0, 1}, {true, true, true}, {0, 0, 0}, 0),
      condition(ConditionKind::Velocity, {2, 3}, {true, false, true}, {2.0, 5.0, -1.0}, T),
      condition(ConditionKind::BodyForce, {4, 5, 6}, {false, true, true}, {7.0, 11.0, 13.0}, T)};
  const std::vector<Vec3> reactions{{100, 200, 300}, {3.0, 4.0, 5.0}, {1e6, 1e6, 1e6}};
  // By hand: the velocity condition's prescribed components x and z (y is free: its 5 m/s
  // and reaction 4 N do nothing), the body force's y and z on each of its points.
  double hand = -(3.0 * 2.0 * r + 5.0 * -1.0 * r);
  for (const std::int32_t i : {4, 5, 6}) hand += p.volume[i] * r * (11.0 * p.vy[i] + 13.0 * p.vz[i]);
  // the same few products, summed perhaps in another order: 1e-12 allows their rounding
  EXPECT_NEAR(boundary_power(p, bcs, reactions, t), hand, 1e-12 * std::abs(hand));
  // After the ramp the factor is 1; before t = 0 nothing is put in.
  double full = -(3.0 * 2.0 + 5.0 * -1.0);
  for (const std::int32_t i : {4, 5, 6}) full += p.volume[i] * (11.0 * p.vy[i] + 13.0 * p.vz[i]);
  EXPECT_NEAR(boundary_power(p, bcs, reactions, 2 * T), full, 1e-12 * std::abs(full));
  EXPECT_EQ(boundary_power(p, bcs, reactions, 0.0), 0.0);
}

TEST(Conditions, ConstrainedKineticEnergyCountsOnlyPrescribedVelocityComponents) {
  Solid s = block(4, 3, 2);
  auto& p = s.points;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = 1.0 + i;
    p.vy[i] = 2.0;
    p.vz[i] = -3.0;
    p.volume[i] = 0.5 + 0.25 * static_cast<double>(i % 4);
  }
  const double rho = 917.0;
  const std::vector<BoundaryCondition> bcs{
      condition(ConditionKind::Fixed, {0, 1}, {true, true, true}, {0, 0, 0}, 0),  // holds v = 0: nothing
      condition(ConditionKind::Velocity, {2, 3, 4}, {false, true, true}, {0, 1, 1}, 0),
      condition(ConditionKind::BodyForce, {5, 6}, {true, true, true}, {1, 1, 1}, 0)};
  double hand = 0.0;
  for (const std::int32_t i : {2, 3, 4}) hand += 0.5 * rho * p.volume[i] * (2.0 * 2.0 + 3.0 * 3.0);  // y and z only
  EXPECT_NEAR(constrained_kinetic_energy(p, bcs, rho), hand, 1e-13 * hand);                          // six terms: rounding only
}

TEST(Conditions, AddBodyForcesAddsTheRampedDensityToTheNamedComponents) {
  Solid s = block(4, 3, 2);
  auto& p = s.points;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.fx[i] = 1;
    p.fy[i] = 2;
    p.fz[i] = 3;
  }
  const double T = 0.2, t = 0.05, r = ramp_factor(t, T);
  const std::vector<BoundaryCondition> bcs{
      condition(ConditionKind::BodyForce, {1, 2}, {true, false, true}, {10, 20, 30}, T),
      condition(ConditionKind::BodyForce, {2, 5}, {false, true, false}, {0, 40, 0}, 0),  // overlaps point 2: adds
      condition(ConditionKind::Velocity, {7}, {true, true, true}, {9, 9, 9}, 0)};        // not a force
  add_body_forces(p, bcs, t);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool a = i == 1 || i == 2, b = i == 2 || i == 5;
    EXPECT_DOUBLE_EQ(p.fx[i], 1 + (a ? 10 * r : 0)) << i;
    EXPECT_DOUBLE_EQ(p.fy[i], 2 + (b ? 40 : 0)) << i;
    EXPECT_DOUBLE_EQ(p.fz[i], 3 + (a ? 30 * r : 0)) << i;
  }
}

TEST(Conditions, ABodyForceOnAFreeBodyGivesItTheMomentumOfTheRampIntegral) {
  // Newton: d(momentum)/dt = sum V b r(t) (bond forces cancel), so momentum = b V D(t) along
  // the named component and none along the others, whatever the bonds do meanwhile.
  Solid s = block(5, 4, 2);
  const double b = 2e4, T = 0.03;
  const auto half = points_in_box(s.points, Box{{0, 0, 0}, {2.5, 4, 2}});  // uneven: it also shears the body
  const std::vector<BoundaryCondition> bcs{condition(ConditionKind::BodyForce, half, {false, true, false}, {b, b, b}, T)};
  VerletIntegrator verlet(s, bcs);
  verlet.start(0.0);
  const double dt = 0.8 * stable_time_step(s.points, s.bonds, s.material.density);
  const double volume = static_cast<double>(half.size());  // unit spacing
  for (int n = 0; n < 60; ++n) verlet.step(dt);
  const auto m = momentum(s.points, s.material.density);
  const double expected = b * volume * ramp_integral(verlet.time(), T);
  // measured 3.5e-8; 1e-6 allows the trapezoid rule Verlet applies to r(t), whose dt^2 term
  // (Euler-Maclaurin: dt^2 (r'(T) - r'(0)) / 12) vanishes as the ramp is flat at both ends
  EXPECT_TRUE(near_rel(m[1], expected, 1e-6)) << m[1] / expected;
  // measured 1e-17 of the y momentum; 1e-12 allows the round-off of the bond forces' cancelling
  EXPECT_LT(std::abs(m[0]), 1e-12 * expected);
  EXPECT_LT(std::abs(m[2]), 1e-12 * expected);
}

TEST(Conditions, TheLedgersWorkIsTheEnergyTheBodyGains) {
  // The run's energy balance (peri::Ledger's boundary work, as a run keeps it): the trapezoid
  // sum of boundary_power plus the change of constrained_kinetic_energy equals the change of
  // kinetic + elastic energy of a bar fixed at one end and pulled at the other (elastic, so
  // nothing is lost), and for a slow pull it equals int F du = F u / 2 of the final reaction
  // (Clapeyron).
  Solid s = block(12, 3, 2);
  const double v = 0.02, T = 0.05;
  const std::vector<BoundaryCondition> bcs = fixed_and_pulled(s, 12, v, T, {true, false, false});
  VerletIntegrator verlet(s, bcs);
  verlet.start(0.0);
  const double e0 = total_energy(s);
  Ledger ledger, flipped;  // flipped: fed the wrong sign of the reaction's power
  const double power0 = boundary_power(s.points, bcs, verlet.reactions(), 0.0);
  const double kinetic0 = constrained_kinetic_energy(s.points, bcs, s.material.density);
  ledger.start_boundary_work(power0, kinetic0);
  flipped.start_boundary_work(-power0, kinetic0);
  const double dt = 0.8 * stable_time_step(s.points, s.bonds, s.material.density);
  while (verlet.time() < 2 * T) {
    verlet.step(dt);
    const double p_now = boundary_power(s.points, bcs, verlet.reactions(), verlet.time());
    const double k_now = constrained_kinetic_energy(s.points, bcs, s.material.density);
    ledger.add_boundary_step(dt, p_now, k_now);
    flipped.add_boundary_step(dt, -p_now, k_now);
  }
  const double work = ledger.boundary_work, work_flipped = flipped.boundary_work;
  const double gained = total_energy(s) - e0;
  // measured 8e-6 of the energy gained; 1e-4 allows Verlet's O(dt^2) energy error
  EXPECT_TRUE(near_rel(work, gained, 1e-4)) << work / gained;
  // Negative control: with the reaction's sign flipped the work is -1.0 of the energy gained.
  EXPECT_FALSE(near_rel(work_flipped, gained, 0.5)) << work_flipped / gained;
  // Clapeyron: u = v D(t) at the pulled end, F its reaction's x (quasi-static: the pull lasts
  // ~5 wave transits). measured 0.53 %; 2 % allows the inertia of the pull and its stress waves
  const double u = v * ramp_integral(verlet.time(), T);
  EXPECT_TRUE(near_rel(work, 0.5 * -verlet.reactions()[1][0] * u, 0.02)) << work / (0.5 * -verlet.reactions()[1][0] * u);
}
