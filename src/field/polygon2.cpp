#include "field/polygon2.hpp"

#include <cstddef>

namespace periship::field {

double signed_area(const Polygon2& poly) {
  double twice = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = poly[i];
    const Point2& b = poly[(i + 1) % n];
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * twice;
}

Point2 centroid(const Polygon2& poly) {
  const std::size_t n = poly.size();
  if (n == 0) return {0.0, 0.0};
  // Relative to the first vertex, so far-from-origin polygons keep their digits.
  const Point2 o = poly[0];
  double a2 = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = poly[i][0] - o[0], ay = poly[i][1] - o[1];
    const double bx = poly[(i + 1) % n][0] - o[0], by = poly[(i + 1) % n][1] - o[1];
    const double cross = ax * by - bx * ay;
    a2 += cross;
    cx += (ax + bx) * cross;
    cy += (ay + by) * cross;
  }
  if (a2 == 0.0) {
    Point2 mean{0.0, 0.0};
    for (const auto& p : poly) {
      mean[0] += p[0] / n;
      mean[1] += p[1] / n;
    }
    return mean;
  }
  return {o[0] + cx / (3.0 * a2), o[1] + cy / (3.0 * a2)};
}

Polygon2 clip_half_plane(const Polygon2& poly, const Point2& origin, const Point2& normal) {
  Polygon2 out;
  const std::size_t n = poly.size();
  auto side = [&](const Point2& p) { return (p[0] - origin[0]) * normal[0] + (p[1] - origin[1]) * normal[1]; };
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = poly[i];
    const Point2& b = poly[(i + 1) % n];
    const double sa = side(a), sb = side(b);
    if (sa <= 0.0) out.push_back(a);
    if ((sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0)) {
      const double t = sa / (sa - sb);
      out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
  }
  return out;
}

Polygon2 rectangle_polygon(const Rect2& r) {
  return {{r.x_min, r.y_min}, {r.x_max, r.y_min}, {r.x_max, r.y_max}, {r.x_min, r.y_max}};
}

Polygon2 scaled_about(const Polygon2& poly, const Point2& centre, double factor) {
  Polygon2 out;
  out.reserve(poly.size());
  for (const auto& p : poly) out.push_back({centre[0] + factor * (p[0] - centre[0]), centre[1] + factor * (p[1] - centre[1])});
  return out;
}

}  // namespace periship::field
