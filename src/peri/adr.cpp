#include "peri/adr.hpp"

#include <cmath>

namespace periship::peri {
namespace {

// Total force density (bonds + body) on every point.
void residual_forces(Solid& s, const std::vector<BoundaryCondition>& bcs, double t) {
  peri::compute_bond_forces<false>(s.material.law, s.points, s.bonds);
  add_body_forces(s.points, bcs, t);
}

// Fictitious density lambda_i = 1/4 dt^2 sum_j k_ij / |xi_ij| (Kilic & Madenci 2010, eq 23 with
// the stiffness matrix bounded by the bond stiffness sums); dt = 1.
std::vector<double> fictitious_density(const Solid& s) {
  const std::size_t n = s.points.size();
  std::vector<double> lambda(n, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double sum = stiffness_over_length_sum(s.bonds, i);
    if (sum > 0.0) lambda[i] = 0.25 * sum;
  }
  return lambda;
}

}  // namespace

AdrResult relax(Solid& s, const std::vector<BoundaryCondition>& bcs, double t_load, const AdrOptions& o) {
  Particles& p = s.points;
  const std::size_t n = p.size();
  const auto fixed = constrained_components(n, bcs);
  const auto lambda = fictitious_density(s);
  double* x[3] = {p.x.data(), p.y.data(), p.z.data()};
  const double* x0[3] = {p.x0.data(), p.y0.data(), p.z0.data()};
  double* f[3] = {p.fx.data(), p.fy.data(), p.fz.data()};
  double* v[3] = {p.vx.data(), p.vy.data(), p.vz.data()};

  // Norm of the applied load: the body forces alone.
  for (int d = 0; d < 3; ++d) std::fill(f[d], f[d] + n, 0.0);
  add_body_forces(p, bcs, t_load);
  double applied2 = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d)
      if (!fixed[3 * i + d]) applied2 += f[d][i] * f[d][i];
  const double applied = std::sqrt(applied2);

  constrain_positions(p, bcs, t_load);
  for (int d = 0; d < 3; ++d) std::fill(v[d], v[d] + n, 0.0);
  std::vector<double> f_old(3 * n, 0.0);
  // Per-point shares of the three sums below, added up serially in point order so the result
  // does not depend on the thread count.
  std::vector<double> share_res2(n), share_num(n), share_den(n);
  AdrResult result;
  double damping = 0.0;
  for (std::int64_t it = 0; it < o.max_iterations; ++it) {
    residual_forces(s, bcs, t_load);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double res2 = 0.0, num = 0.0, den = 0.0;
      for (int d = 0; d < 3; ++d) {
        if (fixed[3 * i + d]) continue;
        const double fi = f[d][i];
        res2 += fi * fi;
        // Local diagonal stiffness  K_ii = -(F^n - F^{n-1}) / (lambda dt v^{n-1/2})  (eq 27).
        const double u = x[d][i] - x0[d][i];
        if (it > 0 && v[d][i] != 0.0) num += -u * (fi - f_old[3 * i + d]) / (lambda[i] * v[d][i]) * u;
        den += u * u;
      }
      share_res2[i] = res2;
      share_num[i] = num;
      share_den[i] = den;
    }
    double res2 = 0.0, num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      res2 += share_res2[i];
      num += share_num[i];
      den += share_den[i];
    }
    result.iterations = it;
    result.residual_ratio = applied > 0.0 ? std::sqrt(res2) / applied : std::sqrt(res2);
    if (o.progress && it % 200 == 0) o.progress(it, result.residual_ratio);
    if (result.residual_ratio <= o.tolerance && it > 0) {
      result.converged = true;
      break;
    }
    // Damping c = 2 sqrt(u K u / u u) (eq 26), kept below 2 so (2 - c) stays positive.
    damping = (den > 0.0 && num > 0.0) ? std::min(2.0 * std::sqrt(num / den), 1.99) : 0.0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        if (fixed[3 * i + d]) continue;
        const double fi = f[d][i];
        // Velocity update (eq 22); the first half step starts from rest (eq 25).
        v[d][i] = it == 0 ? 0.5 * fi / lambda[i] : ((2.0 - damping) * v[d][i] + 2.0 * fi / lambda[i]) / (2.0 + damping);
        x[d][i] += v[d][i];
        f_old[3 * i + d] = fi;
      }
  }
  for (int d = 0; d < 3; ++d) std::fill(v[d], v[d] + n, 0.0);
  return result;
}

}  // namespace periship::peri
