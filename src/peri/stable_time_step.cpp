#include "peri/stable_time_step.hpp"

#include <cmath>
#include <limits>

namespace periship::peri {

double stable_time_step(const Particles& p, const Bonds& b, double density) {
  return stable_time_step(p, b, density, [](std::size_t) { return 0.0; });
}

}  // namespace periship::peri
