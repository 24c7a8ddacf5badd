#include "ship/hull_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periship::ship {

HullFootprint::HullFootprint(const ship::HullMesh& mesh, double z_low, double z_high, double distance, double cell)
    : cell_(cell) {
  const double lo = z_low - distance, hi = z_high + distance;
  std::vector<std::array<double, 4>> boxes;  // xy bounds of the triangles at the ice's height
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 4> all{inf, inf, -inf, -inf};  // their union
  for (const auto& t : mesh.triangles) {
    double tz0 = inf, tz1 = -inf;
    std::array<double, 4> b{inf, inf, -inf, -inf};
    for (const int v : t) {
      const ship::Vec3& p = mesh.vertices[v];
      tz0 = std::min(tz0, p.z());
      tz1 = std::max(tz1, p.z());
      b = {std::min(b[0], p.x()), std::min(b[1], p.y()), std::max(b[2], p.x()), std::max(b[3], p.y())};
    }
    if (tz1 < lo || tz0 > hi) continue;
    boxes.push_back(b);
    all = {std::min(all[0], b[0]), std::min(all[1], b[1]), std::max(all[2], b[2]), std::max(all[3], b[3])};
  }
  if (boxes.empty()) return;  // no hull at the ice's height: nothing is ever near
  const auto [xmin, ymin, xmax, ymax] = all;
  const double grow = distance + cell;  // whole cells beyond the distance
  x0_ = xmin - grow;
  y0_ = ymin - grow;
  nx_ = static_cast<long>(std::ceil((xmax - xmin + 2 * grow) / cell_)) + 1;
  ny_ = static_cast<long>(std::ceil((ymax - ymin + 2 * grow) / cell_)) + 1;
  std::vector<std::uint8_t> hull(static_cast<std::size_t>(nx_ * ny_), 0);
  auto cell_of = [&](double v, double origin, long n) {
    return std::clamp(static_cast<long>(std::floor((v - origin) / cell_)), 0L, n - 1);
  };
  for (const auto& b : boxes)
    for (long j = cell_of(b[1], y0_, ny_); j <= cell_of(b[3], y0_, ny_); ++j)
      for (long i = cell_of(b[0], x0_, nx_); i <= cell_of(b[2], x0_, nx_); ++i) hull[j * nx_ + i] = 1;
  // Grow by the distance: a point in cell (i, j) is within `distance` of a point in cell
  // (i + di, j + dj) only if the cells' nearest corners are, i.e. (|di|-1)^2 + (|dj|-1)^2
  // cells^2 <= (distance / cell)^2.
  const long reach = static_cast<long>(std::ceil(distance / cell_)) + 1;
  const double limit = (distance / cell_) * (distance / cell_);
  std::vector<std::array<long, 2>> offsets;
  for (long dj = -reach; dj <= reach; ++dj)
    for (long di = -reach; di <= reach; ++di) {
      const double gi = std::max(0L, std::abs(di) - 1), gj = std::max(0L, std::abs(dj) - 1);
      if (gi * gi + gj * gj <= limit) offsets.push_back({di, dj});
    }
  near_.assign(hull.size(), 0);
  for (long j = 0; j < ny_; ++j)
    for (long i = 0; i < nx_; ++i) {
      if (!hull[j * nx_ + i]) continue;
      for (const auto& [di, dj] : offsets) {
        const long a = i + di, b = j + dj;
        if (a >= 0 && b >= 0 && a < nx_ && b < ny_) near_[b * nx_ + a] = 1;
      }
    }
}

}  // namespace periship::ship
