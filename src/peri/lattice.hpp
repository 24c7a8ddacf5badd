#pragma once
// Cubic-lattice fill of simple shapes. A point sits at the centre of each lattice cell whose
// centre lies inside the shape, so a box of side n*dx holds exactly n points along that side.
#include <array>
#include <cstdint>
#include <vector>

#include "peri/particles.hpp"

namespace periship::peri {

using Vec3 = std::array<double, 3>;

struct Box {
  Vec3 min, max;
};
// Cylinder with its axis along z from z_min to z_max.
struct Cylinder {
  double cx, cy, radius, z_min, z_max;
};
// A simple polygon (x, y vertices, either orientation) extruded along z.
struct ExtrudedPolygon {
  std::vector<std::array<double, 2>> vertices;
  double z_min, z_max;
};

// Each returns the number of points added, all tagged with body_id.
std::size_t fill_box(Particles& p, const Box& box, double dx, std::int32_t body_id);
std::size_t fill_cylinder(Particles& p, const Cylinder& c, double dx, std::int32_t body_id);
std::size_t fill_extruded_polygon(Particles& p, const ExtrudedPolygon& poly, double dx, std::int32_t body_id);

// Even-odd rule; points on an edge count as inside for a consistent fill of shared edges.
bool polygon_contains(const std::vector<std::array<double, 2>>& vertices, double px, double py);
// The vertices' bounding rectangle {x_min, y_min, x_max, y_max}; at least one vertex.
std::array<double, 4> polygon_bounds(const std::vector<std::array<double, 2>>& vertices);
// The enclosed area, either orientation (shoelace formula).
double polygon_area(const std::vector<std::array<double, 2>>& vertices);

}  // namespace periship::peri
