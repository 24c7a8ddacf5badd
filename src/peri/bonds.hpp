#pragma once
// The bond family of every point as flat arrays (CSR): the bonds of point i are the directed
// bonds k in [offset[i], offset[i+1]). Each pair appears once from each end, so forces can be
// gathered per point without atomics and results do not depend on the thread count.
#include <cstdint>
#include <vector>

#include "peri/particles.hpp"

namespace periship::peri {

// Storage type of a bond's stiffness. Single precision: the bond loop is bound by memory
// bandwidth, and 16 bytes a bond instead of 20 lets two threads scale (1.95x against 1.55x,
// README "Speed"). A relative rounding of 6e-8 in a material constant is far below the
// model's error; the two halves of a bond still hold the same value (one body has one point
// volume), so action = reaction stays exact. Lengths and all arithmetic stay double.
using BondStiffness = float;

struct Bonds {
  std::vector<std::int64_t> offset;    // size n + 1
  std::vector<std::int32_t> neighbour;  // j of directed bond k (i -> j)
  std::vector<double> length;           // reference length |xi|, m
  // Bond stiffness k = c * V_j * beta * G, N/m^3 per unit stretch: micromodulus c (eq 7) times
  // the neighbour volume, the partial-volume
  // fraction (Silling & Askari 2005) and the surface correction (Madenci & Oterkus 2014).
  // find_families leaves only V_j * beta here; apply_material (material.hpp) multiplies in c G.
  // Set to 0 when the bond breaks, which removes its force with no branch in the loop (eq 8).
  std::vector<BondStiffness> stiffness;
  // Per point: the elastic energy its broken bonds held when they broke, J (half of each
  // bond's, V_i w / 2, as in the strain energy), for the energy ledger.
  std::vector<double> released_energy;
  // Per point: how many times some of its bonds broke (bumped once per breaking pass), so a
  // reader that caches which bonds are intact (the water's exposed faces) knows when to look again.
  std::vector<std::uint32_t> break_count;

  std::size_t points() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t size() const { return neighbour.size(); }
  bool intact(std::size_t k) const { return stiffness[k] != 0.0; }
};

struct FamilyOptions {
  double horizon_factor = 3.015;  // delta = m * dx (paper section 4.4)
  bool partial_volume = true;     // linear volume fraction at the horizon edge
};

// Horizon of a point: m * its lattice spacing.
inline double horizon_of(const Particles& p, std::size_t i, const FamilyOptions& o) {
  return o.horizon_factor * p.spacing[i];
}

// Volume fraction of neighbour at reference distance r inside a horizon delta for lattice
// spacing dx: 1 up to delta - dx/2, then falls linearly to 0 at delta + dx/2 (DESIGN.md).
inline double partial_volume_fraction(double r, double delta, double dx) {
  const double inner = delta - 0.5 * dx;
  if (r <= inner) return 1.0;
  const double f = (delta + 0.5 * dx - r) / dx;
  return f > 0.0 ? f : 0.0;
}

// Volume fraction beta of the bond i -> j at reference distance r: the pair's horizon is the
// larger of the two, the spacing their mean (symmetric for points of different spacing).
inline double bond_volume_fraction(const Particles& p, std::size_t i, std::size_t j, double r,
                                   const FamilyOptions& o) {
  if (!o.partial_volume) return 1.0;
  const double delta = horizon_of(p, i, o) > horizon_of(p, j, o) ? horizon_of(p, i, o) : horizon_of(p, j, o);
  return partial_volume_fraction(r, delta, 0.5 * (p.spacing[i] + p.spacing[j]));
}

// Sum over the bonds of point i of k / |xi|: the stiffness bound of both the stable time step
// and ADR's fictitious density.
inline double stiffness_over_length_sum(const Bonds& b, std::size_t i) {
  double sum = 0.0;
  for (std::int64_t k = b.offset[i]; k < b.offset[i + 1]; ++k) sum += b.stiffness[k] / b.length[k];
  return sum;
}

// All pairs (i, j), i != j, of the same body with |x_j - x_i| <= delta of the pair (the larger
// of the two points' horizons, so the relation is symmetric). Cell list with side >= delta.
// Bonds are listed per point in ascending neighbour index. Stiffness holds V_j * beta only.
Bonds find_families(const Particles& p, const FamilyOptions& options);

// O(N^2) reference used by the tests; identical result by construction of the ordering.
Bonds find_families_brute_force(const Particles& p, const FamilyOptions& options);

}  // namespace periship::peri
