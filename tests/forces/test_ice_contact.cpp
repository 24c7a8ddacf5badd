// Ice-ice contact: the pair list against a brute-force search, the pair force against its
// formula, and a head-on collision of two floes against the conservation laws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "forces/ice_contact.hpp"
#include "peri/lattice.hpp"
#include "peri/material.hpp"
#include "peri/measures.hpp"
#include "peri/stable_time_step.hpp"
#include "peri/verlet.hpp"
#include "thread_count.hpp"
#include "tolerance.hpp"

using namespace periship;
using periship::test::near_rel;

namespace {

double micromodulus_of(const peri::Solid& s, double dx) { return peri::micromodulus(s.material, s.family.horizon_factor * dx); }

// Two floes of 4 x 4 x 2 points (dx = 0.25 m) a gap `gap` apart along x, soft (E = 18 MPa: the
// contact law scales with c, so the test keeps its meaning at a 10x larger step).
peri::Solid two_floes(double gap) {
  peri::Solid s;
  s.material.youngs_modulus = 1.8e7;
  s.fracture = false;
  peri::fill_box(s.points, peri::Box{{0, 0, 0}, {1, 1, 0.5}}, 0.25, 0);
  peri::fill_box(s.points, peri::Box{{1 + gap, 0, 0}, {2 + gap, 1, 0.5}}, 0.25, 1);
  s.build_bonds();
  return s;
}

struct Sums {
  double px = 0, py = 0, pz = 0, scale = 0;
};
Sums momentum_of(const peri::Solid& s) {
  Sums m;
  const auto& p = s.points;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double mass = s.material.density * p.volume[i];
    m.px += mass * p.vx[i];
    m.py += mass * p.vy[i];
    m.pz += mass * p.vz[i];
    m.scale += mass * std::abs(p.vx[i]);
  }
  return m;
}

struct Collision {
  double worst_momentum = 0.0;  // max |P(t) - P(0)| / sum |m v|
  double worst_energy = 0.0;    // max |E(t) - E(0)| / E(0)
  double least_distance = 1e9;  // between points of the two floes, m
  double va_end = 0, vb_end = 0;
  double vibration = 0.0;      // energy left in the floes beyond their translation, / E(0)
  double rigid_overlap = 0.0;  // the rigid floes' deepest overlap d - r (closed form), m
  std::int64_t rebuilds = 0;
};

Collision collide(double dt_fraction) {
  peri::Solid s = two_floes(0.30);
  for (std::size_t i = 0; i < s.points.size(); ++i) s.points.vx[i] = s.points.body[i] == 0 ? 0.5 : -0.5;
  forces::IceContact contact({}, micromodulus_of(s, 0.25), s.material.law.s0_compression);
  const std::vector<peri::BoundaryCondition> none;
  peri::VerletIntegrator verlet(s, none);
  verlet.add_force_stage([&](peri::Particles& p, double) { contact.add_forces(p, s.bonds); });
  verlet.start(0.0);
  const double dt = dt_fraction * peri::stable_time_step(s.points, s.bonds, s.material.density);
  auto energy = [&] {
    return peri::kinetic_energy(s.points, s.material.density) + peri::elastic_energy(s.points, s.bonds, s.material.law) +
           contact.potential_energy(s.points);
  };
  const Sums p0 = momentum_of(s);
  const double e0 = energy();
  Collision c;
  const long steps = static_cast<long>(std::ceil(1.2 / dt));  // closing 0.3 m at 1 m/s, contact, apart
  for (long n = 0; n < steps; ++n) {
    verlet.step(dt);
    const Sums p = momentum_of(s);
    c.worst_momentum = std::max(c.worst_momentum, std::hypot(p.px - p0.px, p.py - p0.py, p.pz - p0.pz) / p0.scale);
    if (n % 10 == 0) {
      c.worst_energy = std::max(c.worst_energy, std::abs(energy() - e0) / e0);
      for (std::size_t i = 0; i < s.points.size(); ++i)
        for (std::size_t j = 0; j < s.points.size(); ++j)
          if (s.points.body[i] == 0 && s.points.body[j] == 1)
            c.least_distance = std::min(c.least_distance, std::hypot(s.points.x[j] - s.points.x[i], s.points.y[j] - s.points.y[i],
                                                                     s.points.z[j] - s.points.z[i]));
    }
  }
  double va = 0, vb = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) (s.points.body[i] == 0 ? va : vb) += s.points.vx[i] / 32.0;
  c.va_end = va;
  c.vb_end = vb;
  c.rebuilds = contact.rebuilds();
  // What the floes keep beyond their translation (vibration and rotation, elastic and contact
  // energy), as a fraction of E(0): E(end) less 1/2 M (va^2 + vb^2), M = rho * 0.5 m^3 each.
  const double floe_mass = s.material.density * 0.5;
  c.vibration = (energy() - 0.5 * floe_mass * (va * va + vb * vb)) / e0;
  // Rigid floes would meet on their 4 x 2 facing points at once and stop with all of E(0) in
  // those 8 pairs: 8 * 1/2 c_sh V^2 d (1 - r/d)^2 = E(0), c_sh = 5 c, V = dx^3, d = 0.9 dx.
  const double c_sh = forces::ContactOptions{}.stiffness_factor * micromodulus_of(s, 0.25), v = 0.25 * 0.25 * 0.25;
  const double d = forces::ContactOptions{}.distance_factor * 0.25;
  c.rigid_overlap = d * std::sqrt(2.0 * e0 / (8.0 * c_sh * v * v * d));
  return c;
}

}  // namespace

TEST(IceContact, PairListEqualsBruteForceAndSkipsIntactBonds) {
  peri::Solid s = two_floes(0.2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jiggle(-0.06, 0.06);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    s.points.x[i] += jiggle(rng);
    s.points.y[i] += jiggle(rng);
  }
  // Break the bonds of point 5 within its floe: its lattice neighbours become candidates.
  for (const std::int64_t k : s.bonds.of(5)) {
    s.bonds.stiffness[k] = 0;
    const auto j = static_cast<std::size_t>(s.bonds.neighbour[k]);
    for (const std::int64_t q : s.bonds.of(j))
      if (s.bonds.neighbour[q] == 5) s.bonds.stiffness[q] = 0;
  }
  const double reach_factor = 1.3;
  // Built by two threads (each lists its share of the points), then checked point by point;
  // one and three threads must give the same list.
  std::vector<std::int64_t> offset;
  std::vector<std::int32_t> other;
  const test::ThreadCount restore(2);
  forces::IceContact::candidate_pairs(s.points, s.bonds, reach_factor, offset, other);
  for (const int threads : {1, 3}) {
    restore.set(threads);
    std::vector<std::int64_t> offset_n;
    std::vector<std::int32_t> other_n;
    forces::IceContact::candidate_pairs(s.points, s.bonds, reach_factor, offset_n, other_n);
    EXPECT_EQ(offset, offset_n) << threads << " threads";
    EXPECT_EQ(other, other_n) << threads << " threads";
  }
  std::size_t expected_total = 0, with_five = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    std::vector<std::int32_t> brute;
    for (std::size_t j = 0; j < s.points.size(); ++j) {
      if (j == i) continue;
      const double r = std::hypot(s.points.x[j] - s.points.x[i], s.points.y[j] - s.points.y[i], s.points.z[j] - s.points.z[i]);
      bool bonded = false;
      for (const std::int64_t k : s.bonds.of(i))
        bonded = bonded || (s.bonds.neighbour[k] == static_cast<std::int32_t>(j) && s.bonds.stiffness[k] != 0);
      if (r < reach_factor * 0.25 && !bonded) brute.push_back(static_cast<std::int32_t>(j));
    }
    const std::vector<std::int32_t> listed(other.begin() + offset[i], other.begin() + offset[i + 1]);
    EXPECT_EQ(listed, brute) << "point " << i;
    expected_total += brute.size();
    if (i == 5) with_five = brute.size();
  }
  EXPECT_EQ(other.size(), expected_total);
  EXPECT_GT(with_five, 0u) << "the broken point must have candidates";  // measured 7
}

// While floes sleep the test of whether to rebuild reads only the awake points: a sleeping
// point moves only when the sleeping floes catch up, and they say so (ActivePoints::sleeper_moves).
TEST(IceContact, WhileFloesSleepTheRebuildTestReadsTheAwakePointsAndAllOnceTheSleepersMove) {
  peri::Solid s = two_floes(0.5);                // farther apart than the list's reach
  const std::size_t half = s.points.size() / 2;  // floe A: [0, half), floe B (asleep): the rest
  auto& a = s.active;
  a.some_asleep = true;
  for (std::size_t i = 0; i < half; ++i) a.awake.push_back(static_cast<std::int32_t>(i));
  a.awake_ranges = {{0, static_cast<std::int32_t>(half)}};
  a.asleep_flag.assign(s.points.size(), 0);
  for (std::size_t i = half; i < s.points.size(); ++i) a.asleep_flag[i] = 1;
  const double micromodulus = micromodulus_of(s, 0.25);
  forces::IceContact contact({}, micromodulus, 0.003);
  contact.add_forces(s.points, s.bonds, a);
  ASSERT_EQ(contact.rebuilds(), 1);
  auto pairs_across = [&] {
    std::size_t n = 0;
    contact.for_each_pair_within_reach(s.points, [&](std::int32_t i, std::int32_t j) {
      n += (i < static_cast<std::int32_t>(half)) != (j < static_cast<std::int32_t>(half));
    });
    return n;
  };
  EXPECT_EQ(pairs_across(), 0u);
  // The sleeping floe B jumps to 0.22 m from A (nearest points), as a catch-up of the sleeping
  // floes moves it.
  for (std::size_t i = half; i < s.points.size(); ++i) s.points.x[i] -= 0.53;
  contact.add_forces(s.points, s.bonds, a);
  EXPECT_EQ(contact.rebuilds(), 1) << "only the awake points are read between catch-ups";
  ++a.sleeper_moves;  // what the sleeping floes' catch-up does
  contact.add_forces(s.points, s.bonds, a);
  EXPECT_EQ(contact.rebuilds(), 2) << "after a catch-up every point is read";
  // The list now holds what a search from scratch finds across the gap (within reach: the
  // contact distance plus half the skin, 0.9 + 0.045 dx by default).
  const forces::ContactOptions o;
  const double reach = (o.distance_factor + 0.5 * o.skin_factor) * 0.25;
  std::size_t brute = 0;
  for (std::size_t i = 0; i < half; ++i)
    for (std::size_t j = half; j < s.points.size(); ++j)
      brute += std::hypot(s.points.x[j] - s.points.x[i], s.points.y[j] - s.points.y[i], s.points.z[j] - s.points.z[i]) < reach;
  EXPECT_GT(brute, 0u);  // measured 8 pairs across the gap
  EXPECT_EQ(pairs_across(), brute);
  // An awake point that moves more than half the skin is seen at once.
  s.points.y[3] += 0.6 * o.skin_factor * 0.25;
  contact.add_forces(s.points, s.bonds, a);
  EXPECT_EQ(contact.rebuilds(), 3);
}

TEST(IceContact, PairForceIsRepulsiveEqualAndOppositeAndMatchesItsFormula) {
  peri::Solid s;
  s.points.add(0.0, 0.0, 0.0, 0.25, 0);
  s.points.add(0.06, 0.08, 0.0, 0.25, 1);  // r = 0.1 m, d = 0.225 m
  s.build_bonds();
  const double c = 1e12;
  forces::IceContact contact({}, c, 0.003);
  contact.add_forces(s.points, s.bonds);
  const double v = 0.25 * 0.25 * 0.25, d = 0.225, r = 0.1;
  const double magnitude = 5 * c * (1 - r / d) * v;  // force density, N/m^3
  // measured 1.5e-16 and 0; 1e-14: a few roundings of the same formula in another order
  EXPECT_TRUE(near_rel(s.points.fx[0], -magnitude * 0.6, 1e-14));
  EXPECT_TRUE(near_rel(s.points.fy[0], -magnitude * 0.8, 1e-14));
  EXPECT_EQ(s.points.fx[1], -s.points.fx[0]);
  EXPECT_EQ(s.points.fy[1], -s.points.fy[0]);
  EXPECT_TRUE(near_rel(contact.potential_energy(s.points), 0.5 * 5 * c * v * v * d * (1 - r / d) * (1 - r / d), 1e-14));
  EXPECT_EQ(contact.pairs_in_contact(s.points), 1u);
}

TEST(IceContact, ASkinTooWideForTheBreakingStretchIsRefused) {
  forces::ContactOptions o;
  o.skin_factor = 0.12;
  EXPECT_THROW(forces::IceContact(o, 1.0, 0.003133), std::invalid_argument);
}

// Two floes head-on conserve momentum, separate, and do not pass through each other; without
// fracture or damping the energy is conserved within 0.25 %. (The order of the energy error is
// not clean here: the force has a kink at r = d, and over 0.2, 0.1, 0.05 of the stable step
// the error fell 4.4x then 2.3x.) The contact law is conservative (no damping, friction 0), so
// for equal masses the closed form is an exchange of speeds, +-0.5 m/s, less what the floes
// keep as vibration: they leave at 0.5 sqrt(1 - E_vib / E(0)) m/s, E_vib measured 5.3 % of
// E(0) at 0.5, 0.25 and 0.125 of the stable step alike (so not a step error): the speed after
// is 0.4865 m/s, 2.7 % below 0.5, because the PD floes ring after the impact.
TEST(IceContact, TwoFloesCollidingHeadOnConserveMomentumAndEnergyAndSeparate) {
  const Collision coarse = collide(0.5), fine = collide(0.25);
  std::printf(
      "[measured] head-on: momentum %.2e, energy %.2e at 0.5 dt_stable; least distance %.4f m (rigid %.4f m), "
      "v after %.5f / %.5f m/s, vibration %.4f of E0 (%.4f at dt/2), %lld list builds\n",
      coarse.worst_momentum, coarse.worst_energy, coarse.least_distance, 0.225 - coarse.rigid_overlap, coarse.va_end,
      coarse.vb_end, coarse.vibration, fine.vibration, static_cast<long long>(coarse.rebuilds));
  // measured 1.6e-15; 1e-13 leaves 60x for round-off summed in another order (SIMD width, FMA)
  EXPECT_LT(coarse.worst_momentum, 1e-13);
  // measured 1.24e-3; 2.5e-3 (2x): the error is the step's, repeatable; the margin covers the
  // kink's erratic order should the step move by its last bits on another machine
  EXPECT_LT(coarse.worst_energy, 2.5e-3);
  const double exchanged = 0.5 * std::sqrt(1.0 - coarse.vibration);
  // measured 8.4e-5 (2.3e-4 at dt/2); 1e-3: a relative energy error e moves the speed by e/2,
  // and the energy's worst error over the run is 1.24e-3 (bound 2.5e-3 above)
  EXPECT_TRUE(near_rel(coarse.vb_end, exchanged, 1e-3));
  EXPECT_TRUE(near_rel(-coarse.va_end, exchanged, 1e-3));
  // Negative control: the rigid closed form without the vibration (0.5 m/s) is 2.7 % off, far
  // outside that tolerance, so the check sees the energy the floes keep.
  EXPECT_FALSE(near_rel(coarse.vb_end, 0.5, 1e-3));
  // measured 0.34 % apart at 0.5 and 0.25 of the stable step; 2 %: the vibration is physical,
  // a step error would change with the step (the energy error fell 4x here)
  EXPECT_TRUE(near_rel(fine.vibration, coarse.vibration, 0.02));
  // Deepest overlap d - r against the rigid floes' closed form: measured 0.0038 m, 0.77 of it
  // (the floes' own compression takes part of the energy); never deeper than rigid floes go.
  EXPECT_LT(0.225 - coarse.least_distance, coarse.rigid_overlap);
}

// Friction: a point sliding past another at 0.2 m/s while pressed feels mu times the normal
// force against its sliding, the pair's forces stay equal and opposite, and the power they
// take is mu |f_n| times the sliding speed.
TEST(IceContact, FrictionOpposesSlidingWithMuTimesTheNormalForce) {
  peri::Solid s;
  s.points.add(0.0, 0.0, 0.0, 0.25, 0);
  s.points.add(0.1, 0.0, 0.0, 0.25, 1);
  s.points.vy[0] = 0.2;
  s.build_bonds();
  forces::ContactOptions o;
  o.friction = 0.3;
  forces::IceContact contact(o, 1e12, 0.003);
  contact.add_forces(s.points, s.bonds);
  const double normal = 5e12 * (1 - 0.1 / 0.225) * 0.25 * 0.25 * 0.25;
  // measured 0; 1e-12 for the rounding of the formula in another order
  EXPECT_TRUE(near_rel(s.points.fx[0], -normal, 1e-12));
  EXPECT_TRUE(near_rel(s.points.fy[0], -0.3 * normal, 1e-12));
  EXPECT_EQ(s.points.fy[1], -s.points.fy[0]);
  // The pair's power, f_t . (v_0 - v_1) = -mu |f_n| V |u_t|, counted once though listed from
  // both ends; frictionless, none.
  EXPECT_TRUE(near_rel(contact.dissipation_power(), -0.3 * normal * 0.25 * 0.25 * 0.25 * 0.2, 1e-12));
  forces::IceContact frictionless(forces::ContactOptions{}, 1e12, 0.003);
  frictionless.add_forces(s.points, s.bonds);
  EXPECT_EQ(frictionless.dissipation_power(), 0.0);
}
