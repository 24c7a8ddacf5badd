#pragma once
// `periship run` of a case with ice bodies and a ship: the coupled ship-ice simulation
// (coupling/ship_ice_coupling.hpp). Writes summary.json (ice load peak and mean, load events,
// the conservation ledger), results.h5 (/history/ice_load every step, /history/coupled,
// snapshots) and case.resolved.yaml.
#include <memory>

#include "coupling/hull_contact.hpp"
#include "run/run_loop.hpp"

namespace periship::run {

// The case has ice bodies and a ship.
bool is_coupled(const scene::Scene& sc);

// The ship-ice contact of the case for the hull in the ship's body frame.
coupling::HullContact hull_contact_for(const scene::Scene& sc, const Model& m, const ship::HullMesh& body_mesh);

// The coupled stable step (bonds, ice-ice contact, hull contact) into m.stable_time_step and
// m.time_step; call before writing the resolved case.
void set_coupled_time_step(const scene::Scene& sc, Model& m);

// The run of the coupled case on the built ice model (after set_coupled_time_step).
std::unique_ptr<SteppedRun> coupled_run(const scene::Scene& sc, Model& m, io::ResultsFile& out);

}  // namespace periship::run
