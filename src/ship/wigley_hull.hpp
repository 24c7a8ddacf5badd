#pragma once
// The Wigley hull, y = (B/2)(1 - (2x/L)^2)(1 - (zeta/T)^2) below the waterline (zeta = z - T,
// keel at z = 0), wall-sided above it up to the deck at z = depth. Its hydrostatics are known
// in closed form (V = 4/9 L B T, KB = 5/8 T, A_wp = 2/3 L B), which makes it the check case.
#include "ship/hull_mesh.hpp"

namespace periship::ship {

struct WigleyParams {
  double length = 1.0;
  double breadth = 0.1;
  double draft = 0.0625;        // the T of the formula
  double depth = 0.09375;       // deck height above the keel, > draft
  double triangle_size = 0.01;  // target edge length
};

HullMesh wigley_hull(const WigleyParams& p);

// Closed forms at a level draft d (waterline at z = d, 0 < d <= T).
double wigley_volume(const WigleyParams& p, double d);
double wigley_kb(const WigleyParams& p, double d);

}  // namespace periship::ship
