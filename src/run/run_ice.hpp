#pragma once
// `periship run` of a case with ice and no ship, integrated in time (velocity Verlet): the
// calibration tests, rubble fields on their own. Writes /history/loads (reactions of the
// boundary conditions, the analysis's columns, energies, damage) and the energy balance of
// the boundary work and the water drag.
#include "run/checkpoint.hpp"
#include "run/model.hpp"
#include "run/run_case.hpp"
#include "io/json.hpp"
#include "io/results_file.hpp"

namespace periship::run {

void run_ice(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, const RunOptions& options,
             Continuation& cont);

// The ice's energies and momentum now ("ledger") and its memory, for every ice-only run (ADR too).
void ice_ledger_summary(io::Json& s, const Model& m);

}  // namespace periship::run
