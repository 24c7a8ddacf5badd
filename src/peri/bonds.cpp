#include "peri/bonds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "peri/cell_list.hpp"

namespace periship::peri {
namespace {

double pair_horizon(const Particles& p, std::size_t i, std::size_t j, const FamilyOptions& o) {
  return std::max(horizon_of(p, i, o), horizon_of(p, j, o));
}

// The reference length of bond i -> j, or a negative number if i and j are not bonded.
double bond_length_of(const Particles& p, std::size_t i, std::size_t j, const FamilyOptions& o) {
  if (i == j || p.body[i] != p.body[j]) return -1.0;
  const double dx = p.x0[j] - p.x0[i], dy = p.y0[j] - p.y0[i], dz = p.z0[j] - p.z0[i];
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (r > pair_horizon(p, i, j, o)) return -1.0;
  if (r == 0.0) throw std::invalid_argument("two material points share one position");
  return r;
}

// Appends bond i -> j if the pair is within the horizon; returns whether it was.
bool try_add_bond(const Particles& p, std::size_t i, std::size_t j, const FamilyOptions& o,
                  Bonds& b) {
  const double r = bond_length_of(p, i, j, o);
  if (r < 0.0) return false;
  const double beta = bond_volume_fraction(p, i, j, r, o);
  // Force density on i uses V_j, so the force in newtons, V_i V_j c s beta, is the same from
  // both ends (action = reaction) even when volumes differ.
  b.neighbour.push_back(static_cast<std::int32_t>(j));
  b.length.push_back(r);
  b.stiffness.push_back(static_cast<BondStiffness>(p.volume[j] * beta));
  return true;
}

void check_size(const Particles& p) {
  if (p.size() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("too many points for 32-bit neighbour indices");
}

}  // namespace

Bonds find_families(const Particles& p, const FamilyOptions& o) {
  check_size(p);
  Bonds b;
  const std::size_t n = p.size();
  b.offset.assign(n + 1, 0);
  b.released_energy.assign(n, 0.0);
  b.break_count.assign(n, 0);
  if (n == 0) return b;
  const double max_spacing = *std::max_element(p.spacing.begin(), p.spacing.end());
  const CellList cells(p.x0, p.y0, p.z0, o.horizon_factor * max_spacing);
  // A counting pass first, so the bond arrays are allocated once at their size: grown by
  // push_back they would briefly hold old and new buffers, up to 3x the bonds' memory at the
  // process's peak.
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
    cells.for_each_candidate(p.x0[i], p.y0[i], p.z0[i],
                             [&](std::int32_t j) { count += bond_length_of(p, i, static_cast<std::size_t>(j), o) >= 0.0; });
  b.neighbour.reserve(count);
  b.length.reserve(count);
  b.stiffness.reserve(count);
  std::vector<std::int32_t> candidates;
  for (std::size_t i = 0; i < n; ++i) {
    candidates.clear();
    cells.for_each_candidate(p.x0[i], p.y0[i], p.z0[i],
                             [&](std::int32_t j) { candidates.push_back(j); });
    std::sort(candidates.begin(), candidates.end());
    for (const std::int32_t j : candidates) try_add_bond(p, i, static_cast<std::size_t>(j), o, b);
    b.offset[i + 1] = static_cast<std::int64_t>(b.neighbour.size());
  }
  return b;
}

Bonds find_families_brute_force(const Particles& p, const FamilyOptions& o) {
  check_size(p);
  Bonds b;
  const std::size_t n = p.size();
  b.offset.assign(n + 1, 0);
  b.released_energy.assign(n, 0.0);
  b.break_count.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) try_add_bond(p, i, j, o, b);
    b.offset[i + 1] = static_cast<std::int64_t>(b.neighbour.size());
  }
  return b;
}

}  // namespace periship::peri
