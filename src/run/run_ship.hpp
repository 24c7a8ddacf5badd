#pragma once
// `periship run` of a ship-only case (a `ship:` section and no ice bodies): the ship in open
// water, one Bullet step per time step, through the run loop (run/run_loop.hpp). Writes
// /history/ship and the ship's figures; it is not checkpointed (a run of seconds).
#include <memory>

#include "run/run_loop.hpp"

namespace periship::run {

// A case with a ship and no ice bodies.
bool is_ship_only(const scene::Scene& sc);

// The model of a ship-only case: no ice, the ship as derived, the ship's time step. Throws
// ship::MeshError for a hull the case's proportions break.
Model ship_only_model(const scene::Scene& sc);

// The time step of a ship-only run: solver.time_step, or 10 ms when that is 0 (automatic).
double ship_time_step(const scene::Scene& sc);

// The run of the ship on its own.
std::unique_ptr<SteppedRun> ship_run(const scene::Scene& sc, Model& m, io::ResultsFile& out);

}  // namespace periship::run
