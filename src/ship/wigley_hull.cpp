#include "ship/wigley_hull.hpp"

#include <algorithm>
#include <cmath>

#include "ship/mesh_loft.hpp"

namespace periship::ship {

HullMesh wigley_hull(const WigleyParams& p) {
  const int nx = divisions(p.length, p.triangle_size, 8);
  const int nz_below = divisions(p.draft, p.triangle_size, 4);
  const int nz_above = divisions(p.depth - p.draft, p.triangle_size, 1);
  const int nd = divisions(0.5 * p.breadth, p.triangle_size, 2);
  std::vector<HalfSection> stations;
  for (int i = 0; i <= nx; ++i) {
    const double x = -0.5 * p.length + p.length * i / nx;
    const double fx = i == 0 || i == nx ? 0.0 : 1.0 - std::pow(2.0 * x / p.length, 2);  // exact 0 at the ends
    HalfSection s;
    for (int j = 0; j <= nz_below + nz_above; ++j) {
      const double z = j <= nz_below ? p.draft * j / nz_below : p.draft + (p.depth - p.draft) * (j - nz_below) / nz_above;
      const double zeta = std::min(z - p.draft, 0.0) / p.draft;
      s.emplace_back(x, j == 0 ? 0.0 : -0.5 * p.breadth * fx * (1.0 - zeta * zeta), z);
    }
    add_deck(s, p.depth, nd);
    stations.push_back(s);
  }
  return loft(stations);
}

// V(d) = B (2L/3) int_{-T}^{d-T} (1 - zeta^2/T^2) dzeta: the waterline integral of
// (1 - (2x/L)^2) is 2L/3 and the section is B (1 - zeta^2/T^2) wide.
double wigley_volume(const WigleyParams& p, double d) {
  const double T = p.draft;
  auto F = [&](double z) { return z - z * z * z / (3 * T * T); };
  return p.breadth * 2.0 * p.length / 3.0 * (F(d - T) - F(-T));
}

// KB(d) = int z A(z) dz / V with A(z) the section sum at height z above the keel.
double wigley_kb(const WigleyParams& p, double d) {
  const double T = p.draft;
  // int_{-T}^{d-T} (zeta + T)(1 - zeta^2/T^2) dzeta
  auto G = [&](double z) { return z * z / 2 - z * z * z * z / (4 * T * T) + T * (z - z * z * z / (3 * T * T)); };
  return p.breadth * 2.0 * p.length / 3.0 * (G(d - T) - G(-T)) / wigley_volume(p, d);
}

}  // namespace periship::ship
