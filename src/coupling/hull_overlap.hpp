#pragma once
// Ice points a hull overlaps where it starts: inside the closed hull, or closer to its surface
// than the contact radius. A run that starts with the bow in the field would otherwise release
// each such point's contact energy at once (1/2 c_sh V^2 r_sh at full overlap: hundreds of m/s
// for a 0.25 m point), an explosion; build_model removes them instead, as ice the bow has
// already cut its way through (the bow starting inside the field).
#include <vector>

#include "peri/particles.hpp"
#include "ship/hull_mesh.hpp"
#include "ship/hydrostatics.hpp"

namespace periship::coupling {

// hull: closed, outward-oriented mesh in its own frame; pose: that frame -> world. One flag
// per point. Brute force over the triangles, but only for points inside the hull's bounding
// box grown by the clearance.
std::vector<bool> points_overlapping_hull(const peri::Particles& p, const ship::HullMesh& hull, const ship::Pose& pose,
                                          double clearance);

}  // namespace periship::coupling
