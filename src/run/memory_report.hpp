#pragma once
// summary.json "memory": bytes per point of the simulation state (points, bonds, contact
// list) and of the whole process at its peak (the target: at most 1 KB per point with bonds).
#include "run/model.hpp"
#include "io/json.hpp"

namespace periship::run {

void memory_summary(io::Json& summary, const Model& m);

}  // namespace periship::run
