#pragma once
// Consistency of a case's keys with one another, across sections: checks that need the whole
// scene read (the ice against the water, the ship against the ice, the size of the model).
// Checks within one section live with its keys (case_keys.cpp, ship_keys.cpp);
// checks that need the points are made when the model is built (run/model_checks.cpp).
#include <string>

#include "scene/scene.hpp"

namespace periship::scene {

class Section;

// At most this many lattice points in a case, estimated from the shapes before any point
// is made. A point with its ~100 bonds costs about 2 kB, so 1e7 points is 20 GB, and the
// bond loop runs about 5e8 bond updates/s per core: 1e7 points is over 2 s a step. Far beyond
// it is usually a spacing in the wrong unit ("0.25 mm" for "0.25 m").
inline constexpr double kMaxPoints = 1e7;

// A recycled floe (field/floe_recycler.hpp) lands only this many mean floe sizes (sqrt of the
// mean floe area) or more ahead of the bow, on ice the bow has not pushed yet.
inline constexpr double kRecycleAheadFloes = 2.0;

// Where `key` of section s was written (its line, or the --set that gave it).
KeyOrigin origin_of(const Section& s, const std::string& key);

// Throws InputError naming file, line and key for the first inconsistency found.
void check_consistency(Section& root, const Scene& sc);

// Rough lattice point count of a body (volume / spacing^3; a rubble field's ice volume).
double estimated_points(const BodySpec& body);

}  // namespace periship::scene
