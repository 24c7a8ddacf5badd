#pragma once
// `periship run` of a ship-only case (a `ship:` section and no ice bodies): the ship in open
// water, one Bullet step per time step. Writes summary.json, results.h5 (/history/ship) and
// case.resolved.yaml into the output folder.
#include "app/run_case.hpp"
#include "scene/scene.hpp"

namespace periship::app {

// A case with a ship and no ice bodies.
bool is_ship_only(const scene::Scene& sc);

// The scene is read and the output folder checked (prepare_output_dir) by the caller.
// Returns the exit code: 0 done, 1 run failure (messages on stderr).
int run_ship(const scene::Scene& sc, const RunOptions& options);

}  // namespace periship::app
