#pragma once
#include <cmath>
#include <cstddef>
#include <limits>

#include "peri/bonds.hpp"
#include "peri/particles.hpp"

namespace periship::peri {

// Largest stable explicit step (Silling & Askari 2005, eq 16):
//   dt_i = sqrt(2 rho / sum_j V_j c / |xi_ij|), min over the points,
// here with the full bond stiffness k = c V_j beta G in place of V_j c. Multiply by a safety
// factor < 1 before use. Returns +inf for a body with no bonds.
// extra_stiffness(i), N/m^4 like the sum: stiffness point i may gain from other sources (the
// contact springs it can hold), added to its bond sum; 0 by default.
template <class Extra>
double stable_time_step(const Particles& p, const Bonds& b, double density, Extra extra_stiffness) {
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double sum = stiffness_over_length_sum(b, i) + extra_stiffness(i);
    if (sum > 0.0) dt = std::min(dt, std::sqrt(2.0 * density / sum));
  }
  return dt;
}
inline double stable_time_step(const Particles& p, const Bonds& b, double density) {
  return stable_time_step(p, b, density, [](std::size_t) { return 0.0; });
}

}  // namespace periship::peri
