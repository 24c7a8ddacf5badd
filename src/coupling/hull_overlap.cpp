#include "coupling/hull_overlap.hpp"

#include <cmath>

#include "coupling/hull_search.hpp"

namespace periship::coupling {
using ship::Vec3;

namespace {

// Parity of the crossings of the ray from q along +z with the mesh: odd = inside. The ray is
// nudged off the lattice by an irrational fraction of the box so it meets no edge exactly.
bool inside_by_ray(const Vec3& q, const ship::HullMesh& m) {
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    // Barycentric coordinates of (q.x, q.y) in the triangle's projection on the xy plane.
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (det == 0.0) continue;  // vertical triangle: the ray runs along it
    const double u = ((q.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (q.y() - a.y())) / det;
    const double v = ((b.x() - a.x()) * (q.y() - a.y()) - (q.x() - a.x()) * (b.y() - a.y())) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
    const double z = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
    if (z > q.z()) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace

std::vector<bool> points_overlapping_hull(const peri::Particles& p, const ship::HullMesh& hull, const ship::Pose& pose,
                                          double clearance) {
  auto [lo, hi] = ship::bounds(hull);
  lo.array() -= clearance;
  hi.array() += clearance;
  const Vec3 nudge = 1e-7 * std::sqrt(2.0) * (hi - lo);
  const Eigen::Matrix3d to_hull = pose.rotation.transpose();
  std::vector<bool> out(p.size(), false);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 q = to_hull * (Vec3(p.x[i], p.y[i], p.z[i]) - pose.translation);
    if ((q.array() < lo.array()).any() || (q.array() > hi.array()).any()) continue;
    double nearest2 = INFINITY;
    for (const auto& t : hull.triangles)
      nearest2 = std::min(
          nearest2,
          (q - closest_point_on_triangle(q, hull.vertices[t[0]], hull.vertices[t[1]], hull.vertices[t[2]])).squaredNorm());
    out[i] = nearest2 < clearance * clearance || inside_by_ray(q + Vec3(nudge.x(), nudge.y(), 0.0), hull);
  }
  return out;
}

}  // namespace periship::coupling
