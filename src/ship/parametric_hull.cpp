#include "ship/parametric_hull.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ship/mesh_loft.hpp"

namespace periship::ship {

ContainerHullParams ContainerHullParams::table1(double length, double triangle_size) {
  ContainerHullParams p;
  const double s = length / p.length;
  p.length = length;
  p.breadth *= s;
  p.draft *= s;
  p.depth *= s;
  p.triangle_size = triangle_size;
  return p;
}

HullMesh container_hull(const ContainerHullParams& p) {
  const double L = p.length, T = p.draft;
  if (!(p.depth > T)) throw std::invalid_argument("container hull: the depth must exceed the draft");
  if (p.entrance_fraction + p.run_fraction > 1.0)
    throw std::invalid_argument("container hull: entrance and run longer than the hull");
  const double tan_rake = std::tan(p.stem_rake_deg * std::numbers::pi / 180.0);
  const double x_aft = -0.5 * L;                         // transom at the AP
  const double x_f = 0.5 * L - p.entrance_fraction * L;  // forward shoulder: the entrance starts here
  const double x_m = x_aft + p.run_fraction * L;         // aft shoulder
  const double x_start = p.bow_length > 0 ? 0.5 * L - p.bow_length : x_aft;
  if (x_start > x_f + 1e-12 * L || x_start < x_aft - 1e-12 * L)
    throw std::invalid_argument("container hull: bow_length must lie between the entrance length and Lpp");
  auto x_stem = [&](double z) { return 0.5 * L + (z - T) * tan_rake; };
  if (!(x_stem(0.0) > x_f)) throw std::invalid_argument("container hull: the stem rake reaches behind the entrance");

  const int n_body = x_f - x_start > 0 ? divisions(x_f - x_start, p.triangle_size, 1) : 0;
  const int n_ent = divisions(x_stem(p.depth) - x_f, p.triangle_size, 4);
  const int nz_below = divisions(T, p.triangle_size, 4);
  const int nz_above = divisions(p.depth - T, p.triangle_size, 1);
  const int nd = divisions(0.5 * p.breadth, p.triangle_size, 2);
  const double q = p.section_exponent;

  std::vector<HalfSection> stations;
  for (int i = 0; i <= n_body + n_ent; ++i) {
    HalfSection s;
    for (int j = 0; j <= nz_below + nz_above; ++j) {
      const double z = j <= nz_below ? T * j / nz_below : T + (p.depth - T) * (j - nz_below) / nz_above;
      double x, X;
      if (i <= n_body && n_body > 0) {  // constant-x stations aft of the entrance
        x = x_start + (x_f - x_start) * i / n_body;
        const double r = x < x_m ? (x_m - x) / (x_m - x_aft) : 0.0;
        X = 1.0 - (1.0 - p.transom_fraction) * std::pow(r, p.run_exponent);
      } else {  // entrance: stretched to the raked stem at this height
        const double sfrac = static_cast<double>(i - n_body) / n_ent;
        x = x_f + sfrac * (x_stem(z) - x_f);
        X = i == n_body + n_ent ? 0.0 : 1.0 - std::pow(sfrac, p.entrance_exponent);
      }
      const double Z = z >= T ? 1.0 : 1.0 - std::pow(1.0 - z / T, q);
      s.emplace_back(x, j == 0 ? 0.0 : -0.5 * p.breadth * X * Z, z);
    }
    add_deck(s, p.depth, nd);
    stations.push_back(s);
  }
  return loft(stations);
}

}  // namespace periship::ship
