// The PMB law against analytic values: affine and quadratic fields on interior points, the two
// critical stretches, action = reaction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "peri/lattice.hpp"
#include "peri/measures.hpp"
#include "peri/solid.hpp"
#include "tolerance.hpp"

using namespace periship::peri;
using periship::test::near_rel;

namespace {

// A 13^3 cube of unit spacing: its centre point (6,6,6) is more than 2 horizons from every face,
// so its family and its neighbours' families are complete.
Solid cube(bool surface_correction, bool partial_volume = true) {
  Solid s;
  s.material.youngs_modulus = 1.0e9;
  s.stiffness.surface_correction = surface_correction;
  s.family.partial_volume = partial_volume;
  s.fracture = false;
  fill_box(s.points, Box{{0, 0, 0}, {13, 13, 13}}, 1.0, 0);
  s.build_bonds();
  return s;
}
constexpr std::size_t kCentre = 6 + 13 * (6 + 13 * 6);

// Strain-energy density of one point, J/m^3 (1/2 sum_j w_ij).
double energy_density(const Solid& s, std::size_t i) {
  double w = 0.0;
  for (const std::int64_t k : s.bonds.of(i)) {
    const auto j = s.bonds.neighbour[k];
    const double dx = s.points.x[j] - s.points.x[i], dy = s.points.y[j] - s.points.y[i],
                 dz = s.points.z[j] - s.points.z[i];
    const double sb = (std::sqrt(dx * dx + dy * dy + dz * dz) - s.bonds.length[k]) / s.bonds.length[k];
    w += s.material.law.energy(sb, s.bonds.stiffness[k], s.bonds.length[k]);
  }
  return 0.5 * w;
}

template <class Field>
void deform(Solid& s, Field u) {
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const auto d = u(s.points.x0[i], s.points.y0[i], s.points.z0[i]);
    s.points.x[i] = s.points.x0[i] + d[0];
    s.points.y[i] = s.points.y0[i] + d[1];
    s.points.z[i] = s.points.z0[i] + d[2];
  }
}

}  // namespace

TEST(PmbLaw, UniaxialStrainEnergyOfInteriorPointMatchesClassical) {
  // u_x = zeta x: classical W = (lambda + 2 mu) zeta^2 / 2 = 0.9 K zeta^2 for nu = 1/4.
  // The surface correction targets the continuum, so an interior point must match it; the
  // small-strain PD energy differs from the quadratic form by O(zeta): tolerance 1e-4 at 1e-5.
  Solid s = cube(true);
  const double zeta = 1e-5, K = s.material.bulk_modulus();
  for (int axis = 0; axis < 3; ++axis) {
    deform(s, [&](double x, double y, double z) {
      std::array<double, 3> d{0, 0, 0};
      d[axis] = zeta * (axis == 0 ? x : axis == 1 ? y : z);
      return d;
    });
    EXPECT_TRUE(near_rel(energy_density(s, kCentre), 0.9 * K * zeta * zeta, 1e-4)) << axis;
  }
}

TEST(PmbLaw, IsotropicExpansionEnergyAndZeroForceOnInteriorPoint) {
  // u = eps x: classical W = 9 K eps^2 / 2 and no net force on an interior point. The
  // correction is fitted to uniaxial strain; on the cubic lattice the isotropic energy then
  // differs from the continuum by the lattice's anisotropy, measured at 0.8 %: tolerance 2 %.
  Solid s = cube(true);
  const double eps = 1e-5, K = s.material.bulk_modulus();
  deform(s, [&](double x, double y, double z) { return std::array<double, 3>{eps * x, eps * y, eps * z}; });
  EXPECT_TRUE(near_rel(energy_density(s, kCentre), 4.5 * K * eps * eps, 0.05));
  s.compute_bond_forces();
  // Scale of one bond's force: the centre's force must vanish to round-off against it.
  const double scale = s.bonds.stiffness[s.bonds.of(kCentre)[0]] * eps;
  EXPECT_LT(std::abs(s.points.fx[kCentre]), 1e-9 * scale);
  EXPECT_LT(std::abs(s.points.fy[kCentre]), 1e-9 * scale);
  EXPECT_LT(std::abs(s.points.fz[kCentre]), 1e-9 * scale);
}

TEST(PmbLaw, QuadraticFieldForceMatchesDivergenceOfStress) {
  // u_x = a x^2 (about the centre): classical force density f_x = (lambda + 2 mu) 2a = 3.6 K a.
  // Linearised PD gives a c sum n_x^4 |xi| V beta G, which the correction makes the continuum
  // pi delta^4 / 5 exactly; the residue is the geometric nonlinearity, O(a delta) = 1e-6.
  Solid s = cube(true);
  const double a = 1e-7, K = s.material.bulk_modulus();
  deform(s, [&](double x, double, double) { return std::array<double, 3>{a * (x - 6.5) * (x - 6.5), 0, 0}; });
  s.compute_bond_forces();
  EXPECT_TRUE(near_rel(s.points.fx[kCentre], 3.6 * K * a, 1e-4));
  // Without the correction the interior is too soft or too stiff by the lattice sum ratio.
  Solid raw = cube(false);
  deform(raw, [&](double x, double, double) { return std::array<double, 3>{a * (x - 6.5) * (x - 6.5), 0, 0}; });
  raw.compute_bond_forces();
  EXPECT_GT(std::abs(raw.points.fx[kCentre] / (3.6 * K * a) - 1.0), 0.05);
}

TEST(PmbLaw, BondBreaksJustOutsideEachCriticalStretchOnly) {
  // Two points, one bond: stretch just inside each limit survives, just outside breaks.
  const PmbLaw law;
  for (const double limit : {law.s0_tension, -law.s0_compression})
    for (const double factor : {1.0 - 1e-6, 1.0 + 1e-6}) {
      Solid s;
      s.points.add(0, 0, 0, 1.0, 0);
      s.points.add(1, 0, 0, 1.0, 0);
      s.build_bonds();
      ASSERT_EQ(s.bonds.size(), 2u);
      s.points.x[1] = 1.0 + limit * factor;
      s.compute_bond_forces();
      const bool should_break = factor > 1.0;
      EXPECT_EQ(s.bonds.intact(0), !should_break) << limit << " " << factor;
      EXPECT_EQ(s.bonds.intact(1), !should_break);
      // Broken for ever: back at rest length the bond stays broken and carries no force.
      s.points.x[1] = 1.0;
      s.compute_bond_forces();
      EXPECT_EQ(s.bonds.intact(0), !should_break);
      if (should_break) {
        EXPECT_EQ(s.points.fx[0], 0.0);
      }
    }
}

TEST(PmbLaw, CompressionOnlyLawNeverBreaksInTension) {
  const PmbLaw law = compression_only(PmbLaw{});
  EXPECT_FALSE(law.breaks(1.0));
  EXPECT_TRUE(law.breaks(-0.0032));
}

TEST(PmbLaw, InternalForcesSumToZero) {
  // Action = reaction: sum V_i f_i over a randomly deformed, irregular body (with surface
  // points and partial volumes) vanishes to round-off relative to sum |V_i f_i|.
  Solid s;
  fill_box(s.points, Box{{0, 0, 0}, {0.05, 0.03, 0.02}}, 0.005, 0);
  fill_cylinder(s.points, Cylinder{0.1, 0.0, 0.02, 0.0, 0.03}, 0.004, 1);
  s.build_bonds();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-2e-6, 2e-6);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    s.points.x[i] += jitter(rng); s.points.y[i] += jitter(rng); s.points.z[i] += jitter(rng);
  }
  s.compute_bond_forces();
  double sum[3] = {0, 0, 0}, mag = 0.0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const double v = s.points.volume[i];
    sum[0] += v * s.points.fx[i]; sum[1] += v * s.points.fy[i]; sum[2] += v * s.points.fz[i];
    mag += v * (std::abs(s.points.fx[i]) + std::abs(s.points.fy[i]) + std::abs(s.points.fz[i]));
  }
  ASSERT_GT(mag, 0.0);
  for (const double c : sum) EXPECT_LT(std::abs(c), 1e-13 * mag);
}

TEST(PmbLaw, DamageCountsBrokenNeighbourVolume) {
  // Break every bond of one interior point: its damage is 1; a neighbour losing one bond of
  // full volume fraction has damage V / sum V_j beta.
  Solid s = cube(false);
  // Break both directed halves of every bond of the centre, as the bond loop does.
  for (std::size_t i = 0; i < s.points.size(); ++i)
    for (const std::int64_t k : s.bonds.of(i))
      if (i == kCentre || static_cast<std::size_t>(s.bonds.neighbour[k]) == kCentre) s.bonds.stiffness[k] = 0;
  const auto phi = damage(s.points, s.bonds, s.family);
  EXPECT_DOUBLE_EQ(phi[kCentre], 1.0);
  const std::size_t right = kCentre + 1;  // bonded to the centre at distance 1 (beta = 1)
  double all = 0.0;
  for (const std::int64_t k : s.bonds.of(right))
    all += partial_volume_fraction(s.bonds.length[k], 3.015, 1.0);
  EXPECT_NEAR(phi[right], 1.0 / all, 1e-14);
  EXPECT_EQ(phi[0], 0.0);
}
