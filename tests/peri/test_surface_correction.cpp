// The surface correction (peri/material.cpp; Madenci & Oterkus 2014, sec 4.2, energy method)
// on a plate two lattice spacings thick, as the ice of every ship case (0.5 m at dx = 0.25 m):
// under a uniform in-plane strain the strain-energy density of its points, interior, edge and
// corner, against the classical value, with the uncorrected bonds as the negative control.
//
// The correction makes each point's own factor exact, but a bond takes the mean of its two
// ends' factors, interpolated over its direction (ibid., eq 4.31), so no point of a two-layer
// plate is exact: the interior is 4 % too stiff (its oblique bonds take a share of the large
// thickness factor), an edge point 22 % too soft (its neighbours' factors are smaller), the
// points behind it up to 30 % too stiff; the plate as a whole is 4-5 % too stiff.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "peri/lattice.hpp"
#include "peri/measures.hpp"
#include "peri/solid.hpp"
#include "tolerance.hpp"

using namespace periship::peri;
using periship::test::near_rel;

namespace {

constexpr int kSide = 16;     // points along x and y
constexpr double kDx = 0.25;  // m
constexpr double kStrain = 1e-5;

Solid plate(bool surface_correction) {
  Solid s;
  s.stiffness.surface_correction = surface_correction;
  s.fracture = false;
  fill_box(s.points, Box{{0, 0, 0}, {kSide * kDx, kSide * kDx, 2 * kDx}}, kDx, 0);
  s.build_bonds();
  return s;
}

// fill_box's order: x fastest, then y, then z.
std::size_t point(int i, int j, int k) { return static_cast<std::size_t>(i + kSide * (j + kSide * k)); }

enum class Strain { X, Y, Biaxial };

// The affine field of the strain, and its classical energy density: uniaxial strain e_xx = z
// (or e_yy) gives (lambda + 2 mu) z^2 / 2, equal biaxial e_xx = e_yy = z gives 2 (lambda + mu)
// z^2; Lame constants of E and nu = 1/4 (bond-based PD's Poisson ratio).
double classical_density(const Solid& s, Strain e) {
  const double E = s.material.youngs_modulus, nu = 0.25;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  return e == Strain::Biaxial ? 2 * (lambda + mu) * kStrain * kStrain : 0.5 * (lambda + 2 * mu) * kStrain * kStrain;
}

void deform(Solid& s, Strain e) {
  auto& p = s.points;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = p.x0[i] * (1 + (e == Strain::Y ? 0.0 : kStrain));
    p.y[i] = p.y0[i] * (1 + (e == Strain::X ? 0.0 : kStrain));
    p.z[i] = p.z0[i];
  }
}

// Strain-energy density of point i over the classical value: 1/2 sum_j w_ij / W.
double density_ratio(const Solid& s, std::size_t i, Strain e) {
  return elastic_energy_of_point(s.points, s.bonds, s.material.law, i) / s.points.volume[i] / classical_density(s, e);
}

struct Probe {
  const char* name;
  std::size_t i;
  Strain strain;
  double tolerance;        // of the corrected ratio against 1
  double uncorrected_off;  // the uncorrected ratio is off by more than this
};

}  // namespace

TEST(SurfaceCorrection, PointsOfATwoLayerPlateCarryTheClassicalEnergyDensity) {
  Solid corrected = plate(true), raw = plate(false);
  const std::size_t interior = point(8, 8, 0), x_edge = point(0, 8, 0), y_edge = point(8, 0, 1), corner = point(0, 0, 0);
  // Each tolerance: the measured error (in the comment) with a margin of a few points for a
  // change in lattice or horizon rounding; each negative control well inside the measured
  // uncorrected error, which is 2-5 times the corrected one.
  const Probe probes[] = {
      // measured +4.5 % along x and along y (uncorrected -45 %)
      {"interior, strain along x", interior, Strain::X, 0.06, 0.35},
      {"interior, strain along y", interior, Strain::Y, 0.06, 0.35},
      // measured +6.6 % (uncorrected -44 %)
      {"interior, biaxial", interior, Strain::Biaxial, 0.08, 0.35},
      // strain normal to the edge: measured -22 % (uncorrected -72 %)
      {"x edge, strain along x", x_edge, Strain::X, 0.25, 0.6},
      // strain along the edge: measured +3.0 % (uncorrected -60 %)
      {"y edge (top layer), strain along x", y_edge, Strain::X, 0.05, 0.5},
      // measured -12.7 % (uncorrected -67 %)
      {"x edge, biaxial", x_edge, Strain::Biaxial, 0.15, 0.55},
      // measured -19.4 % (uncorrected -80 %)
      {"corner, strain along x", corner, Strain::X, 0.22, 0.7},
      // measured -25 % (uncorrected -81 %)
      {"corner, biaxial", corner, Strain::Biaxial, 0.28, 0.7},
  };
  for (const Probe& probe : probes) {
    deform(corrected, probe.strain);
    deform(raw, probe.strain);
    const double with = density_ratio(corrected, probe.i, probe.strain), without = density_ratio(raw, probe.i, probe.strain);
    EXPECT_TRUE(near_rel(with, 1.0, probe.tolerance)) << probe.name;
    EXPECT_GT(std::abs(without - 1.0), probe.uncorrected_off) << probe.name << ": uncorrected " << without;
    EXPECT_LT(std::abs(with - 1.0), 0.5 * std::abs(without - 1.0)) << probe.name;
  }
}

TEST(SurfaceCorrection, ATwoLayerPlateStoresTheClassicalEnergy) {
  // The whole plate under uniaxial strain: sum_i V_i W_i against W times its volume.
  for (const Strain e : {Strain::X, Strain::Biaxial}) {
    Solid corrected = plate(true), raw = plate(false);
    deform(corrected, e);
    deform(raw, e);
    const double volume = kSide * kSide * 2 * kDx * kDx * kDx;
    const double classical = classical_density(corrected, e) * volume;
    // measured +4.1 % (x) and +5.0 % (biaxial); 7 % allows a change in lattice rounding
    EXPECT_TRUE(near_rel(elastic_energy(corrected.points, corrected.bonds, corrected.material.law), classical, 0.07));
    // Negative control: uncorrected, the plate is far too soft (measured -53 % both).
    EXPECT_LT(elastic_energy(raw.points, raw.bonds, raw.material.law), 0.6 * classical);
  }
}
