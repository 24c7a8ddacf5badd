#include "coupling/water.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace periship::coupling {
namespace {

// Calls f.template operator()<G, B, D>() with the run-time switches as template arguments, so a
// switched-off effect is compiled out of the point loop rather than tested per point.
template <class F>
void with_effects(bool g, bool b, bool d, F&& f) {
  const int key = (g ? 4 : 0) | (b ? 2 : 0) | (d ? 1 : 0);
  switch (key) {
    case 0: f.template operator()<false, false, false>(); break;
    case 1: f.template operator()<false, false, true>(); break;
    case 2: f.template operator()<false, true, false>(); break;
    case 3: f.template operator()<false, true, true>(); break;
    case 4: f.template operator()<true, false, false>(); break;
    case 5: f.template operator()<true, false, true>(); break;
    case 6: f.template operator()<true, true, false>(); break;
    default: f.template operator()<true, true, true>(); break;
  }
}

struct Face {
  int axis;
  int sign;
};
constexpr Face kFaces[6] = {{0, -1}, {0, 1}, {1, -1}, {1, 1}, {2, -1}, {2, 1}};

}  // namespace

WaterForces::WaterForces(const peri::Particles& p, const peri::Bonds& b, const WaterSpec& spec, double ice_density)
    : spec_(spec), ice_density_(ice_density) {
  const std::size_t count = p.size();
  if (count > 0 && std::all_of(p.spacing.begin(), p.spacing.end(), [&](double s) { return s == p.spacing[0]; }) &&
      std::all_of(p.volume.begin(), p.volume.end(), [&](double v) { return v == p.volume[0]; })) {
    uniform_spacing_ = p.spacing[0];
    uniform_volume_ = p.volume[0];
    uniform_points_ = count;
  }
  if (!spec_.drag) return;
  const std::size_t n = p.size();
  face_bond_.assign(n, {kNoFace, kNoFace, kNoFace, kNoFace, kNoFace, kNoFace});
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = p.spacing[i];
    const peri::BondSlots bonds = b.of(i);
    for (std::int64_t local = 0; local < bonds.size(); ++local) {
      const auto j = static_cast<std::size_t>(b.neighbour[bonds[local]]);
      const double xi[3] = {p.x0[j] - p.x0[i], p.y0[j] - p.y0[i], p.z0[j] - p.z0[i]};
      for (int f = 0; f < 6; ++f) {
        const int a = kFaces[f].axis;
        const bool along = std::abs(xi[a] - kFaces[f].sign * dx) < 1e-6 * dx &&
                           std::abs(xi[(a + 1) % 3]) < 1e-6 * dx && std::abs(xi[(a + 2) % 3]) < 1e-6 * dx;
        if (along && local < kNoFace) face_bond_[i][f] = static_cast<std::uint16_t>(local);
      }
    }
  }
  if (b.break_count.size() != n) return;  // bonds without a break count: read the mask every time
  exposed_.resize(n);
  exposed_at_ = b.break_count;
  for (std::size_t i = 0; i < n; ++i) exposed_[i] = exposed_faces(b, i);
}

std::uint8_t WaterForces::exposed_faces(const peri::Bonds& b, std::size_t i) const {
  const auto& faces = face_bond_[i];
  std::uint8_t mask = 0;
  for (int f = 0; f < 6; ++f)
    if (faces[f] == kNoFace || b.stiffness[b.of(i)[faces[f]]] == 0) mask |= static_cast<std::uint8_t>(1u << f);
  return mask;
}

template <bool Gravity, bool Buoyancy, bool Drag, bool Uniform>
void WaterForces::add(peri::Particles& p, const peri::Bonds& b, peri::PointFilter which) const {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const double g = spec_.gravity_accel, rho_w = spec_.density, level = spec_.level;
  const double weight = ice_density_ * g;
  const double form = 0.25 * rho_w * spec_.form_drag_coefficient;
  const double skin = rho_w * spec_.skin_drag_velocity;
  // The drag power (W, for the energy ledger) is summed per fixed block of points and the
  // blocks in order, so it is bitwise the same for any thread count (a resumed run on another
  // thread count must reproduce the ledger).
  constexpr std::int64_t kBlock = 256;
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> block_power(static_cast<std::size_t>(blocks), 0.0);
#pragma omp parallel for schedule(static)
  for (std::int64_t blk = 0; blk < blocks; ++blk) {
    double power = 0.0;
    for (std::int64_t i = blk * kBlock; i < std::min(n, (blk + 1) * kBlock); ++i) {
      if (!which.visits(static_cast<std::size_t>(i))) continue;
      // One size for every point (a lattice of one spacing): the two arrays are not read, a
      // sixth less of the stage's memory traffic, which is what bounds it.
      const double d = Uniform ? uniform_spacing_ : p.spacing[i];
      const double lw = immersed_length(p.z[i], d, level);
      double f[3] = {0.0, 0.0, 0.0};
      if constexpr (Gravity) f[2] -= weight;                 // eq 14
      if constexpr (Buoyancy) f[2] += rho_w * g * lw / d;    // eqs 15-16
      if constexpr (Drag) {
        if (lw > 0.0) {
          const double u[3] = {p.vx[i] - spec_.current[0], p.vy[i] - spec_.current[1], p.vz[i] - spec_.current[2]};
          const auto at = static_cast<std::size_t>(i);
          std::uint8_t mask;
          if (exposed_.size() == static_cast<std::size_t>(n) && b.break_count.size() == exposed_.size()) {
            if (exposed_at_[at] != b.break_count[at]) {  // some of its bonds broke: look again
              exposed_[at] = exposed_faces(b, at);
              exposed_at_[at] = b.break_count[at];
            }
            mask = exposed_[at];
          } else {
            mask = exposed_faces(b, at);
          }
          auto exposed = [mask](int face) { return ((mask >> face) & 1u) != 0; };
          double force[3] = {0.0, 0.0, 0.0};
          // Side faces are wet over l_w; the lower face once the point touches water; the upper
          // face only when the point is fully under.
          const double area[6] = {d * lw, d * lw, d * lw, d * lw, d * d, lw >= d ? d * d : 0.0};
          for (int face = 0; face < 6; ++face) {
            if (area[face] == 0.0 || !exposed(face)) continue;
            const int a = kFaces[face].axis;
            force[a] -= form * area[face] * std::abs(u[a]) * u[a];
          }
          if (exposed(4)) {
            force[0] -= skin * d * d * u[0];
            force[1] -= skin * d * d * u[1];
          }
          const double inv_volume = 1.0 / (Uniform ? uniform_volume_ : p.volume[i]);
          for (int a = 0; a < 3; ++a) f[a] += force[a] * inv_volume;
          power += force[0] * p.vx[i] + force[1] * p.vy[i] + force[2] * p.vz[i];
        }
      }
      p.fx[i] += f[0];
      p.fy[i] += f[1];
      p.fz[i] += f[2];
    }
    block_power[static_cast<std::size_t>(blk)] = power;
  }
  double power = 0.0;
  for (const double b_power : block_power) power += b_power;
  last_drag_power_ = power;
}

void WaterForces::add_forces(peri::Particles& p, const peri::Bonds& b, peri::PointFilter which) const {
  const bool uniform = uniform_spacing_ > 0.0 && p.size() == uniform_points_;
  with_effects(spec_.gravity, spec_.buoyancy, spec_.drag, [&]<bool G, bool B, bool D>() {
    if (uniform)
      add<G, B, D, true>(p, b, which);
    else
      add<G, B, D, false>(p, b, which);
  });
}

Vec3 WaterForces::net_force(const peri::Particles& p, const peri::Bonds& b) const {
  // The same kernel on zeroed force arrays, so the figure is exactly what add_forces applies.
  peri::Particles copy = p;
  std::fill(copy.fx.begin(), copy.fx.end(), 0.0);
  std::fill(copy.fy.begin(), copy.fy.end(), 0.0);
  std::fill(copy.fz.begin(), copy.fz.end(), 0.0);
  add_forces(copy, b);
  Vec3 sum{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    sum[0] += copy.volume[i] * copy.fx[i];
    sum[1] += copy.volume[i] * copy.fy[i];
    sum[2] += copy.volume[i] * copy.fz[i];
  }
  return sum;
}

double WaterForces::potential_energy(const peri::Particles& p) const {
  const double g = spec_.gravity_accel, level = spec_.level;
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double d = p.spacing[i], z = p.z[i];
    double u = 0.0;
    if (spec_.gravity) u += ice_density_ * g * z;
    if (spec_.buoyancy) {
      // Lambda(z) = integral_z^inf l_w dz': 0 above, e^2/2 across (e = immersed length), then
      // linear below, so that -dU/dz is the buoyancy of eq 16.
      const double top = level + 0.5 * d - z;  // immersed length before clamping
      const double lambda = top <= 0.0 ? 0.0 : (top <= d ? 0.5 * top * top : 0.5 * d * d + d * (top - d));
      u += spec_.density * g / d * lambda;
    }
    sum += p.volume[i] * u;
  }
  return sum;
}

}  // namespace periship::coupling
