#include "run/run_loop.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "run/cpu_clock.hpp"
#include "run/profile_report.hpp"
#include "run/progress.hpp"
#include "run/run_guard.hpp"
#include "run/snapshot.hpp"
#include "peri/measures.hpp"

namespace periship::run {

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
    save_position(w, cont.resolved_case, position_of(out, step, run.history_tables()));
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
  summary["cpu_time_s"] = cpu;  // of the steps, every thread (cpu_clock.hpp)
  summary["max_point_speed_m_per_s"] = guard.max_speed_seen();
  run.summarise(summary, step, wall);
  if (o.profile) report_profile(profile, step - (cont.from ? cont.at.step : 0), wall, summary);
}

}  // namespace periship::run
