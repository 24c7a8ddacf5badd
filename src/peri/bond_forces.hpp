#pragma once
// The bond loop: the heart of the cost (DESIGN.md). Each point gathers the forces of its own
// bonds, so no two threads write one point and the sum order never depends on the thread
// count. The inner loop is branch-free over flat arrays so that `omp simd` vectorises it.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "peri/bonds.hpp"
#include "peri/particles.hpp"

namespace periship::peri {

// Sets the stiffness of the bonds of point i that the law breaks to 0, with the same
// arithmetic as the bond loop, so exactly the bonds it left out of its sum break (eq 8).
// Out of line: breaking is rare, and inlined it would cost the hot loop registers.
template <class Law>
[[gnu::noinline]] void break_bonds_of_point(const Law& law, const Particles& p, Bonds& b, std::int64_t i) {
  if (!b.break_count.empty()) ++b.break_count[i];
  for (std::int64_t k = b.offset[i]; k < b.offset[i + 1]; ++k) {
    const std::int32_t j = b.neighbour[k];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double s = (r - b.length[k]) / b.length[k];
    if (b.stiffness[k] != 0 && law.breaks(s)) {
      if (!b.released_energy.empty()) b.released_energy[i] += 0.5 * p.volume[i] * law.energy(s, b.stiffness[k], b.length[k]);
      b.stiffness[k] = 0;
    }
  }
}

// Overwrites p.fx/fy/fz with the bond force density on the points point_of(0 .. count-1)
// (eq 1, first term). With Fracture, a bond whose stretch leaves [-s0c, s0t] gets stiffness 0
// for ever (eq 8). point_of is the identity for the whole solid (inlined away) or a list of
// the awake points when floes sleep (coupling/sleeping_floes.hpp).
template <bool Fracture, class Law, class PointOf>
void compute_bond_forces_over(const Law& law, Particles& p, Bonds& b, std::int64_t count, PointOf point_of) {
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  const std::int64_t* __restrict offset = b.offset.data();
  const std::int32_t* __restrict nbr = b.neighbour.data();
  const double* __restrict length = b.length.data();
  const BondStiffness* __restrict stiffness = b.stiffness.data();
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < count; ++a) {
    const std::int64_t i = point_of(a);
    const double xi = x[i], yi = y[i], zi = z[i];
    double sx = 0.0, sy = 0.0, sz = 0.0;
    // Largest excess of a stretch over its limit among the point's intact bonds: > 0 if one
    // breaks now. Bonds broken earlier are left out, or a cracked point would be rescanned
    // every step.
    double worst = -std::numeric_limits<double>::infinity();
#pragma omp simd reduction(+ : sx, sy, sz) reduction(max : worst)
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) {
      const std::int32_t j = nbr[k];
      const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double s = (r - length[k]) / length[k];  // eq 5
      double kb = stiffness[k];
      if constexpr (Fracture) {
        // No store here: a breaking bond only drops out of this sum. The loop streams its
        // arrays read-only; the rare points with a breaking bond are written after it.
        const double over = law.excess(s);
        const double live_over = kb != 0.0 ? over : -std::numeric_limits<double>::infinity();
        kb = over > 0.0 ? 0.0 : kb;
        worst = live_over > worst ? live_over : worst;
      }
      const double f = law.force(s, kb) / r;  // along the unit deformed bond (dx, dy, dz) / r
      sx += f * dx;
      sy += f * dy;
      sz += f * dz;
    }
    if constexpr (Fracture) {
      if (worst > 0.0) break_bonds_of_point(law, p, b, i);
    }
    fx[i] = sx;
    fy[i] = sy;
    fz[i] = sz;
  }
}

// Every point; the number of bond updates is bonds.size().
template <bool Fracture, class Law>
void compute_bond_forces(const Law& law, Particles& p, Bonds& b) {
  compute_bond_forces_over<Fracture>(law, p, b, static_cast<std::int64_t>(p.size()), [](std::int64_t a) { return a; });
}

template <class Law>
void compute_bond_forces(const Law& law, Particles& p, Bonds& b, bool fracture) {
  if (fracture)
    compute_bond_forces<true>(law, p, b);
  else
    compute_bond_forces<false>(law, p, b);
}

// Only the listed points (ascending); the others' forces are left as they are.
template <class Law>
void compute_bond_forces_of(const Law& law, Particles& p, Bonds& b, bool fracture, const std::vector<std::int32_t>& points) {
  const std::int32_t* list = points.data();
  const auto count = static_cast<std::int64_t>(points.size());
  auto point_of = [list](std::int64_t a) { return static_cast<std::int64_t>(list[a]); };
  if (fracture)
    compute_bond_forces_over<true>(law, p, b, count, point_of);
  else
    compute_bond_forces_over<false>(law, p, b, count, point_of);
}

}  // namespace periship::peri
