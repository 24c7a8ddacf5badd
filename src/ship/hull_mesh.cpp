#include "ship/hull_mesh.hpp"

#include <algorithm>
#include <limits>

namespace periship::ship {

Vec3 HullMesh::area_vector(std::size_t t) const {
  const auto& tri = triangles[t];
  const Vec3& a = vertices[tri[0]];
  return 0.5 * (vertices[tri[1]] - a).cross(vertices[tri[2]] - a);
}

double signed_volume(const HullMesh& mesh) {
  double six_v = 0.0;  // V = (1/6) sum a . (b x c) over the triangles (divergence theorem)
  for (const auto& t : mesh.triangles) six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_v / 6.0;
}

std::array<Vec3, 2> bounds(const HullMesh& mesh) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo(inf, inf, inf), hi(-inf, -inf, -inf);
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

double surface_area(const HullMesh& mesh) {
  double a = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) a += mesh.area_vector(t).norm();
  return a;
}

void scale_mesh(HullMesh& mesh, double factor) {
  for (Vec3& v : mesh.vertices) v *= factor;
}

void put_keel_at_zero(HullMesh& mesh) {
  const double z0 = bounds(mesh)[0].z();
  for (Vec3& v : mesh.vertices) v.z() -= z0;
}

double mean_edge_length(const HullMesh& mesh) {
  double sum = 0.0;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) sum += (mesh.vertices[t[e]] - mesh.vertices[t[(e + 1) % 3]]).norm();
  return mesh.triangles.empty() ? 0.0 : sum / (3.0 * static_cast<double>(mesh.triangles.size()));
}

}  // namespace periship::ship
