// Time integration: energy conservation at second order, thread-count independence, ADR.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "peri/adr.hpp"
#include "peri/lattice.hpp"
#include "peri/measures.hpp"
#include "peri/stable_time_step.hpp"
#include "peri/verlet.hpp"
#include "thread_count.hpp"
#include "tolerance.hpp"

using namespace periship::peri;

namespace {

// A free elastic block given a smooth velocity field: it vibrates with no failure.
Solid vibrating_block(bool fracture) {
  Solid s;
  s.fracture = fracture;
  fill_box(s.points, Box{{0, 0, 0}, {0.04, 0.04, 0.08}}, 0.005, 0);
  s.build_bonds();
  for (std::size_t i = 0; i < s.points.size(); ++i) s.points.vz[i] = 0.05 * std::sin(std::numbers::pi * s.points.z0[i] / 0.08);
  return s;
}

// Largest relative deviation of the total energy over a fixed simulated time.
double max_energy_error(double dt_fraction) {
  Solid s = vibrating_block(false);
  const std::vector<BoundaryCondition> none;
  const double dt = dt_fraction * stable_time_step(s.points, s.bonds, s.material.density);
  const double t_end = 2e-4;
  VerletIntegrator verlet(s, none);
  verlet.start(0.0);
  const double e0 = kinetic_energy(s.points, s.material.density) + elastic_energy(s.points, s.bonds, s.material.law);
  double worst = 0.0;
  const int steps = static_cast<int>(std::round(t_end / dt));
  for (int n = 0; n < steps; ++n) {
    verlet.step(t_end / steps);
    const double e = kinetic_energy(s.points, s.material.density) + elastic_energy(s.points, s.bonds, s.material.law);
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  return worst;
}

}  // namespace

TEST(Verlet, EnergyErrorSmallAndSecondOrderInTimeStep) {
  // Velocity Verlet's energy error is O(dt^2): halving dt divides it by 4.
  const double coarse = max_energy_error(0.8), fine = max_energy_error(0.4);
  // measured 3.21e-3 at 0.8 of the stable step, deterministic; 5e-3.
  EXPECT_LT(coarse, 5e-3);
  // measured 4.14: the O(dt^4) term adds 3 % at this step; +-0.3 excludes first order (2)
  // and fourth (16).
  EXPECT_NEAR(coarse / fine, 4.0, 0.3) << coarse << " " << fine;
}

TEST(Verlet, MomentumOfFreeBodyConserved) {
  Solid s = vibrating_block(true);
  for (auto& v : s.points.vx) v += 0.1;  // plus a drift in x
  const std::vector<BoundaryCondition> none;
  const auto p0 = momentum(s.points, s.material.density);
  VerletIntegrator verlet(s, none);
  verlet.start(0.0);
  const double dt = 0.8 * stable_time_step(s.points, s.bonds, s.material.density);
  for (int n = 0; n < 200; ++n) verlet.step(dt);
  const auto p1 = momentum(s.points, s.material.density);
  const double scale = std::abs(p0[0]);
  // measured 2.4e-14 of |p| (x; y and z below 1e-15): round-off of 200 steps over 1,024
  // points, which other summation orders and vector widths change by a few times; 3e-13.
  for (int d = 0; d < 3; ++d) EXPECT_LT(std::abs(p1[d] - p0[d]), 3e-13 * scale) << d;
}

TEST(Verlet, BitwiseIdenticalForOneTwoAndThreeThreads) {
  // A bar pulled apart until bonds break: positions after 300 steps bit for bit equal.
  const periship::test::ThreadCount restore;
  auto run = [&restore](int threads) {
    restore.set(threads);
    Solid s;
    fill_box(s.points, Box{{0, 0, 0}, {0.03, 0.03, 0.1}}, 0.005, 0);
    s.build_bonds();
    std::vector<BoundaryCondition> bcs(2);
    bcs[0].kind = ConditionKind::Fixed;
    bcs[0].points = points_in_box(s.points, Box{{0, 0, 0}, {0.03, 0.03, 0.015}});
    bcs[1].kind = ConditionKind::Velocity;
    bcs[1].value = {0, 0, 2.0};
    bcs[1].points = points_in_box(s.points, Box{{0, 0, 0.085}, {0.03, 0.03, 0.1}});
    VerletIntegrator verlet(s, bcs);
    verlet.start(0.0);
    const double dt = 0.8 * stable_time_step(s.points, s.bonds, s.material.density);
    for (int n = 0; n < 300; ++n) verlet.step(dt);
    return s;
  };
  const Solid one = run(1);
  EXPECT_LT(intact_bond_count(one.bonds), one.initial_bonds);  // fracture happened
  for (const int threads : {2, 3}) {                           // other splits of the points among the threads
    const Solid other = run(threads);
    EXPECT_EQ(one.points.x, other.points.x) << threads;
    EXPECT_EQ(one.points.z, other.points.z) << threads;
    EXPECT_EQ(one.points.vz, other.points.vz) << threads;
    EXPECT_EQ(one.bonds.stiffness, other.bonds.stiffness) << threads;
  }
}

namespace {
// Bar 20 x 20 x 100 mm fixed (3 layers beyond z = 0) and loaded by F in its last layer.
struct LoadedBar {
  Solid solid;
  std::vector<BoundaryCondition> bcs;
  static constexpr double dx = 0.005, a = 0.02, len = 0.1, F = 500.0;
  LoadedBar() {
    solid.fracture = false;
    fill_box(solid.points, Box{{0, 0, -3 * dx}, {a, a, len}}, dx, 0);
    solid.build_bonds();
    bcs.resize(2);
    bcs[0].kind = ConditionKind::Fixed;
    bcs[0].points = points_in_box(solid.points, Box{{0, 0, -3 * dx}, {a, a, 0}});
    bcs[1].kind = ConditionKind::BodyForce;
    bcs[1].points = points_in_box(solid.points, Box{{0, 0, len - dx}, {a, a, len}});
    const double layer_volume = static_cast<double>(bcs[1].points.size()) * dx * dx * dx;
    bcs[1].value = {0, 0, F / layer_volume};
  }
};
}  // namespace

TEST(Adr, ElasticBarUnderEndLoadMatchesHookesLaw) {
  // Away from both ends u_z(z) = F z / (E A). The bar is 4 points across, every point within
  // a horizon of a side: its middle is stiff (the slope du/dz between 0.3 and 0.7 len is
  // 8.1 % below F / (E A)) and the ends add an offset that makes up part of it.
  LoadedBar bar;
  Solid& s = bar.solid;
  AdrOptions o;
  o.tolerance = 1e-6;
  const AdrResult r = relax(s, bar.bcs, 0.0, o);
  ASSERT_TRUE(r.converged) << r.iterations << " " << r.residual_ratio;
  const double E = s.material.youngs_modulus, F = LoadedBar::F, a = LoadedBar::a, len = LoadedBar::len;
  double worst = 0.0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const bool centre_line = std::abs(s.points.x0[i] - 0.0125) < 1e-9 && std::abs(s.points.y0[i] - 0.0125) < 1e-9;
    if (!centre_line || s.points.z0[i] < 0.3 * len || s.points.z0[i] > 0.7 * len) continue;
    const double exact = F * s.points.z0[i] / (E * a * a);
    worst = std::max(worst, std::abs((s.points.z[i] - s.points.z0[i]) / exact - 1.0));
  }
  // measured 4.525 % (at 0.7 len), deterministic: an ADR tolerance of 1e-10 instead of 1e-6
  // moves it by 3e-6, so the 0.47 % left is not eaten by the stopping point or round-off; 5 %.
  EXPECT_LT(worst, 0.05);
}

TEST(Adr, BitwiseIdenticalForOneTwoAndThreeThreads) {
  const periship::test::ThreadCount restore;
  auto run = [&restore](int threads) {
    restore.set(threads);
    LoadedBar bar;
    const AdrResult r = relax(bar.solid, bar.bcs, 0.0, AdrOptions{});
    EXPECT_TRUE(r.converged);
    return bar.solid.points.z;
  };
  const auto one = run(1);
  EXPECT_EQ(one, run(2));
  EXPECT_EQ(one, run(3));
}

TEST(ActivePoints, RangesHoldExactlyTheListedPointsAndSplitAtTheLongestRange) {
  // Gaps, a run longer than the longest range, single points.
  std::vector<std::int32_t> awake;
  for (std::int32_t i = 0; i < 10; ++i) awake.push_back(i);
  for (std::int32_t i = 12; i < 37; ++i) awake.push_back(i);  // 25 points: 10 + 10 + 5
  awake.push_back(40);
  awake.push_back(42);
  const auto r = ranges_of(awake, 10);
  const std::vector<std::pair<std::int32_t, std::int32_t>> expected = {{0, 10}, {12, 22}, {22, 32}, {32, 37}, {40, 41}, {42, 43}};
  EXPECT_EQ(r, expected);
  EXPECT_TRUE(ranges_of({}, 10).empty());
}

// While points sleep the integrator moves only the awake ones, as the full step moves them;
// the sleeping ones keep their positions and velocities to the bit (their floes move them).
TEST(Verlet, WhilePointsSleepOnlyTheAwakeOnesMoveAndExactlyAsWithNoneAsleep) {
  auto cloud = [] {  // 3,000 unbonded points (spacing 1 cm, 0.1 m apart: no bonds)
    Solid s;
    for (int i = 0; i < 3000; ++i) s.points.add(0.1 * i, 0.0, 0.0, 0.01, 0);
    s.build_bonds();
    for (std::size_t i = 0; i < s.points.size(); ++i) s.points.vx[i] = 0.01 * static_cast<double>(i % 7);
    return s;
  };
  Solid all = cloud(), some = cloud();
  // Asleep: [500, 1800) and every 10th point after 2000; awake ranges then split at 1024.
  auto& a = some.active;
  a.some_asleep = true;
  a.asleep_flag.assign(some.points.size(), 0);
  for (std::int32_t i = 0; i < 3000; ++i) {
    const bool asleep = (i >= 500 && i < 1800) || (i >= 2000 && i % 10 == 0);
    a.asleep_flag[static_cast<std::size_t>(i)] = asleep;
    if (!asleep) a.awake.push_back(i);
  }
  a.awake_ranges = ranges_of(a.awake, a.kMaxRange);
  const std::vector<BoundaryCondition> none;
  VerletIntegrator vi_all(all, none), vi_some(some, none);
  for (auto* v : {&vi_all, &vi_some})  // a uniform body force, so every point is pushed
    v->add_force_stage([](Particles& p, double) {
      for (auto& f : p.fz) f -= 9000.0;
    });
  const Particles before = some.points;
  vi_all.start(0.0);
  vi_some.start(0.0);
  for (int k = 0; k < 5; ++k) {
    vi_all.step(1e-3);
    vi_some.step(1e-3);
  }
  std::size_t awake_moved = 0;
  for (std::size_t i = 0; i < some.points.size(); ++i) {
    if (a.asleep_flag[i]) {
      ASSERT_EQ(some.points.z[i], before.z[i]) << i;
      ASSERT_EQ(some.points.vx[i], before.vx[i]) << i;
      ASSERT_EQ(some.points.x[i], before.x[i]) << i;
    } else {
      ASSERT_EQ(some.points.z[i], all.points.z[i]) << i;
      ASSERT_EQ(some.points.vz[i], all.points.vz[i]) << i;
      ASSERT_EQ(some.points.x[i], all.points.x[i]) << i;
      awake_moved += some.points.z[i] < 0.0;
    }
  }
  EXPECT_EQ(awake_moved, a.awake.size());
}
