// Rigid floes that touch (approx/sleeping_floes.hpp, rigid_touching): the measures of how near
// a point's bonds are to breaking; two floes that collide far from the hull stay rigid, their
// bonds never computed, and exchange their momenta as two rigid elastic bodies must; a rigid
// floe turns back into peridynamics at the first decision at which a point's load reaches the
// bound; a strained piece does not turn rigid.
#include <gtest/gtest.h>

#include <algorithm>

#include "approx/sleeping_floes.hpp"
#include "coupling/coupling_support.hpp"
#include "peri/measures.hpp"
#include "tolerance.hpp"

using namespace periship;
using periship::test::near_rel;
using V3 = Eigen::Vector3d;

namespace {

// Two floes of the coupling box's kind (1 m x 1 m x 0.5 m, E = 18 MPa) on the x axis far from
// the hull, the first at x in [20, 21] moving at `speed` toward the second, `gap` beyond it, at rest.
struct TwoFloes {
  periship::test::CoupledBox box;
  std::unique_ptr<forces::IceContact> contact;
  std::size_t first_count = 0;
  TwoFloes(double speed, double gap) : box(false, 1e4, V3(20.0, 0.0, 0.0), V3::Zero()) {
    peri::Solid& ice = box.ice;
    ice.points = peri::Particles{};
    const double a = box.kDx;
    first_count = peri::fill_box(ice.points, peri::Box{{20, 0, 0}, {21, 1, 0.5}}, a, 0);
    peri::fill_box(ice.points, peri::Box{{21 + gap, 0, 0}, {22 + gap, 1, 0.5}}, a, 1);
    ice.build_bonds();
    for (std::size_t i = 0; i < first_count; ++i) ice.points.vx[i] = speed;
    contact = std::make_unique<forces::IceContact>(forces::ContactOptions{},
                                                   peri::micromodulus(ice.material, ice.family.horizon_factor * a),
                                                   ice.material.law.s0_compression);
  }
  void start(approx::SleepingFloes* sleeping) {
    box.coupling = std::make_unique<coupling::ShipIceCoupling>(box.ice, box.conditions, *box.ship, *box.hull, contact.get(),
                                                               nullptr, sleeping);
    box.coupling->start();
  }
  approx::SleepingFloes sleeping(double rigid_below) const {
    approx::SleepOptions o;
    o.enabled = true;
    o.activation_distance = 0.5;
    o.check_every = 1;
    o.quiet_checks = 1;
    o.rigid_touching = true;
    o.rigid_below = rigid_below;
    return {o, box.ice, box.conditions, ship::HullFootprint(box.ship->body().body_mesh(), -1, 1, 0.5, 0.05), nullptr};
  }
  // x momentum of each floe, kg m/s.
  std::pair<double, double> momenta() const {
    const peri::Particles& p = box.ice.points;
    double first = 0.0, second = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      (i < first_count ? first : second) += box.ice.material.density * p.volume[i] * p.vx[i];
    return {first, second};
  }
  // The largest load fraction of a point of a rigid floe (its bonds frozen), now.
  double peak_load_fraction() const {
    const peri::Solid& ice = box.ice;
    if (!ice.active.some_rigid) return 0.0;
    std::vector<std::uint8_t> deforming(ice.points.size(), 0);
    for (const std::int32_t i : ice.active.deforming) deforming[i] = 1;
    double peak = 0.0;
    for (std::size_t i = 0; i < ice.points.size(); ++i)
      if (!deforming[i]) peak = std::max(peak, peri::load_stretch_fraction(ice.points, ice.bonds, ice.material.law, i));
    return peak;
  }
};

// Stretch of 0.1 s0t closing a gap of 3 cm at 0.02 m/s; impact stress rho c v = 2.5 kPa, strain
// 1.4e-4 = 0.23 s0t at the contact's face.
constexpr double kSpeed = 0.02, kGap = 0.03;
constexpr int kSteps = 5000;  // 4.8 s at dt = 0.96 ms: closes the gap, collides, separates

}  // namespace

TEST(RigidTouching, TheStretchTestIsThatOfAUniformStrainAndTheLoadFractionThatOfAForceCarriedInLine) {
  periship::test::CoupledBox box(false, 1e4, V3(0, 0, 0), V3::Zero());
  peri::Solid& s = box.ice;
  const peri::PmbLaw& law = s.material.law;
  const std::size_t i = 21;  // an inner point of the 4 x 4 x 2 block
  peri::Particles stretched = s.points;
  for (std::size_t k = 0; k < stretched.size(); ++k) stretched.x[k] *= 1.0 + 0.5 * law.s0_tension;  // uniaxial in x
  // The bonds along x stretch by the full 0.5 s0t; oblique ones less.
  EXPECT_TRUE(peri::any_bond_beyond(stretched, s.bonds, law, i, 0.499));
  EXPECT_FALSE(peri::any_bond_beyond(stretched, s.bonds, law, i, 0.501));
  peri::Particles squeezed = s.points;
  for (std::size_t k = 0; k < squeezed.size(); ++k) squeezed.x[k] *= 1.0 - 0.5 * law.s0_compression;
  EXPECT_TRUE(peri::any_bond_beyond(squeezed, s.bonds, law, i, 0.499));
  EXPECT_FALSE(peri::any_bond_beyond(squeezed, s.bonds, law, i, 0.501));
  EXPECT_FALSE(peri::any_bond_beyond(s.points, s.bonds, law, i, 1e-6)) << "undeformed";
  // Broken bonds do not count: the stretched point with its x bonds cut.
  for (const std::int64_t k : s.bonds.of(i)) {
    const std::int32_t j = s.bonds.neighbour[k];
    if (std::abs(s.points.y[j] - s.points.y[i]) < 1e-9 && std::abs(s.points.z[j] - s.points.z[i]) < 1e-9)
      s.bonds.stiffness[k] = 0;
  }
  EXPECT_FALSE(peri::any_bond_beyond(stretched, s.bonds, law, i, 0.499)) << "only oblique bonds left, stretched less";
  // A force density f on the point: |f| / (s0t sum_j k_ij), by hand.
  double stiffness = 0.0;
  for (const std::int64_t k : s.bonds.of(i)) stiffness += s.bonds.stiffness[k];
  s.points.fx[i] = 3.0;
  s.points.fy[i] = -4.0;
  EXPECT_TRUE(near_rel(peri::load_stretch_fraction(s.points, s.bonds, law, i), 5.0 / (law.s0_tension * stiffness), 1e-6));
}

TEST(RigidTouching, TwoFloesCollidingFarFromTheHullStayRigidAndExchangeTheirMomentaAsRigidBodiesDo) {
  TwoFloes rigid(kSpeed, kGap), full(kSpeed, kGap);
  approx::SleepingFloes sleeping = rigid.sleeping(0.25);
  rigid.start(&sleeping);
  full.start(nullptr);
  const double p0 = rigid.momenta().first;
  int rigid_steps = 0, touching_steps = 0;
  double peak = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    rigid.box.coupling->substep(rigid.box.dt);
    full.box.coupling->substep(full.box.dt);
    peak = std::max(peak, rigid.peak_load_fraction());
    rigid_steps += sleeping.rigid_pieces() == 2;
    touching_steps += rigid.contact->pairs_in_contact(rigid.box.ice.points) > 0;
    if (k > 0) {
      ASSERT_EQ(sleeping.deforming_fraction(), 0.0) << "a bond computed at step " << k;
    }
  }
  EXPECT_GE(touching_steps, 10) << "the floes must have collided";  // measured 25 steps in contact
  EXPECT_GE(rigid_steps, touching_steps) << "rigid all through the contact";
  EXPECT_EQ(sleeping.wakes(), 0);
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(peak, 0.25);  // measured 0.033
  // Equal rigid bodies, head on, a conservative contact: the first stops and the second takes
  // its momentum. Measured 2.4e-4 of it left in the first: the integration error of the 25
  // steps of contact; 1e-3 (4x) for it.
  const auto [a, b] = rigid.momenta();
  EXPECT_NEAR(a + b, p0, 1e-12 * p0) << "momentum across the contact";
  EXPECT_NEAR(a, 0.0, 1e-3 * p0);
  EXPECT_NEAR(b, p0, 1e-3 * p0);
  // Full peridynamics: the elastic floes ring after the impact and keep part of the energy
  // as vibration, so the second floe takes a little less. Measured 0.9865 of the momentum
  // against the rigid 1.0002; 0.05 (3.6x the difference).
  const auto [fa, fb] = full.momenta();
  EXPECT_NEAR(fa + fb, p0, 1e-12 * p0);
  EXPECT_NEAR(fb, b, 0.05 * p0);
  rigid.box.coupling->update_energies();
  const peri::Ledger& l = rigid.box.coupling->ledger();
  // The contact's integration error again, booked nowhere: measured 4.7e-4 of the energy.
  EXPECT_LT(std::abs(l.residual()), 1e-3 * l.initial_energy);
  // measured 0: they turned rigid asleep, moving rigidly and undeformed; 1e-12 of the energy for round-off
  EXPECT_NEAR(l.sleep_loss, 0.0, 1e-12 * l.initial_energy) << "nothing to drop";
}

TEST(RigidTouching, ARigidFloeTurnsBackIntoPeridynamicsAtTheFirstDecisionItsLoadReachesTheBound) {
  // The collision above with the bound below its peak load: the bodies must turn back into
  // peridynamics at the decision after the step at which a point's load fraction first
  // reaches the bound, and not before.
  TwoFloes probe(kSpeed, kGap);
  approx::SleepingFloes unbounded = probe.sleeping(1.0);
  probe.start(&unbounded);
  double peak = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    probe.box.coupling->substep(probe.box.dt);
    peak = std::max(peak, probe.peak_load_fraction());
  }
  const double bound = 0.5 * peak;
  TwoFloes run(kSpeed, kGap);
  approx::SleepingFloes sleeping = run.sleeping(bound);
  run.start(&sleeping);
  // The decision at a step's end sees the forces of its end; a wake leaves them as they are,
  // and while the floes are rigid every point's forces are external (no bond loop writes them).
  int first_over = -1, first_wake = -1;
  for (int k = 0; k < kSteps && first_wake < 0; ++k) {
    run.box.coupling->substep(run.box.dt);
    const peri::Solid& ice = run.box.ice;
    double load = 0.0;
    for (std::size_t i = 0; i < ice.points.size(); ++i)
      load = std::max(load, peri::load_stretch_fraction(ice.points, ice.bonds, ice.material.law, i));
    if (first_over < 0 && load >= bound) first_over = k;
    if (sleeping.wakes() > 0) first_wake = k;
  }
  EXPECT_GE(first_wake, 0) << "the load reached " << peak << ", twice the bound";
  EXPECT_EQ(first_wake, first_over);
  EXPECT_GT(sleeping.deforming_fraction(), 0.0);
}

TEST(RigidTouching, APieceStrainedBeyondTheBoundStaysInPeridynamicsWhileTheOneItTouchesTurnsRigid) {
  // Two floes 3 cm closer than the lattice (so they touch), the first stretched along x by a
  // fraction e of s0t about its own centre; decided after one step, with the bound at 0.5.
  for (const double e : {0.6, 0.4}) {
    TwoFloes two(0.0, -0.03);
    peri::Particles& p = two.box.ice.points;
    for (std::size_t i = 0; i < two.first_count; ++i)
      p.x[i] = 20.5 + (p.x[i] - 20.5) * (1.0 + e * two.box.ice.material.law.s0_tension);
    approx::SleepingFloes sleeping = two.sleeping(0.5);
    two.start(&sleeping);
    two.box.coupling->substep(two.box.dt);
    ASSERT_GT(two.contact->pairs_in_contact(p), 0u) << "the floes must touch";
    const double first_share = static_cast<double>(two.first_count) / static_cast<double>(p.size());
    if (e > 0.5) {
      EXPECT_EQ(sleeping.rigid_pieces(), 1u) << "the unstrained one";
      EXPECT_DOUBLE_EQ(sleeping.deforming_fraction(), first_share) << "the strained one deforms";
    } else {
      EXPECT_EQ(sleeping.rigid_pieces(), 2u) << "both below the bound";
      EXPECT_EQ(sleeping.deforming_fraction(), 0.0);
    }
  }
}
