// The figures of the calibration cases (run/analysis.hpp) on synthetic runs whose answers are
// known in closed form: a load history with a known peak for the compression (eq 10) and
// bending (eq 11) strengths, bonds broken at known points for the first damage, and
// displacement fields of the elastic bar and the cantilever for the centre-line check.
#include "run/analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "peri/lattice.hpp"
#include "tolerance.hpp"

using namespace periship;
using periship::test::near_rel;
using run::CentreLine;
using run::LoadAnalysis;
using scene::AnalysisKind;

namespace {

// A number of a summary by key; NaN if absent or not a number.
double number(const io::Json& summary, const std::string& key) {
  const auto it = summary.find(key);
  return it != summary.end() && it->is_number() ? it->get<double>() : NAN;
}

// A column of points 2 x 2 x 10 (spacing 0.01 m, z from 0 to 0.1 m), its bottom layer fixed
// and its top layer the loaded region "top".
run::Model column() {
  run::Model m;
  peri::fill_box(m.solid.points, peri::Box{{0, 0, 0}, {0.02, 0.02, 0.1}}, 0.01, 0);
  m.solid.build_bonds();
  peri::BoundaryCondition fixed, top;
  fixed.region = "bottom";
  fixed.points = peri::points_in_box(m.solid.points, peri::Box{{0, 0, 0}, {0.02, 0.02, 0.01}});
  top.region = "top";
  top.kind = peri::ConditionKind::Velocity;
  top.points = peri::points_in_box(m.solid.points, peri::Box{{0, 0, 0.09}, {0.02, 0.02, 0.1}});
  m.conditions = {fixed, top};
  return m;
}

// Moves the top region down by u (every point of it: its mean displacement is u).
void press(run::Model& m, double u) {
  auto& p = m.solid.points;
  for (const auto i : m.conditions[1].points) p.z[i] = p.z0[i] - u;
}

// The load history: P(t) = P0 sin(pi t / tau) sampled at t_k = k tau / 20, so that the peak
// P0 is sampled at k = 10; the top moves down at v (u = v t).
constexpr double kP0 = 2.0e4, kTau = 1e-3, kV = 0.5;
double load_at(int k) { return kP0 * std::sin(std::numbers::pi * k / 20.0); }
double time_at(int k) { return k * kTau / 20.0; }

// Feeds samples k in [first, last): the top's reaction is -P along z (the body pushes back),
// kinetic energy k-dependent so the ratio at the peak is known, bonds broken from k = 12 on.
void feed(LoadAnalysis& a, run::Model& m, int first, int last, int broken_from = 12) {
  for (int k = first; k < last; ++k) {
    press(m, kV * time_at(k));
    const std::vector<peri::Vec3> reactions{{0, 0, 7.0}, {0.3, -0.2, -load_at(k)}};
    const LoadAnalysis::Measures now{time_at(k), 0.01 * k, 2.0, k >= broken_from ? 0.01 : 0.0};
    a.sample(m, reactions, now);
  }
}

scene::Scene compression_scene() {
  scene::Scene sc;
  sc.analysis.kind = AnalysisKind::Compression;
  sc.analysis.region = "top";
  sc.analysis.axis = 2;
  sc.analysis.area = 4e-4;
  sc.analysis.gauge_length = 0.1;
  return sc;
}

}  // namespace

TEST(LoadAnalysis, CompressionStrengthIsThePeakLoadOverTheArea) {
  const scene::Scene sc = compression_scene();
  run::Model m = column();
  LoadAnalysis a(sc, m);
  ASSERT_EQ(a.columns(), (std::vector<std::string>{"load_N", "displacement_m", "strain", "stress_Pa"}));
  // One sample's row: the load, the top's mean displacement, strain and stress (eq 10).
  press(m, 3e-5);
  const auto row = a.sample(m, {{0, 0, 0}, {0, 0, -5e3}}, LoadAnalysis::Measures{1e-4, 0, 1, 0});
  ASSERT_EQ(row.size(), 4u);
  // load and stress: measured 0 (one division); 1e-15 allows one rounding
  EXPECT_TRUE(near_rel(row[0], 5e3, 1e-15));
  EXPECT_TRUE(near_rel(row[3], 5e3 / 4e-4, 1e-15));
  // measured 7.5e-14: z - z0 at 0.1 m loses 1.4e-17 m against 3e-5; 1e-9 allows any such rounding
  EXPECT_TRUE(near_rel(row[1], 3e-5, 1e-9));
  EXPECT_TRUE(near_rel(row[2], 3e-5 / 0.1, 1e-9));

  LoadAnalysis b(sc, m);
  feed(b, m, 0, 21);
  io::Json s = io::Json::object();
  b.summarise(s);
  // The peak is sampled at k = 10: t = tau / 2, u = v tau / 2.
  const double u_peak = kV * kTau / 2;
  // peak, time, strength, energy ratio: measured 0; 1e-15 allows one rounding
  EXPECT_TRUE(near_rel(number(s, "peak_load_N"), kP0, 1e-15));
  EXPECT_TRUE(near_rel(number(s, "peak_time_s"), kTau / 2, 1e-15));
  EXPECT_TRUE(near_rel(number(s, "strength_Pa"), kP0 / 4e-4, 1e-15));
  // measured 9e-16 and 1e-15 (z - z0 at 0.1 m against 2.5e-4 m); 1e-9 allows any such rounding
  EXPECT_TRUE(near_rel(number(s, "strain_at_peak"), u_peak / 0.1, 1e-9));
  EXPECT_TRUE(near_rel(number(s, "apparent_modulus_Pa"), (kP0 / 4e-4) / (u_peak / 0.1), 1e-9));
  EXPECT_TRUE(near_rel(number(s, "kinetic_to_strain_energy_at_peak"), 0.01 * 10 / 2.0, 1e-15));
  // After the peak the least load is the last, P(t_20) = P0 sin(pi): measured 1.2e-16 P0;
  // 1e-12 P0 allows sin's rounding at pi
  EXPECT_NEAR(number(s, "min_load_after_peak_N"), 0.0, 1e-12 * kP0);
}

TEST(LoadAnalysis, ACompressionTestIsOverOnlyOnceBondsBrokeAndTheLoadFellBelowTheFraction) {
  const scene::Scene sc = compression_scene();
  run::Model m = column();
  LoadAnalysis a(sc, m);
  // Past the peak, falling: P(t_15) = 0.707 P0, but nothing broken yet (the stress waves'
  // swing): not over.
  feed(a, m, 0, 16, 100);
  EXPECT_FALSE(a.finished(0.8));
  // Bonds broken, load 0.707 P0: below 0.8 of the peak, over; not below 0.5.
  feed(a, m, 15, 16, 0);
  EXPECT_TRUE(a.finished(0.8));
  EXPECT_FALSE(a.finished(0.5));
  EXPECT_FALSE(a.finished(0.0));  // 0: the test runs to its end
  // P(t_17) = 0.454 P0: now below 0.5 too.
  feed(a, m, 17, 18, 0);
  EXPECT_TRUE(a.finished(0.5));
}

TEST(LoadAnalysis, BendingStrengthAndFirstDamageOfKnownBrokenBonds) {
  scene::Scene sc;
  sc.analysis.kind = AnalysisKind::Bending;
  sc.analysis.region = "top";
  sc.analysis.span = 0.08;
  sc.analysis.width = 0.02;
  sc.analysis.height = 0.1;  // the column's depth along z, for the damage height
  run::Model m = column();
  LoadAnalysis a(sc, m);
  ASSERT_EQ(a.columns(), (std::vector<std::string>{"load_N", "displacement_m", "bending_stress_Pa"}));
  const double stress_per_newton = 3.0 * 0.08 / (2.0 * 0.02 * 0.1 * 0.1);  // eq 11: 3 P S / (2 b h^2)
  feed(a, m, 0, 12, 100);
  // Break the bond between two known points, both ways, before the sample at k = 12: points
  // (0.005, 0.005, 0.025) and (0.015, 0.005, 0.035), indices by fill_box's x-fastest order.
  const auto& p = m.solid.points;
  const std::size_t i = 0 + 2 * (0 + 2 * 2), j = 1 + 2 * (0 + 2 * 3);
  ASSERT_NEAR(p.z0[i], 0.025, 1e-12);
  ASSERT_NEAR(p.x0[j], 0.015, 1e-12);
  int cut = 0;
  for (const auto& [from, to] : {std::pair{i, j}, std::pair{j, i}})
    for (const std::int64_t k : m.solid.bonds.of(from))
      if (static_cast<std::size_t>(m.solid.bonds.neighbour[k]) == to) {
        m.solid.bonds.stiffness[k] = 0;
        ++cut;
      }
  ASSERT_EQ(cut, 2);
  feed(a, m, 12, 21);
  io::Json s = io::Json::object();
  a.summarise(s);
  // measured 0 for the stresses, the time, the height and x; 1e-15 (1e-12 for the means of
  // two positions) allows the rounding of the sums
  EXPECT_TRUE(near_rel(number(s, "strength_Pa"), stress_per_newton * kP0, 1e-15));
  EXPECT_TRUE(near_rel(number(s, "first_damage_time_s"), time_at(12), 1e-15));
  EXPECT_TRUE(near_rel(number(s, "first_damage_stress_Pa"), stress_per_newton * load_at(12), 1e-15));
  // Mean owner height (0.025 + 0.035) / 2 above the bottom point layer (z = 0.005), over h.
  EXPECT_TRUE(near_rel(number(s, "first_damage_height_fraction"), (0.030 - 0.005) / 0.1, 1e-12));
  EXPECT_TRUE(near_rel(number(s, "first_damage_x_m"), 0.010, 1e-12));
  // The least load after the peak is P(t_20) ~ 0: the whole load dropped. measured 1e-16;
  // 1e-12 allows sin's rounding at pi
  EXPECT_NEAR(number(s, "load_drop_after_peak"), 1.0, 1e-12);
  // The first damage stays the first: later samples with more broken bonds do not move it.
  LoadAnalysis again(sc, m);
  feed(again, m, 0, 21, 5);
  io::Json t = io::Json::object();
  again.summarise(t);
  EXPECT_TRUE(near_rel(number(t, "first_damage_time_s"), time_at(5), 1e-15));  // one rounding
}

TEST(LoadAnalysis, ItsStateRestoresTheSameFiguresAndAWrongLengthIsRefused) {
  const scene::Scene sc = compression_scene();
  run::Model m = column(), n = column();
  LoadAnalysis whole(sc, m), first(sc, n);
  feed(whole, m, 0, 21);
  feed(first, n, 0, 13);  // a checkpoint past the peak (k = 10) and the first broken bonds (12)
  LoadAnalysis resumed(sc, n);
  resumed.restore(first.state());
  feed(resumed, n, 13, 21);
  io::Json a = io::Json::object(), b = io::Json::object();
  whole.summarise(a);
  resumed.summarise(b);
  EXPECT_EQ(a.dump(), b.dump());  // as text: a NaN (null) equals itself there
  EXPECT_THROW(resumed.restore(std::vector<double>(3, 0.0)), std::runtime_error);
  // Negative control: without the restore, the resumed figures miss the peak.
  LoadAnalysis cold(sc, n);
  feed(cold, n, 13, 21);
  io::Json c = io::Json::object();
  cold.summarise(c);
  EXPECT_NE(a.dump(), c.dump());
}

TEST(LoadAnalysis, NoLoadedRegionNoFigures) {
  scene::Scene sc = compression_scene();
  sc.analysis.region = "nowhere";
  run::Model m = column();
  LoadAnalysis a(sc, m);
  EXPECT_TRUE(a.sample(m, {{0, 0, 1}, {0, 0, 1}}, LoadAnalysis::Measures{}).empty());
  io::Json s = io::Json::object();
  a.summarise(s);
  EXPECT_EQ(s, io::Json::object());
}

namespace {

// A bar along z of 2 x 2 points (spacing 0.01 m), no point on its centre line x = y = 0.01:
// the check must average the four nearest points of each layer.
run::Model bar_of(int layers) {
  run::Model m;
  peri::fill_box(m.solid.points, peri::Box{{0, 0, 0}, {0.02, 0.02, 0.01 * layers}}, 0.01, 0);
  return m;
}

scene::Scene bar_scene(AnalysisKind kind) {
  scene::Scene sc;
  sc.material.youngs_modulus = 2.0e9;
  sc.analysis.kind = kind;
  sc.analysis.force = 400.0;
  sc.analysis.area = 4e-4;
  sc.analysis.width = 0.02;
  sc.analysis.height = 0.02;
  sc.analysis.line_start = {0.01, 0.01, 0.005};  // the first layer's height ...
  sc.analysis.line_end = {0.01, 0.01, 0.195};    // ... to the last's
  sc.analysis.exclude_ends = 0.025;              // leaves out the layers at s = 0, 0.01, 0.02 and their mirror
  sc.analysis.deflection_axis = 0;
  return sc;
}

}  // namespace

TEST(CentreLine, AnExactBarFieldHasNoErrorAndAKnownOneItsSize) {
  const scene::Scene sc = bar_scene(AnalysisKind::BarTension);
  run::Model m = bar_of(20);
  auto& p = m.solid.points;
  const double stretch = 400.0 / (2.0e9 * 4e-4);  // Hooke: u = F s / (E A)
  // Each layer's four points straddle the exact value by +-10 % (their mean is exact), and
  // layers within exclude_ends of either end are 50 % off (they are left out of the error).
  auto displace = [&](double interior_error) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double s = p.z0[i] - 0.005;
      const double spread = (p.x0[i] < 0.01 ? 0.1 : -0.1);
      const double off = s < 0.025 || s > 0.165 ? 0.5 : interior_error;
      p.z[i] = p.z0[i] + stretch * s * (1 + spread + off);
    }
  };
  displace(0.0);
  const CentreLine exact = run::centre_line_check(sc, m);
  ASSERT_EQ(exact.position.size(), 20u);  // one row per layer
  for (std::size_t r = 0; r < exact.position.size(); ++r) {
    // positions are kept in units of 1e-9 m (analysis.cpp); 1e-9 m is that rounding
    EXPECT_NEAR(exact.position[r], 0.01 * static_cast<double>(r), 1e-9);
    EXPECT_TRUE(near_rel(exact.exact[r], stretch * exact.position[r], 1e-12));  // a product: rounding only
  }
  // measured 8e-14: z - z0 at 0.2 m rounds 3e-17 m against u ~ 1e-5 m; 1e-9 allows it
  EXPECT_LT(exact.max_rel_error, 1e-9);
  EXPECT_TRUE(exact.exact_timoshenko.empty());
  displace(0.02);
  // measured 9e-14 and 4e-14 off 0.02 and 0.5; 1e-9 as above
  EXPECT_NEAR(run::centre_line_check(sc, m).max_rel_error, 0.02, 1e-9);
  // Negative control: with no ends excluded, the 50 % layers count.
  scene::Scene all = sc;
  all.analysis.exclude_ends = 0.0;
  EXPECT_NEAR(run::centre_line_check(all, m).max_rel_error, 0.5, 1e-9);
}

TEST(CentreLine, TheCantileverIsCheckedAgainstEulerBernoulliAndTimoshenko) {
  // A cantilever along z deflecting along x: w = F s^2 (3 L - s) / (6 E I) (Euler-Bernoulli),
  // plus F s / (kappa G A) for shear (Timoshenko), kappa = 10 (1 + nu) / (12 + 11 nu)
  // (Cowper 1966, rectangle), G = E / (2 (1 + nu)), nu = 1/4.
  const scene::Scene sc = bar_scene(AnalysisKind::Cantilever);
  run::Model m = bar_of(20);
  auto& p = m.solid.points;
  const double E = 2.0e9, F = 400.0, L = 0.19, inertia = 0.02 * std::pow(0.02, 3) / 12.0, nu = 0.25;
  const double kga = 10 * (1 + nu) / (12 + 11 * nu) * E / (2 * (1 + nu)) * 0.02 * 0.02;
  auto bending = [&](double s) { return F * s * s * (3 * L - s) / (6 * E * inertia); };
  auto shear = [&](double s) { return F * s / kga; };
  for (const bool with_shear : {false, true}) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double s = p.z0[i] - 0.005;
      p.x[i] = p.x0[i] + bending(s) + (with_shear ? shear(s) : 0.0);
    }
    const CentreLine c = run::centre_line_check(sc, m);
    ASSERT_EQ(c.exact_timoshenko.size(), c.position.size());
    // The error against the other theory: largest at the first s past the excluded end
    // (the shear share F s / kGA over F s^2 (3L - s) / 6EI falls with s), s = 0.03.
    const double s = 0.03, other = shear(s) / bending(s);
    // measured 7e-16 against the theory the field follows; 1e-9 allows the rounding of
    // x - x0 against w ~ 1e-4 m (the other theory's error is 3.6 % and 3.5 %)
    if (with_shear) {
      EXPECT_LT(c.max_rel_error_timoshenko, 1e-9);
      EXPECT_NEAR(c.max_rel_error, other, 1e-9);
    } else {
      EXPECT_LT(c.max_rel_error, 1e-9);
      EXPECT_NEAR(c.max_rel_error_timoshenko, other / (1 + other), 1e-9);
    }
  }
}
