#pragma once
// The one run loop of every explicit (time-stepping) run with ice: PD alone and ship with ice.
// It owns what every such run does the same way: the step count, the run guard, the history
// cadence, snapshots, checkpoints and resume, progress, the profile, and the summary figures
// every run has. What differs, the step itself and what a run records, saves and sums up, is a
// SteppedRun. Per step, in this order:
//   step(dt) -> after_step() -> [a history step: record(), guard, finished()] -> snapshot ->
//   checkpoint (after everything the step wrote) -> progress.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "run/checkpoint.hpp"
#include "run/model.hpp"
#include "run/run_case.hpp"
#include "run/snapshot.hpp"
#include "io/json.hpp"
#include "io/results_file.hpp"
#include "peri/stage.hpp"
#include "scene/scene.hpp"

namespace periship::run {

// A run's energy books as the run guard reads them (RunGuard::check_energy).
struct EnergyCheck {
  double growth = 0.0;   // total energy + fracture - initial - work put in, J
  double work = 0.0;     // magnitude of all work put in so far, J
  double initial = 0.0;  // total energy at the start, J
};

class SteppedRun {
 public:
  virtual ~SteppedRun() = default;
  // The history tables it appends to (their rows are cut back to a checkpoint's on resume).
  virtual std::vector<std::string> history_tables() const = 0;
  // A fresh run at t = 0: the first forces and the first history rows (not the snapshot).
  virtual void start() = 0;
  // Its state into and out of a checkpoint: its stages' keyed entries and its own figures.
  virtual void save(peri::StateOut& out) const = 0;
  virtual void restore(const peri::StateIn& in) = 0;
  virtual double time() const = 0;
  virtual void step(double dt) = 0;
  // Bookkeeping every step, after it (timed as output).
  virtual void after_step(double) {}
  // Whether the last step writes a history row even off the history cadence.
  virtual bool records_last_step() const { return false; }
  // A history row; returns the energy books for the guard.
  virtual EnergyCheck record() = 0;
  // Whether the run is over before its last step (read after a history row).
  virtual bool finished() const { return false; }
  // Whether output.snapshots applies (a run with no points has nothing to snapshot).
  virtual bool writes_snapshots() const { return true; }
  // The ship beside the ice now, for a snapshot (none: the run has no ship).
  virtual std::optional<ShipAtSnapshot> ship_at_snapshot() const { return std::nullopt; }
  virtual void set_profile(peri::StageProfile*) {}
  // Its step's stages (peri::Stages::describe), which --profile prints; empty: not a list.
  virtual std::string stage_list() const { return ""; }
  // Bond updates made so far, for the rate in summary.json.
  virtual double bond_updates(std::int64_t) const { return 0.0; }
  // Its own figures, after the loop's common ones; `steps` is the last step taken and `wall`
  // the wall time of the steps, s.
  virtual void summarise(io::Json& summary, std::int64_t steps, double wall) = 0;
};

// solver.max_steps, or enough steps of dt to reach solver.end_time.
std::int64_t step_count(const scene::Scene& sc, double dt);

// Runs `run` on model `m` from the start or from cont.from, writing results into `out` and
// the figures into `summary`. Throws NumericalInstability (run/run_guard.hpp) when the guard
// stops the run.
void run_steps(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, const RunOptions& o, Continuation& cont,
               SteppedRun& run);

// The figures every run of the ice model opens summary.json with (also ADR): case, sizes,
// steps, times, threads, the bond-update rate and the damage.
void summary_header(io::Json& s, const scene::Scene& sc, const Model& m, std::int64_t steps, double sim_time, double wall,
                    double bond_updates);

}  // namespace periship::run
