#pragma once
// `periship run` of a case with ice bodies and a ship: the coupled ship-ice simulation
// (coupling/ship_ice_coupling.hpp). Writes summary.json (ice load peak and mean, load events,
// the conservation ledger), results.h5 (/history/ice_load every step, /history/coupled,
// snapshots) and case.resolved.yaml.
#include "run/checkpoint.hpp"
#include "run/model.hpp"
#include "coupling/hull_contact.hpp"
#include "run/run_case.hpp"
#include "io/json.hpp"
#include "io/results_file.hpp"

namespace periship::run {

// The case has ice bodies and a ship.
bool is_coupled(const scene::Scene& sc);

// The ship-ice contact of the case for the hull in the ship's body frame.
coupling::HullContact hull_contact_for(const scene::Scene& sc, const Model& m, const ship::HullMesh& body_mesh);

// The coupled stable step (bonds, ice-ice contact, hull contact) into m.stable_time_step and
// m.time_step; call before writing the resolved case.
void set_coupled_time_step(const scene::Scene& sc, Model& m);

// Runs the coupled case on the built ice model (after set_coupled_time_step); fills `summary`.
// Throws on a run failure.
// Continues from cont.from when it is set and writes checkpoints when cont asks for them
// (CheckpointClock, run/checkpoint.hpp).
void run_coupled(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, const RunOptions& options,
                 Continuation& cont);

}  // namespace periship::run
