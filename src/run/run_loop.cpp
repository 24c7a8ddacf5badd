#include "run/run_loop.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>

#include "run/progress.hpp"
#include "run/run_guard.hpp"
#include "peri/measures.hpp"

namespace periship::run {
namespace {

// The stages' view of the checkpoint file.
struct CheckpointOut final : peri::StateOut {
  explicit CheckpointOut(io::StateWriter& writer) : w(writer) {}
  void write(const std::string& n, std::span<const double> v) override { w.put(n, v); }
  void write(const std::string& n, std::span<const float> v) override { w.put(n, v); }
  void write(const std::string& n, std::span<const std::int64_t> v) override { w.put(n, v); }
  io::StateWriter& w;
};
struct CheckpointIn final : peri::StateIn {
  explicit CheckpointIn(const io::StateReader& reader) : r(reader) {}
  std::vector<double> read_doubles(const std::string& n, std::int64_t e) const override { return r.doubles(n, e); }
  std::vector<float> read_floats(const std::string& n, std::int64_t e) const override { return r.floats(n, e); }
  std::vector<std::int64_t> read_int64s(const std::string& n, std::int64_t e) const override { return r.int64s(n, e); }
  bool exists(const std::string& n) const override { return r.has(n); }
  const io::StateReader& r;
};

// CPU time of the whole process (every thread), s. Next to the wall time in summary.json: on a
// shared machine the wall time of a run grows with the other load, its CPU time much less, so
// the study's cost column can be compared across variants that ran at different moments.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// `periship run --profile`: the share of a step each stage took, on stderr and in summary.json
// ("profile": per stage, seconds and share of the run's wall time).
void report_profile(const peri::StageProfile& profile, std::int64_t steps, double wall, io::Json& summary) {
  io::Json j = io::Json::object();
  double timed = 0.0;
  for (const auto& [stage, seconds] : profile.totals()) timed += seconds;
  std::cerr << "periship: profile over " << steps << " steps, " << wall << " s wall:\n";
  char line[160];
  std::snprintf(line, sizeof line, "  %-22s %10s %8s %14s\n", "stage", "total (s)", "share", "per step (ms)");
  std::cerr << line;
  auto row = [&](const std::string& stage, double seconds) {
    std::snprintf(line, sizeof line, "  %-22s %10.3f %7.1f%% %14.4f\n", stage.c_str(), seconds,
                  wall > 0 ? 100.0 * seconds / wall : 0.0, steps > 0 ? 1e3 * seconds / static_cast<double>(steps) : 0.0);
    std::cerr << line;
    j[stage] = {{"seconds", seconds}, {"share", wall > 0 ? seconds / wall : 0.0}};
  };
  for (const auto& [stage, seconds] : profile.totals()) row(stage, seconds);
  row("untimed", wall - timed);  // the progress line, loop bookkeeping
  summary["profile"] = j;
}

}  // namespace

std::int64_t step_count(const scene::Scene& sc, double dt) {
  return sc.solver.max_steps > 0 ? sc.solver.max_steps : static_cast<std::int64_t>(std::ceil(sc.solver.end_time / dt - 1e-9));
}

void summary_header(io::Json& s, const scene::Scene& sc, const Model& m, std::int64_t steps, double sim_time, double wall,
                    double bond_updates) {
  s["case"] = sc.name;
  s["points"] = m.solid.points.size();
  s["bonds"] = m.solid.bonds.size() / 2;
  s["directed_bonds"] = m.solid.bonds.size();
  s["steps"] = steps;
  s["sim_time_s"] = sim_time;
  s["time_step_s"] = m.time_step;
  s["wall_time_s"] = wall;
  s["threads"] = omp_get_max_threads();
  s["bond_updates_per_s"] = wall > 0 ? bond_updates / wall : 0.0;
  s["damage_fraction"] = peri::broken_bond_fraction(m.solid.bonds, m.solid.initial_bonds);
}

void run_steps(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, const RunOptions& o, Continuation& cont,
               SteppedRun& run) {
  const double dt = m.time_step;
  const std::int64_t steps = step_count(sc, dt);
  const std::int64_t snapshots = run.writes_snapshots() ? sc.output.snapshots : 0;
  peri::StageProfile profile;
  RunGuard guard(sc);
  std::int64_t step = 0;
  const auto snapshot = [&](double t) {
    const std::optional<ShipAtSnapshot> ship = run.ship_at_snapshot();
    write_snapshot(out, m.solid, ship ? &*ship : nullptr, t, step);
  };
  auto save_checkpoint = [&] {
    out.flush();  // results.h5 must hold at least what the checkpoint says it does
    io::StateWriter w(cont.checkpoint);
    save_position(w, cont.resolved_case, out, step, run.history_tables());
    CheckpointOut keyed(w);
    run.save(keyed);
    w.put("guard_max_speed", guard.max_speed_seen());
    w.commit();
  };
  if (cont.from) {
    run.restore(CheckpointIn(*cont.from));
    out.truncate(cont.at.history_rows, cont.at.snapshots);
    step = cont.at.step;
  } else {
    run.start();
    if (snapshots > 0) snapshot(0.0);
  }
  // The last good state to fall back on (after a resume without the hull's contacts: the
  // checkpoint does not hold them, and the next step's pass finds them again).
  guard.check(m.solid, run.ship_at_snapshot(), run.time(), step, out);
  if (cont.from)  // after that check, which the uninterrupted run may not have made:
    guard.restore_max_speed(cont.from->scalar("guard_max_speed"));
  Progress progress(o.progress);
  if (o.profile) {
    run.set_profile(&profile);  // the steps only, not the start-up
    if (const std::string list = run.stage_list(); !list.empty()) std::cerr << "periship: the stages of a step:\n" << list;
  }
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  CheckpointClock clock(cont, steps);
  while (step < steps) {
    run.step(dt);
    ++step;
    peri::ScopedStage timed(o.profile ? &profile : nullptr, "guard and output");
    run.after_step(dt);
    if (step % sc.output.history_every == 0 || (step == steps && run.records_last_step())) {
      const EnergyCheck e = run.record();
      guard.check_energy(e.growth, e.work, e.initial, m.solid, run.time(), step, out);
      guard.check(m.solid, run.ship_at_snapshot(), run.time(), step, out);
      if (run.finished()) break;
    }
    if (interior_snapshot_at(step, steps, snapshots)) snapshot(run.time());
    // After everything this step writes: the checkpoint's position in results.h5 is then
    // exactly the end of this step.
    clock.end_of_step(step, save_checkpoint);
    progress.update(static_cast<long>(step), static_cast<long>(steps), run.time());
  }
  progress.done();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = process_cpu_seconds() - cpu_start;
  if (snapshots > 0) snapshot(run.time());
  summary_header(summary, sc, m, step, run.time(), wall, run.bond_updates(step));
  summary["cpu_time_s"] = cpu;  // of the steps, every thread (process_cpu_seconds)
  summary["max_point_speed_m_per_s"] = guard.max_speed_seen();
  run.summarise(summary, step, wall);
  if (o.profile) report_profile(profile, step - (cont.from ? cont.at.step : 0), wall, summary);
}

}  // namespace periship::run
