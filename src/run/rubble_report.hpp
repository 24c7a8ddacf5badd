#pragma once
// The realised rubble fields in summary.json: concentration, mean area and the floe-area
// distribution, measured from the points, beside their targets.
#include "run/model.hpp"
#include "io/json.hpp"

namespace periship::run {

// summary["rubble"]: one object per rubble body (nothing when the case has none).
void write_rubble_summary(io::Json& summary, const scene::Scene& sc, const Model& m);

}  // namespace periship::run
