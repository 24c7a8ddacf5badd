#include "forces/water.hpp"

#include "forces/water_lanes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace periship::forces {
namespace {

// Calls f.template operator()<S...>() with the run-time switches S as template arguments, so
// a switched-off effect is compiled out of the point loop rather than tested per point.
template <bool... Fixed, class F>
void with_switches(F&& f) {
  f.template operator()<Fixed...>();
}
template <bool... Fixed, class F, class... Rest>
void with_switches(F&& f, bool first, Rest... rest) {
  if (first)
    with_switches<Fixed..., true>(f, rest...);
  else
    with_switches<Fixed..., false>(f, rest...);
}

struct Face {
  int axis;
  int sign;
};
constexpr Face kFaces[6] = {{0, -1}, {0, 1}, {1, -1}, {1, 1}, {2, -1}, {2, 1}};

}  // namespace

WaterForces::WaterForces(const peri::Particles& p, const peri::Bonds& b, const WaterSpec& spec, double ice_density)
    : spec_(spec), ice_density_(ice_density) {
  const std::size_t n = p.size();
  if (n > 0 && std::all_of(p.spacing.begin(), p.spacing.end(), [&](double s) { return s == p.spacing[0]; }) &&
      std::all_of(p.volume.begin(), p.volume.end(), [&](double v) { return v == p.volume[0]; })) {
    uniform_spacing_ = p.spacing[0];
    uniform_volume_ = p.volume[0];
    uniform_points_ = n;
  }
  if (!spec_.drag) return;
  face_bond_.assign(n, {kNoFace, kNoFace, kNoFace, kNoFace, kNoFace, kNoFace});
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = p.spacing[i];
    const peri::BondSlots bonds = b.of(i);
    for (std::int64_t local = 0; local < bonds.size(); ++local) {
      const auto j = static_cast<std::size_t>(b.neighbour[bonds[local]]);
      const double xi[3] = {p.x0[j] - p.x0[i], p.y0[j] - p.y0[i], p.z0[j] - p.z0[i]};
      for (int f = 0; f < 6; ++f) {
        const int a = kFaces[f].axis;
        const bool along = std::abs(xi[a] - kFaces[f].sign * dx) < 1e-6 * dx && std::abs(xi[(a + 1) % 3]) < 1e-6 * dx &&
                           std::abs(xi[(a + 2) % 3]) < 1e-6 * dx;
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

void WaterForces::refresh_exposed(const peri::Bonds& b, std::size_t lo, std::size_t hi) const {
  // Most steps break no bond: one comparison of the two ranges settles that.
  if (std::memcmp(&exposed_at_[lo], &b.break_count[lo], (hi - lo) * sizeof(std::uint32_t)) == 0) return;
  for (std::size_t i = lo; i < hi; ++i)
    if (exposed_at_[i] != b.break_count[i]) {  // some of its bonds broke: look again
      exposed_[i] = exposed_faces(b, i);
      exposed_at_[i] = b.break_count[i];
    }
}

template <bool Gravity, bool Buoyancy, bool Drag, bool Uniform, bool Filtered>
void WaterForces::add(peri::Particles& p, const peri::Bonds& b, peri::PointFilter which) const {
  using namespace lanes;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const double rho_w = spec_.density;
  const WaterConstants c{spec_.level,
                         ice_density_ * spec_.gravity_accel,
                         rho_w * spec_.gravity_accel,
                         0.25 * rho_w * spec_.form_drag_coefficient,
                         rho_w * spec_.skin_drag_velocity,
                         {spec_.current[0], spec_.current[1], spec_.current[2]}};
  const bool cached = exposed_.size() == static_cast<std::size_t>(n) && b.break_count.size() == exposed_.size();
  // One size for every point (a lattice of one spacing): the spacing and volume arrays are not
  // read, a sixth less of the stage's memory traffic.
  const double spacing = uniform_spacing_, inv_volume = 1.0 / uniform_volume_;
  const i64x4 visit_flag = splat(std::int64_t{which.visit_asleep ? -1 : 0});
  // Four points from index i on (faces: theirs); past `valid` the lanes are inert (visited 0).
  auto gather = [&](std::int64_t i, const std::uint8_t* faces, int valid) {
    if (valid == 4) {
      return PointsX4{load(&p.z[i]),
                      load(&p.vx[i]),
                      load(&p.vy[i]),
                      load(&p.vz[i]),
                      Uniform ? splat(spacing) : load(&p.spacing[i]),
                      Uniform ? splat(inv_volume) : 1.0 / load(&p.volume[i]),
                      Drag ? load_bytes(faces) : splat(std::int64_t{0}),
                      Filtered ? (load_bytes(which.asleep + i) != 0) == visit_flag : splat(std::int64_t{-1})};
    }
    PointsX4 x{
        splat(0.0), splat(0.0), splat(0.0), splat(0.0), splat(1.0), splat(1.0), splat(std::int64_t{0}), splat(std::int64_t{0})};
    for (int l = 0; l < valid; ++l) {
      const auto at = static_cast<std::size_t>(i + l);
      x.z[l] = p.z[at];
      x.vx[l] = p.vx[at];
      x.vy[l] = p.vy[at];
      x.vz[l] = p.vz[at];
      x.spacing[l] = Uniform ? spacing : p.spacing[at];
      x.inv_volume[l] = Uniform ? inv_volume : 1.0 / p.volume[at];
      x.faces[l] = Drag ? faces[l] : 0;
      x.visited[l] = !Filtered || (which.asleep[at] != 0) == which.visit_asleep ? -1 : 0;
    }
    return x;
  };
  // The drag power (W, for the energy ledger) is summed per fixed block of points and the
  // blocks in order, so it is bitwise the same for any thread count (a resumed run on another
  // thread count must reproduce the ledger).
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> block_power(static_cast<std::size_t>(blocks), 0.0);
  std::vector<Vec3> block_force(static_cast<std::size_t>(blocks), Vec3{0.0, 0.0, 0.0});  // N, the same way
#pragma omp parallel for schedule(static)
  for (std::int64_t blk = 0; blk < blocks; ++blk) {
    const std::int64_t lo = blk * kBlock, hi = std::min(n, lo + kBlock);
    std::uint8_t own_faces[kBlock];
    const std::uint8_t* faces = own_faces;  // the block's exposed faces, from point lo on
    if constexpr (Drag) {
      if (cached) {
        refresh_exposed(b, static_cast<std::size_t>(lo), static_cast<std::size_t>(hi));
        faces = exposed_.data() + lo;
      } else {  // bonds without a break count: read the mask every time
        for (std::int64_t i = lo; i < hi; ++i) own_faces[i - lo] = exposed_faces(b, static_cast<std::size_t>(i));
      }
    }
    f64x4 power = splat(0.0), net[3] = {splat(0.0), splat(0.0), splat(0.0)};
    for (std::int64_t i = lo; i < hi; i += 4) {
      const int valid = static_cast<int>(std::min<std::int64_t>(4, hi - i));
      const PointsX4 in = gather(i, faces + (i - lo), valid);
      const ForcesX4 f = water_forces<Gravity, Buoyancy, Drag>(c, in);
      power += f.drag_power;
      // Inert lanes add 0 (their forces are 0, their 1 / volume 1).
      const f64x4 volume = Uniform ? splat(uniform_volume_) : 1.0 / in.inv_volume;
      net[0] += f.fx * volume;
      net[1] += f.fy * volume;
      net[2] += f.fz * volume;
      // A point the pass does not visit keeps its force to the bit (even a -0).
      auto add = [&](double* a, f64x4 df) {
        if (valid == 4) {
          const f64x4 old = load(a);
          store(a, Filtered ? select(in.visited, old + df, old) : old + df);
        } else {
          for (int l = 0; l < valid; ++l)
            if (in.visited[l]) a[l] += df[l];
        }
      };
      add(&p.fx[i], f.fx);
      add(&p.fy[i], f.fy);
      add(&p.fz[i], f.fz);
    }
    block_power[static_cast<std::size_t>(blk)] = (power[0] + power[1]) + (power[2] + power[3]);
    for (int a = 0; a < 3; ++a) block_force[static_cast<std::size_t>(blk)][a] = (net[a][0] + net[a][1]) + (net[a][2] + net[a][3]);
  }
  double power = 0.0;
  Vec3 force{0.0, 0.0, 0.0};
  for (std::int64_t blk = 0; blk < blocks; ++blk) {
    power += block_power[static_cast<std::size_t>(blk)];
    for (int a = 0; a < 3; ++a) force[a] += block_force[static_cast<std::size_t>(blk)][a];
  }
  last_drag_power_ = power;
  last_net_force_ = force;
}

void WaterForces::add_forces(peri::Particles& p, const peri::Bonds& b, peri::PointFilter which) const {
  const bool uniform = uniform_spacing_ > 0.0 && p.size() == uniform_points_;
  if (!which.asleep && which.visit_asleep) {  // the asleep points when none sleeps: nothing to add
    last_drag_power_ = 0.0;
    last_net_force_ = {0.0, 0.0, 0.0};
    return;
  }
  with_switches([&]<bool G, bool B, bool D, bool U, bool F>() { add<G, B, D, U, F>(p, b, which); }, spec_.gravity, spec_.buoyancy,
                spec_.drag, uniform, which.asleep != nullptr);
}

Vec3 WaterForces::net_force(const peri::Particles& p, const peri::Bonds& b) const {
  // The pass itself sums what it applies (last_net_force); run on a copy, leaving p as it is.
  peri::Particles copy = p;
  add_forces(copy, b);
  return last_net_force_;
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

}  // namespace periship::forces
