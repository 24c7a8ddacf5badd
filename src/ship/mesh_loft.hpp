#pragma once
// Closed hull surface from stations (sections), shared by the parametric hulls.
#include <algorithm>
#include <cmath>
#include <vector>

#include "ship/hull_mesh.hpp"

namespace periship::ship {

// One section as a half loop on the starboard side (y <= 0): from the keel on the centreline
// (y = 0) up the side to the deck edge and across the deck back to the centreline. The port
// half is its mirror. Points of the loop that coincide (y = 0 at a stem, for instance) are
// joined, so a station may shrink to a line or a point. All stations have as many points.
using HalfSection = std::vector<Vec3>;

// Intervals of about `size` over `length`, at least `at_least`.
inline int divisions(double length, double size, int at_least) {
  return std::max(at_least, static_cast<int>(std::ceil(length / size - 1e-9)));
}

// Continues a half section from its deck edge across the deck (z = depth) to the centreline in
// nd steps.
inline void add_deck(HalfSection& s, double depth, int nd) {
  const Vec3 edge = s.back();
  for (int k = 1; k <= nd; ++k) s.emplace_back(edge.x(), k == nd ? 0.0 : edge.y() * (1.0 - static_cast<double>(k) / nd), depth);
}

// Joins consecutive stations with triangle strips (dropping the triangles that a shrunken
// station makes degenerate), closes an end station that still encloses an area with a fan
// from its centroid (a transom; the sections must then be convex), and orients the result
// outward.
HullMesh loft(const std::vector<HalfSection>& stations);

}  // namespace periship::ship
