#pragma once
// A closed triangle mesh of a hull. Hull frame: x forward, y to port, z up, keel at z = 0,
// midship (half the length between perpendiculars) at x = 0, centreline at y = 0.
// Triangles are counter-clockwise seen from outside (outward normals by the right-hand rule).
#include <array>
#include <vector>

#include <Eigen/Dense>  // Core + cross products (Geometry) + determinants (LU)

namespace periship::ship {

using Vec3 = Eigen::Vector3d;

struct HullMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  // Optional, one per triangle: the line of the source file it came from (0: none), so that
  // validation errors can say where a bad triangle is.
  std::vector<int> source_lines;

  // Outward area vector of triangle t: half the cross product of its edges.
  Vec3 area_vector(std::size_t t) const;
};

// Signed enclosed volume (sum of tetrahedra from the origin): positive when normals point out.
double signed_volume(const HullMesh& mesh);
// Axis-aligned bounds of the vertices.
std::array<Vec3, 2> bounds(const HullMesh& mesh);
// Total surface area.
double surface_area(const HullMesh& mesh);
// Every vertex multiplied by `factor` (about the origin).
void scale_mesh(HullMesh& mesh, double factor);
// Moves the mesh so its lowest point lies at z = 0 (the keel on the hull frame's base line).
void put_keel_at_zero(HullMesh& mesh);
// Mean edge length, for reports.
double mean_edge_length(const HullMesh& mesh);

}  // namespace periship::ship
