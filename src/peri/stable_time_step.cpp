#include "peri/stable_time_step.hpp"

#include <cmath>
#include <limits>

namespace periship::peri {

double stable_time_step(const Particles& p, const Bonds& b, double density) {
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double sum = stiffness_over_length_sum(b, i);
    if (sum > 0.0) dt = std::min(dt, std::sqrt(2.0 * density / sum));
  }
  return dt;
}

}  // namespace periship::peri
