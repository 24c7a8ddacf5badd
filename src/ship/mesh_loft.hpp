#pragma once
// Closed hull surface from stations (sections), shared by the parametric hulls.
#include <vector>

#include "ship/hull_mesh.hpp"

namespace periship::ship {

// One section as a half loop on the starboard side (y <= 0): from the keel on the centreline
// (y = 0) up the side to the deck edge and across the deck back to the centreline. The port
// half is its mirror. Points of the loop that coincide (y = 0 at a stem, for instance) are
// joined, so a station may shrink to a line or a point. All stations have the same number of
// points.
using HalfSection = std::vector<Vec3>;

// Joins consecutive stations with triangle strips (dropping the triangles that a shrunken
// station makes degenerate), closes an end station that still encloses an area with a fan
// from its centroid (a transom; the sections must then be convex), and orients the result
// outward.
HullMesh loft(const std::vector<HalfSection>& stations);

}  // namespace periship::ship
