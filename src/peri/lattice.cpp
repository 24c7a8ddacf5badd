#include "peri/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace periship::peri {
namespace {

// Number of lattice cells covering [lo, hi]: cells of side dx starting at lo. A tolerance of
// 1e-9 cells stops 0.07/0.005 = 13.999999 from losing a layer to round-off.
long cells_along(double lo, double hi, double dx) { return std::max(0L, static_cast<long>(std::floor((hi - lo) / dx + 1e-9))); }

void require_positive_spacing(double dx) {
  if (!(dx > 0.0) || !std::isfinite(dx)) throw std::invalid_argument("lattice spacing must be > 0");
}

// Adds a point of body_id at the centre of each lattice cell of spacing dx that tiles the
// bounding box and whose (x, y) `inside` accepts; returns the number added.
template <class Inside>
std::size_t fill_cells(Particles& p, const Vec3& lo, const Vec3& hi, double dx, std::int32_t body_id, Inside inside) {
  require_positive_spacing(dx);
  const std::size_t before = p.size();
  const long nx = cells_along(lo[0], hi[0], dx), ny = cells_along(lo[1], hi[1], dx), nz = cells_along(lo[2], hi[2], dx);
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const double x = lo[0] + (i + 0.5) * dx, y = lo[1] + (j + 0.5) * dx;
        if (inside(x, y)) p.add(x, y, lo[2] + (k + 0.5) * dx, dx, body_id);
      }
  return p.size() - before;
}

}  // namespace

std::size_t fill_box(Particles& p, const Box& box, double dx, std::int32_t body_id) {
  return fill_cells(p, box.min, box.max, dx, body_id, [](double, double) { return true; });
}

std::size_t fill_cylinder(Particles& p, const Cylinder& c, double dx, std::int32_t body_id) {
  const Vec3 lo{c.cx - c.radius, c.cy - c.radius, c.z_min};
  const Vec3 hi{c.cx + c.radius, c.cy + c.radius, c.z_max};
  return fill_cells(p, lo, hi, dx, body_id, [&](double x, double y) {
    const double rx = x - c.cx, ry = y - c.cy;
    return rx * rx + ry * ry <= c.radius * c.radius;
  });
}

bool polygon_contains(const std::vector<std::array<double, 2>>& v, double px, double py) {
  bool inside = false;
  const std::size_t n = v.size();
  for (std::size_t a = 0, b = n - 1; a < n; b = a++) {
    const double xa = v[a][0], ya = v[a][1], xb = v[b][0], yb = v[b][1];
    // On-edge test: collinear and within the segment's bounding box.
    const double cross = (xb - xa) * (py - ya) - (yb - ya) * (px - xa);
    const double scale = std::abs(xb - xa) + std::abs(yb - ya);
    if (std::abs(cross) <= 1e-12 * scale * scale && px >= std::min(xa, xb) - 1e-12 && px <= std::max(xa, xb) + 1e-12 &&
        py >= std::min(ya, yb) - 1e-12 && py <= std::max(ya, yb) + 1e-12)
      return true;
    if ((ya > py) != (yb > py) && px < xa + (py - ya) * (xb - xa) / (yb - ya)) inside = !inside;
  }
  return inside;
}

std::array<double, 4> polygon_bounds(const std::vector<std::array<double, 2>>& v) {
  std::array<double, 4> b{v[0][0], v[0][1], v[0][0], v[0][1]};
  for (const auto& p : v) b = {std::min(b[0], p[0]), std::min(b[1], p[1]), std::max(b[2], p[0]), std::max(b[3], p[1])};
  return b;
}

double polygon_area(const std::vector<std::array<double, 2>>& v) {
  double twice = 0.0;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) twice += v[j][0] * v[i][1] - v[i][0] * v[j][1];
  return 0.5 * std::abs(twice);
}

std::size_t fill_extruded_polygon(Particles& p, const ExtrudedPolygon& poly, double dx, std::int32_t body_id) {
  require_positive_spacing(dx);
  if (poly.vertices.size() < 3) throw std::invalid_argument("polygon needs at least 3 vertices");
  const auto [x0, y0, x1, y1] = polygon_bounds(poly.vertices);
  // Snap the bounding box to the global lattice (multiples of dx) so neighbouring polygons
  // filled separately share one lattice and never place two points in one cell.
  const Vec3 lo{std::floor(x0 / dx) * dx, std::floor(y0 / dx) * dx, poly.z_min};
  const Vec3 hi{std::ceil(x1 / dx) * dx, std::ceil(y1 / dx) * dx, poly.z_max};
  return fill_cells(p, lo, hi, dx, body_id, [&](double x, double y) { return polygon_contains(poly.vertices, x, y); });
}

}  // namespace periship::peri
