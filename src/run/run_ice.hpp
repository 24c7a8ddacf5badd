#pragma once
// `periship run` of a case with ice and no ship, integrated in time (velocity Verlet): the
// calibration tests, rubble fields on their own. Writes /history/loads (reactions of the
// boundary conditions, the analysis's columns, energies, damage) and the energy balance of
// the boundary work and the water drag.
#include <memory>

#include "run/run_loop.hpp"

namespace periship::run {

std::unique_ptr<SteppedRun> ice_run(const scene::Scene& sc, Model& m, io::ResultsFile& out);

// The ice's energies and momentum now ("ledger") and its memory, for every ice-only run (ADR too).
void ice_ledger_summary(io::Json& s, const Model& m);

}  // namespace periship::run
