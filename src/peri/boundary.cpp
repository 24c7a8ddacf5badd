#include "peri/boundary.hpp"

#include <algorithm>
#include <cmath>

#include "numerics/ramp.hpp"

namespace periship::peri {

std::vector<std::int32_t> points_in_box(const Particles& p, const Box& box) {
  double size = 0.0;
  for (int d = 0; d < 3; ++d) size = std::max(size, std::abs(box.max[d] - box.min[d]));
  const double tol = 1e-9 * std::max(size, 1e-12);
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double c[3] = {p.x0[i], p.y0[i], p.z0[i]};
    bool inside = true;
    for (int d = 0; d < 3; ++d) inside = inside && c[d] >= box.min[d] - tol && c[d] <= box.max[d] + tol;
    if (inside) out.push_back(static_cast<std::int32_t>(i));
  }
  return out;
}

void add_body_forces(Particles& p, const std::vector<BoundaryCondition>& bcs, double t) {
  for (const auto& bc : bcs) {
    if (bc.kind != ConditionKind::BodyForce) continue;
    const double r = numerics::ramp_factor(t, bc.ramp_time);
    double* f[3] = {p.fx.data(), p.fy.data(), p.fz.data()};
    for (const std::int32_t i : bc.points)
      for (int d = 0; d < 3; ++d)
        if (bc.components[d]) f[d][i] += r * bc.value[d];
  }
}

void constrain_positions(Particles& p, const std::vector<BoundaryCondition>& bcs, double t) {
  double* x[3] = {p.x.data(), p.y.data(), p.z.data()};
  const double* x0[3] = {p.x0.data(), p.y0.data(), p.z0.data()};
  for (const auto& bc : bcs) {
    if (bc.kind == ConditionKind::BodyForce) continue;
    const bool fixed = bc.kind == ConditionKind::Fixed;
    const double travel = fixed ? 0.0 : numerics::ramp_integral(t, bc.ramp_time);
    for (const std::int32_t i : bc.points)
      for (int d = 0; d < 3; ++d)
        if (bc.components[d]) x[d][i] = fixed ? x0[d][i] : x0[d][i] + bc.value[d] * travel;
  }
}

void constrain_velocities(Particles& p, const std::vector<BoundaryCondition>& bcs, double t) {
  double* v[3] = {p.vx.data(), p.vy.data(), p.vz.data()};
  for (const auto& bc : bcs) {
    if (bc.kind == ConditionKind::BodyForce) continue;
    const double r = bc.kind == ConditionKind::Fixed ? 0.0 : numerics::ramp_factor(t, bc.ramp_time);
    for (const std::int32_t i : bc.points)
      for (int d = 0; d < 3; ++d)
        if (bc.components[d]) v[d][i] = r * bc.value[d];
  }
}

std::vector<std::uint8_t> constrained_components(std::size_t n, const std::vector<BoundaryCondition>& bcs) {
  std::vector<std::uint8_t> flags(3 * n, 0);
  for (const auto& bc : bcs) {
    if (bc.kind == ConditionKind::BodyForce) continue;
    for (const std::int32_t i : bc.points)
      for (int d = 0; d < 3; ++d)
        if (bc.components[d]) flags[3 * i + d] = 1;
  }
  return flags;
}

double boundary_power(const Particles& p, const std::vector<BoundaryCondition>& bcs, const std::vector<Vec3>& reactions,
                      double t) {
  double power = 0.0;
  for (std::size_t c = 0; c < bcs.size(); ++c) {
    const BoundaryCondition& bc = bcs[c];
    const double r = numerics::ramp_factor(t, bc.ramp_time);
    if (bc.kind == ConditionKind::Velocity) {
      for (int d = 0; d < 3; ++d)
        if (bc.components[d]) power -= reactions[c][d] * bc.value[d] * r;
    } else if (bc.kind == ConditionKind::BodyForce) {
      for (const std::int32_t i : bc.points) {
        const double v[3] = {p.vx[i], p.vy[i], p.vz[i]};
        for (int d = 0; d < 3; ++d)
          if (bc.components[d]) power += p.volume[i] * bc.value[d] * r * v[d];
      }
    }
  }
  return power;
}

double constrained_kinetic_energy(const Particles& p, const std::vector<BoundaryCondition>& bcs, double density) {
  double e = 0.0;
  for (const BoundaryCondition& bc : bcs) {
    if (bc.kind != ConditionKind::Velocity) continue;
    for (const std::int32_t i : bc.points) {
      const double v[3] = {p.vx[i], p.vy[i], p.vz[i]};
      for (int d = 0; d < 3; ++d)
        if (bc.components[d]) e += 0.5 * density * p.volume[i] * v[d] * v[d];
    }
  }
  return e;
}

Vec3 region_force(const Particles& p, const std::vector<std::int32_t>& points) {
  Vec3 f{0, 0, 0};
  for (const std::int32_t i : points) {
    f[0] += p.volume[i] * p.fx[i];
    f[1] += p.volume[i] * p.fy[i];
    f[2] += p.volume[i] * p.fz[i];
  }
  return f;
}

}  // namespace periship::peri
