#include "ship/resistance.hpp"

#include <algorithm>
#include <cmath>

namespace periship::ship {

double ResistanceModel::ittc1957_cf(double re) {
  const double l = std::log10(std::max(re, 1e4)) - 2.0;
  return 0.075 / (l * l);
}

double ResistanceModel::operator()(double v) const {
  const double u = std::abs(v);
  double r = 0.0;
  switch (kind) {
    case ResistanceKind::Ittc1957:
      r = 0.5 * water_density * wetted_area * u * u * (1.0 + form_factor) * ittc1957_cf(u * length / kinematic_viscosity);
      break;
    case ResistanceKind::Quadratic: r = reference_force * (u / reference_speed) * (u / reference_speed); break;
    case ResistanceKind::Table: {
      if (speeds.empty()) break;
      if (u >= speeds.back()) {
        r = forces.back() * (u / speeds.back()) * (u / speeds.back());
        break;
      }
      double v0 = 0.0, f0 = 0.0;  // R(0) = 0
      for (std::size_t i = 0; i < speeds.size(); ++i) {
        if (u <= speeds[i]) {
          r = f0 + (forces[i] - f0) * (u - v0) / (speeds[i] - v0);
          break;
        }
        v0 = speeds[i];
        f0 = forces[i];
      }
      break;
    }
  }
  return v < 0 ? -r : r;
}

double ResistanceModel::balance_speed(double thrust) const {
  if (!(thrust > 0)) return 0.0;
  double lo = 0.0, hi = 1.0;
  while ((*this)(hi) < thrust && hi < 1e6) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((*this)(mid) < thrust ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double TimeCurve::operator()(double t) const {
  if (times.empty()) return 0.0;
  if (t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  const auto it = std::upper_bound(times.begin(), times.end(), t);  // first time > t
  const std::size_t i = static_cast<std::size_t>(it - times.begin());
  const double t0 = times[i - 1], t1 = times[i];
  return values[i - 1] + (values[i] - values[i - 1]) * (t - t0) / (t1 - t0);
}

}  // namespace periship::ship
