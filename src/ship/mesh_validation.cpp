#include "ship/mesh_validation.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "ship/mesh_limits.hpp"

namespace periship::ship {
namespace {

std::string where(const HullMesh& m, const std::string& source, std::size_t t) {
  std::string s = source;
  if (t < m.source_lines.size() && m.source_lines[t] > 0) s += ":" + std::to_string(m.source_lines[t]);
  return s + ": triangle " + std::to_string(t);
}

std::string point(const Vec3& v) {
  std::ostringstream o;
  o << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return o.str();
}

}  // namespace

void validate_mesh(const HullMesh& m, const std::string& source) {
  if (m.triangles.empty()) throw MeshError(source + ": the mesh holds no triangle (an empty file?)");
  if (m.triangles.size() < 4)
    throw MeshError(source + ": a closed hull needs at least 4 triangles, found " + std::to_string(m.triangles.size()));
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    if (!m.vertices[i].allFinite())
      throw MeshError(source + ": vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
    // Finite but huge (a float32 overflow reads as 3e38): the volume would overflow to inf
    // and pass the outward test below.
    if (m.vertices[i].cwiseAbs().maxCoeff() > kMaxHullCoordinate)
      throw MeshError(source + ": vertex " + std::to_string(i) + " at " + point(m.vertices[i]) +
                      " has a coordinate beyond 1e9 in magnitude; "
                      "a hull's coordinates must stay within +-1e9 (in the file's units)");
  }
  const auto box = bounds(m);
  const double size = (box[1] - box[0]).norm();
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    for (const int v : tri)
      if (v < 0 || static_cast<std::size_t>(v) >= m.vertices.size())
        throw MeshError(where(m, source, t) + " refers to vertex " + std::to_string(v) + ", which does not exist (" +
                        std::to_string(m.vertices.size()) + " vertices)");
    // Degenerate: repeated vertex, or area below (1e-12 x the mesh size)^2 relative to its edges.
    const double a = m.area_vector(t).norm();
    double longest = 0.0;
    for (int e = 0; e < 3; ++e) longest = std::max(longest, (m.vertices[tri[e]] - m.vertices[tri[(e + 1) % 3]]).norm());
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || !(a > 1e-12 * size * std::max(longest, 1e-300)))
      throw MeshError(where(m, source, t) + " is degenerate (zero area) at " + point(m.vertices[tri[0]]));
  }
  // Directed edge -> triangle. A closed, consistently oriented surface has every directed edge
  // exactly once, and its reverse exactly once.
  std::map<std::pair<int, int>, std::size_t> directed;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const std::pair<int, int> key{m.triangles[t][e], m.triangles[t][(e + 1) % 3]};
      const auto [it, fresh] = directed.emplace(key, t);
      if (!fresh) {
        const bool three = directed.count({key.second, key.first}) > 0;
        throw MeshError(where(m, source, t) + ": its edge " + point(m.vertices[key.first]) + " - " +
                        point(m.vertices[key.second]) +
                        (three ? " is shared by more than two triangles (not a closed surface)"
                               : " runs the same way as in triangle " + std::to_string(it->second) +
                                     ": the normals are not consistently oriented"));
      }
    }
  for (const auto& [edge, t] : directed)
    if (!directed.count({edge.second, edge.first}))
      throw MeshError(where(m, source, t) + ": its edge " + point(m.vertices[edge.first]) + " - " +
                      point(m.vertices[edge.second]) + " belongs to no other triangle: the surface is not closed (a hole)");
  const double v = signed_volume(m);
  if (!(v > 0.0))
    throw MeshError(source + ": the normals point inwards (enclosed volume " + std::to_string(v) +
                    " < 0); reverse the vertex order of every triangle");
}

}  // namespace periship::ship
