// Sleeping floes: the rigid body a piece of ice becomes keeps its momenta, moves as
// full peridynamics moves an intact floe, wakes before the hull touches it, and books the
// energy its transitions drop; the hull's footprint misses no point within the distance; the
// pieces are the connected components of the intact bonds.
#include <gtest/gtest.h>

#include <queue>
#include <random>

#include "approx/sleeping_floes.hpp"
#include "coupling/coupling_support.hpp"
#include "peri/measures.hpp"
#include "tolerance.hpp"

using namespace periship;
using periship::test::near_rel;
using V3 = Eigen::Vector3d;

namespace {

peri::Solid block(double lx, double ly, double lz, double dx) {
  peri::Solid s;
  s.material.youngs_modulus = 1.8e7;
  s.fracture = false;
  peri::fill_box(s.points, peri::Box{{0, 0, 0}, {lx, ly, lz}}, dx, 0);
  s.build_bonds();
  return s;
}

V3 point(const peri::Particles& p, std::size_t i) { return V3(p.x[i], p.y[i], p.z[i]); }

std::vector<std::int32_t> all_points(const peri::Particles& p) {
  std::vector<std::int32_t> v(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) v[i] = static_cast<std::int32_t>(i);
  return v;
}

// Momentum and angular momentum about `c` of the points, and their kinetic energy.
struct Momenta {
  V3 linear = V3::Zero(), angular = V3::Zero();
  double kinetic = 0.0;
};
Momenta momenta(const peri::Particles& p, double density, const V3& c) {
  Momenta m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double mass = density * p.volume[i];
    const V3 v(p.vx[i], p.vy[i], p.vz[i]);
    m.linear += mass * v;
    m.angular += mass * (point(p, i) - c).cross(v);
    m.kinetic += 0.5 * mass * v.squaredNorm();
  }
  return m;
}

approx::SleepOptions eager(double distance) {
  approx::SleepOptions o;
  o.enabled = true;
  o.activation_distance = distance;
  o.check_every = 1;
  o.quiet_checks = 1;
  return o;
}

}  // namespace

TEST(RigidFloe, TakingTheRigidMotionKeepsBothMomentaAndDropsOnlyTheVibration) {
  peri::Solid s = block(1.0, 0.75, 0.5, 0.25);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    s.points.vx[i] = u(rng);
    s.points.vy[i] = u(rng);
    s.points.vz[i] = u(rng);
  }
  const double rho = s.material.density;
  approx::RigidFloe f;
  ASSERT_TRUE(approx::make_rigid_floe(s.points, rho, all_points(s.points), f));
  const Momenta before = momenta(s.points, rho, f.centre);
  const double beyond = approx::kinetic_energy_beyond_rigid(s.points, rho, f);
  approx::write_velocities(f, s.points);
  const Momenta after = momenta(s.points, rho, f.centre);
  // measured 3.6e-15 (1e-16 of the momenta); 1e-12 for the round-off of the 24-point sums
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(after.linear[d], before.linear[d], 1e-12 * before.linear.norm());
    EXPECT_NEAR(after.angular[d], before.angular[d], 1e-12 * before.angular.norm());
  }
  // Pythagoras: the rigid field is the mass-weighted projection of the velocities.
  EXPECT_TRUE(near_rel(after.kinetic + beyond, before.kinetic, 1e-12));  // measured 2.0e-16
  // Independent random velocities put 1 - 6/72 = 0.92 of their energy beyond the 6 rigid dofs
  // of 24 points on average; measured 0.97
  EXPECT_GT(beyond, 0.5 * before.kinetic) << "random velocities are mostly not rigid";
}

TEST(RigidFloe, ATorqueFreeSpinningFloeKeepsItsEnergyAndItsShape) {
  peri::Solid s = block(1.0, 0.75, 0.5, 0.25);  // three different moments of inertia
  approx::RigidFloe f;
  ASSERT_TRUE(approx::make_rigid_floe(s.points, s.material.density, all_points(s.points), f));
  f.angular_momentum = f.rotation * (f.inverse_inertia_body.inverse() * V3(0.3, -0.2, 1.0));
  f.force.setZero();
  f.torque.setZero();
  auto energy = [&] { return 0.5 * f.angular_velocity().dot(f.angular_momentum); };
  const double e0 = energy();
  const double d0 = (point(s.points, 0) - point(s.points, s.points.size() - 1)).norm();
  for (int k = 0; k < 20000; ++k) {  // 20 s at 1 ms: several turns and precessions
    approx::half_kick(f, 1e-3);
    approx::drift(f, 1e-3);
    approx::half_kick(f, 1e-3);
  }
  approx::write_motion(f, s.points);
  // measured 1.4e-9 after 20000 steps; 1e-8: the integrator's error, repeatable, with 7x
  EXPECT_TRUE(near_rel(energy(), e0, 1e-8)) << "rotational energy of a free body";
  // measured 1.2e-14 and 3.5e-14: round-off of 20000 rotations; 1e-12 for another machine's
  EXPECT_TRUE(near_rel((point(s.points, 0) - point(s.points, s.points.size() - 1)).norm(), d0, 1e-12)) << "rigid";
  EXPECT_NEAR((f.rotation.transpose() * f.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(SleepingFloes, PiecesAreTheConnectedComponentsOfTheIntactBonds) {
  peri::Solid s = block(2.0, 1.0, 0.5, 0.25);
  std::mt19937 rng(3);
  std::bernoulli_distribution cut(0.93);
  peri::Bonds& b = s.bonds;
  for (std::size_t i = 0; i < s.points.size(); ++i)  // cut pairs from both ends alike
    for (const std::int64_t k : b.of(i)) {
      const std::int32_t j = b.neighbour[k];
      if (static_cast<std::size_t>(j) < i || !cut(rng)) continue;
      b.stiffness[k] = 0;
      for (const std::int64_t m : b.of(j))
        if (b.neighbour[m] == static_cast<std::int32_t>(i)) b.stiffness[m] = 0;
    }
  const auto piece = approx::pieces_of(b);
  // Reference: breadth-first search from every unlabelled point.
  std::vector<std::int32_t> ref(s.points.size(), -1);
  std::size_t pieces = 0;
  for (std::size_t start = 0; start < s.points.size(); ++start) {
    if (ref[start] >= 0) continue;
    ++pieces;
    std::queue<std::size_t> q;
    q.push(start);
    ref[start] = static_cast<std::int32_t>(start);
    while (!q.empty()) {
      const std::size_t i = q.front();
      q.pop();
      for (const std::int64_t k : b.of(i))
        if (b.intact(k) && ref[b.neighbour[k]] < 0) {
          ref[b.neighbour[k]] = static_cast<std::int32_t>(start);
          q.push(b.neighbour[k]);
        }
    }
  }
  EXPECT_EQ(piece, ref);
  EXPECT_GT(pieces, 2u) << "the cuts must split the block for the test to mean something";  // measured 12
}

TEST(HullFootprint, MissesNoPointWithinTheActivationDistanceAndMarksNoneFarBeyond) {
  // The box hull of the coupling tests, centred (body frame), turned 30 degrees about z.
  ship::HullMesh mesh = periship::test::box_hull(3, 2, 1);
  for (auto& v : mesh.vertices) v -= V3(1.5, 1.0, 0.5);
  const double distance = 0.5, cell = 0.1;
  const ship::HullFootprint fp(mesh, -0.2, 0.2, distance, cell);
  ship::Pose pose;
  pose.rotation = Eigen::AngleAxisd(0.5236, V3::UnitZ()).toRotationMatrix();
  pose.translation = V3(10, -4, 0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-3, 3), uy(-2.5, 2.5), uz(-0.2, 0.2);
  int within = 0, missed = 0, far_marked = 0;
  const double slack = 2.0 * std::sqrt(2.0) * cell;  // a cell's diagonal on both sides
  for (int k = 0; k < 20000; ++k) {
    const V3 q(ux(rng), uy(rng), uz(rng));  // body frame
    // Distance to the box [-1.5, 1.5] x [-1, 1] x [-0.5, 0.5] (0 inside).
    const V3 gap = (q.cwiseAbs() - V3(1.5, 1.0, 0.5)).cwiseMax(0.0);
    const V3 w = pose.apply(q);
    const bool near = fp.near(pose, w.x(), w.y(), w.z());
    within += gap.norm() <= distance;
    missed += gap.norm() <= distance && !near;
    far_marked += gap.norm() > distance + slack && near;
  }
  EXPECT_GT(within, 1000);  // measured 7770 of 20000
  EXPECT_EQ(missed, 0) << "a point within the distance must always wake its floe";
  EXPECT_EQ(far_marked, 0);
}

TEST(SleepingFloes, AFloeDriftingAtTheHullSleepsWhileFarWakesBeforeItTouchesAndBouncesAsInFullPeridynamics) {
  const V3 start(6.0, 0.5, 0.25), velocity(-2.0, 0.0, 0.0);  // the hull's face is at x = 3
  periship::test::CoupledBox sleepy(false, 1e4, start, velocity), full(false, 1e4, start, velocity);
  approx::SleepOptions o = eager(0.5);
  o.check_every = 5;
  ship::HullMesh body = sleepy.ship->body().body_mesh();
  approx::SleepingFloes sleeping(o, sleepy.ice, sleepy.conditions, ship::HullFootprint(body, -0.5, 0.5, 0.5, 0.05), nullptr);
  sleepy.start(nullptr, &sleeping);
  full.start();
  bool slept = false;
  double gap_at_wake = -1.0, loss_at_wake = -1.0;
  const auto steps = static_cast<int>(2.0 / sleepy.dt);
  const ship::HullFootprint footprint(body, -0.5, 0.5, 0.5, 0.05);  // the one the floes were given
  double near_sum = 0.0;                                            // the near-hull fraction at each decision, by hand
  int decisions = 0;
  for (int k = 0; k < steps; ++k) {
    const bool was_asleep = sleeping.awake_points() == 0;
    sleepy.coupling->substep(sleepy.dt);
    full.coupling->substep(full.dt);
    if ((k + 1) % o.check_every == 0) {
      const peri::Particles& p = sleepy.ice.points;
      int near = 0;
      for (std::size_t i = 0; i < p.size(); ++i) near += footprint.near(sleepy.ship->body().pose(), p.x[i], p.y[i], p.z[i]);
      near_sum += static_cast<double>(near) / static_cast<double>(p.size());
      ++decisions;
    }
    slept |= sleeping.awake_points() == 0;
    if (was_asleep && sleeping.awake_points() > 0 && gap_at_wake < 0.0) {
      gap_at_wake = *std::min_element(sleepy.ice.points.x.begin(), sleepy.ice.points.x.end()) - 3.0;
      loss_at_wake = sleepy.coupling->ledger().sleep_loss;
    }
    if (sleepy.coupling->contact().points_in_contact > 0) {
      ASSERT_GT(sleeping.awake_points(), 0u) << "touched asleep at step " << k;
    }
  }
  EXPECT_TRUE(slept);
  EXPECT_GE(sleeping.wakes(), 1);
  EXPECT_GT(near_sum, 0.0);
  EXPECT_DOUBLE_EQ(sleeping.mean_near_hull_fraction(), near_sum / decisions);
  // Decided every check_every steps at 2 m/s, it may close at most that far past the distance
  // before it wakes; and the footprint errs by at most a cell's diagonal outward. Measured 0.548 m.
  EXPECT_GT(gap_at_wake, 0.5 - o.check_every * sleepy.dt * 2.0);
  EXPECT_LT(gap_at_wake, 0.5 + 2 * std::sqrt(2.0) * 0.05) << "woken within the activation distance (and a cell)";
  sleepy.coupling->update_energies();
  full.coupling->update_energies();
  const auto& a = sleepy.coupling->ledger();
  const auto& b = full.coupling->ledger();
  EXPECT_GT(b.ice_momentum[0], 0.0) << "the floe must have bounced";  // measured +880 from -900 kg m/s
  // An undeformed floe, moved rigidly, wakes with its own reference lengths: the same bounce.
  // measured 8.6e-13: rigid and peridynamic drift differ by round-off; 1e-9 lets it grow through the bounce
  EXPECT_TRUE(near_rel(a.ice_momentum[0], b.ice_momentum[0], 1e-9));
  // measured 0; 1e-9 of E0 for the round-off of a uniform motion's vibration energy
  EXPECT_NEAR(loss_at_wake, 0.0, 1e-9 * a.initial_energy) << "it slept moving uniformly and undeformed: nothing to drop";
  // Once bounced away it sleeps again, dropping its vibration; the ledger books that, so the
  // energy balance closes as well as in full peridynamics, whose residual (the integration
  // error of the bounce) is 3.2e-4 of the floe's kinetic energy here, 6.3e-4 with sleeping
  // (the sleeping run's rigid moves on a clock of 5 steps); 1e-3 is 1.6x the larger.
  EXPECT_GT(a.sleep_loss, 0.0);  // measured 20.1 J
  EXPECT_LT(std::abs(b.residual()), 1e-3 * b.initial_energy);
  EXPECT_LT(std::abs(a.residual()), 1e-3 * a.initial_energy);
}

TEST(SleepingFloes, ASleepingFloatingFloeHeavesAndSpinsAsFullPeridynamicsMovesIt) {
  // Far from the hull, 5 cm above its draft (0.439 m), spinning at 0.5 rad/s, with drag.
  forces::WaterSpec water;
  const V3 start(20.0, 0.0, -0.5 * 900.0 / 1025.0 + 0.05);
  periship::test::CoupledBox sleepy(false, 1e4, start, V3::Zero()), full(false, 1e4, start, V3::Zero());
  for (auto* box : {&sleepy, &full}) {
    peri::Particles& p = box->ice.points;
    for (std::size_t i = 0; i < p.size(); ++i) {  // w x r about the floe's axis (20.5, 0.5)
      p.vx[i] = -0.5 * (p.y[i] - (start.y() + 0.5));
      p.vy[i] = 0.5 * (p.x[i] - (start.x() + 0.5));
    }
  }
  const forces::WaterForces wet_sleepy(sleepy.ice.points, sleepy.ice.bonds, water, sleepy.ice.material.density);
  const forces::WaterForces wet_full(full.ice.points, full.ice.bonds, water, full.ice.material.density);
  // Asleep from the first decision on, moving on its own clock of 20 steps.
  approx::SleepOptions options = eager(0.5);
  options.check_every = 20;
  approx::SleepingFloes sleeping(options, sleepy.ice, sleepy.conditions,
                                 ship::HullFootprint(sleepy.ship->body().body_mesh(), -1, 1, 0.5, 0.05), &wet_sleepy);
  sleepy.start(&wet_sleepy, &sleeping);
  full.start(&wet_full);
  auto centre_z = [](const peri::Particles& p) {
    double s = 0;
    for (const double z : p.z) s += z;
    return s / static_cast<double>(p.size());
  };
  const double z0 = centre_z(full.ice.points);
  const int steps = 20 * static_cast<int>(0.5 / sleepy.dt / 20);  // past the first trough of the heave
  for (int k = 1; k <= steps; ++k) {
    sleepy.coupling->substep(sleepy.dt);
    full.coupling->substep(full.dt);
    ASSERT_EQ(sleeping.awake_points(), k < 20 ? 32u : 0u) << "at step " << k;
  }
  // Each catch-up after the first decision moved the sleeping points and said so (the ice-ice
  // list's rebuild test reads every point after one).
  EXPECT_EQ(sleepy.ice.active.sleeper_moves, static_cast<std::uint64_t>(steps / 20 - 1));
  const double rho = full.ice.material.density;
  const V3 c(start.x() + 0.5, start.y() + 0.5, 0.0);
  const Momenta ms = momenta(sleepy.ice.points, rho, c), mf = momenta(full.ice.points, rho, c);
  const double heave_full = centre_z(full.ice.points) - z0, heave_sleepy = centre_z(sleepy.ice.points) - z0;
  EXPECT_LT(heave_full, -0.03) << "the floe must have sunk toward and past its draft";  // measured -0.083 m
  // The peridynamic floe flexes a little (E = 18 MPa) where the rigid one cannot: measured
  // 5.4e-4 of the heave and 5.2e-5 of the yaw momentum; 3e-3 and 5e-4 (5x and 10x: the rigid
  // floe moves on a clock of 20 steps).
  EXPECT_TRUE(near_rel(heave_sleepy, heave_full, 3e-3));
  EXPECT_TRUE(near_rel(ms.angular.z(), mf.angular.z(), 5e-4)) << "yaw momentum under the drag";
}

TEST(SleepingFloes, WakingTakesTheCurrentShapeAsUndeformedAndBooksTheStrainEnergyItDrops) {
  periship::test::CoupledBox box(false, 1e4, V3(20.0, 0.0, 0.0), V3::Zero());
  peri::Particles& p = box.ice.points;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);  // a strained floe, 4e-4 stretch at most
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] += u(rng);
    p.y[i] += u(rng);
    p.z[i] += u(rng);
  }
  const double strain = peri::elastic_energy(p, box.ice.bonds, box.ice.material.law);
  ASSERT_GT(strain, 0.0);
  approx::SleepingFloes sleeping(eager(0.5), box.ice, box.conditions,
                                 ship::HullFootprint(box.ship->body().body_mesh(), -1, 1, 0.5, 0.05), nullptr);
  ship::Pose far, on_it;
  on_it.translation = V3(20.5, 0.5, 0.25);  // the hull's centre in the floe
  // measured 0 (all velocities are 0); 1e-15 J, far below the strain's 1.04 J
  EXPECT_NEAR(sleeping.update(box.ice, nullptr, far, 1e-4).energy_dropped, 0.0, 1e-15) << "at rest: no vibration to drop";
  ASSERT_EQ(sleeping.awake_points(), 0u);
  // measured 0 and 4.9e-15 (the same bond sum); 1e-12 for the sums in another order
  EXPECT_TRUE(near_rel(peri::elastic_energy(p, box.ice.bonds, box.ice.material.law), strain, 1e-12)) << "kept while asleep";
  EXPECT_TRUE(near_rel(sleeping.update(box.ice, nullptr, on_it, 1e-4).energy_dropped, strain, 1e-12)) << "dropped on waking";
  EXPECT_EQ(sleeping.awake_points(), p.size());
  EXPECT_NEAR(peri::elastic_energy(p, box.ice.bonds, box.ice.material.law), 0.0, 1e-12 * strain);  // measured 5e-26 J
}

// A floe the field puts back elsewhere (field/floe_recycler.hpp) is released while asleep:
// its points are awake at once, with no wake counted and its strain not booked (the bonds were
// reset), and far from the hull it falls asleep again at the next decision.
TEST(SleepingFloes, AReleasedFloeIsAwakeWithoutAWakeAndSleepsAgainWhenQuiet) {
  periship::test::CoupledBox box(false, 1e4, V3(20.0, 0.0, 0.0), V3::Zero());
  approx::SleepingFloes sleeping(eager(0.5), box.ice, box.conditions,
                                 ship::HullFootprint(box.ship->body().body_mesh(), -1, 1, 0.5, 0.05), nullptr);
  const ship::Pose far;
  sleeping.update(box.ice, nullptr, far, 1e-4);
  ASSERT_EQ(sleeping.awake_points(), 0u);
  ASSERT_EQ(sleeping.sleeping_pieces(), 1u);
  sleeping.release({0}, box.ice);  // one point of it releases the whole floe
  EXPECT_EQ(sleeping.awake_points(), box.ice.points.size());
  EXPECT_EQ(sleeping.sleeping_pieces(), 0u);
  EXPECT_FALSE(box.ice.active.some_asleep);
  EXPECT_EQ(sleeping.wakes(), 0);
  sleeping.update(box.ice, nullptr, far, 1e-4);
  EXPECT_EQ(sleeping.awake_points(), 0u) << "quiet for one decision (eager), it sleeps again";
  EXPECT_EQ(sleeping.sleeps(), 2);
}
