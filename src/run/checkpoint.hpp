#pragma once
// Checkpoints of Verlet and coupled runs (`periship run ... --resume`: nothing is lost).
// DIR/checkpoint.h5 holds everything the next step depends on, as each stage of the step saves
// its own state under its key (peri/stage.hpp: "ice.x", "bonds.stiffness", "ship.pose_rotation",
// "ledger.drag_work", ...), the run's own statistics, and where the history tables and
// snapshots of results.h5 stood. It is written to checkpoint.h5.tmp and renamed into place,
// after results.h5 has been flushed. A resumed run continues from it and reaches bitwise the
// final state of an uninterrupted run, for any thread count.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/results_file.hpp"
#include "io/state_archive.hpp"

namespace periship::run {

// Where the run stood: its step and how much of results.h5 belongs to it.
struct RunPosition {
  std::int64_t step = 0;
  std::vector<std::pair<std::string, std::int64_t>> history_rows;  // per table
  std::int64_t snapshots = 0;
};
// Saves the run's identity and where it stands at `step` in `out` (its `tables` and snapshots).
void save_position(io::StateWriter& w, const std::string& resolved_case, io::ResultsFile& out, std::int64_t step,
                   const std::vector<std::string>& tables);
// Throws InputError (key --resume) when the checkpoint belongs to another case.
RunPosition restore_position(const io::StateReader& r, const std::string& resolved_case, const std::filesystem::path& checkpoint);

// How a run is continued and checkpointed, passed to the run loops.
struct Continuation {
  std::filesystem::path checkpoint;       // DIR/checkpoint.h5
  std::string resolved_case;              // the run's identity (case.resolved.yaml)
  double interval = 0.0;                  // wall seconds between checkpoints, 0: none
  std::int64_t every = 0;                 // steps between checkpoints, 0: none
  std::int64_t abort_at_step = 0;         // PERISHIP_ABORT_AT_STEP (a testing aid), 0: none
  std::unique_ptr<io::StateReader> from;  // set when resuming from a checkpoint
  RunPosition at;                         // where that checkpoint stood
};

// PERISHIP_ABORT_AT_STEP as a step number (unset or empty: 0); anything but a whole number
// >= 1 throws InputError naming the variable.
std::int64_t abort_at_step_from_environment();

// What the run loops do at the end of each step, after everything the step writes: a
// checkpoint when one is due (every `every` steps or every `interval` seconds of wall time,
// whichever comes first; none after the last step, which the summary follows), then, if the
// step is cont.abort_at_step, SIGKILL on itself: tests kill a run at a known step this way.
class CheckpointClock {
 public:
  CheckpointClock(const Continuation& cont, std::int64_t last_step)
      : interval_(cont.interval), every_(cont.every), abort_at_(cont.abort_at_step), last_step_(last_step) {}
  template <class Save>
  void end_of_step(std::int64_t step, Save&& save) {
    if (due(step)) {
      save();
      last_ = std::chrono::steady_clock::now();
    }
    if (step == abort_at_) abort_run();
  }

 private:
  bool due(std::int64_t step) const {
    if (step >= last_step_) return false;
    if (every_ > 0 && step % every_ == 0) return true;
    return interval_ > 0.0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= interval_;
  }
  [[noreturn]] static void abort_run();
  double interval_;
  std::int64_t every_, abort_at_, last_step_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace periship::run
