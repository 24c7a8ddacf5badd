#include "app/run_case.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "app/analysis.hpp"
#include "app/checkpoint.hpp"
#include "app/memory_report.hpp"
#include "app/model.hpp"
#include "app/profile_report.hpp"
#include "app/progress.hpp"
#include "app/resolved_case.hpp"
#include "app/rubble_report.hpp"
#include "app/run_coupled.hpp"
#include "app/run_guard.hpp"
#include "app/snapshot.hpp"
#include "app/run_ship.hpp"
#include "io/json_writer.hpp"
#include "io/results_file.hpp"
#include "peri/adr.hpp"
#include "peri/measures.hpp"
#include "peri/verlet.hpp"
#include "scene/input_error.hpp"
#include "ship/mesh_validation.hpp"

namespace periship::app {
namespace fs = std::filesystem;

void prepare_output_dir(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw scene::InputError("--out", 0, "--out", "'" + dir.string() + "' exists and is not a folder");
  if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec) && !overwrite)
    throw scene::InputError("--out", 0, "--out",
                            "'" + dir.string() + "' is not empty; choose a new folder or pass --overwrite");
}

namespace {

struct Timer {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
};

std::vector<std::string> history_columns(const Model& m, const LoadAnalysis& analysis) {
  std::vector<std::string> cols{"time_s"};
  for (const auto& bc : m.conditions)
    if (bc.kind != peri::ConditionKind::BodyForce)
      for (const char* c : {".reaction_x_N", ".reaction_y_N", ".reaction_z_N"}) cols.push_back(bc.region + c);
  for (const auto& c : analysis.columns()) cols.push_back(c);
  cols.push_back("kinetic_J");
  cols.push_back("elastic_J");
  if (m.water) cols.push_back("water_potential_J");
  if (m.ice_contact) cols.push_back("contact_J");
  cols.push_back("broken_bond_fraction");
  return cols;
}

void common_summary(io::Json& s, const scene::Scene& sc, const Model& m, std::int64_t steps, double sim_time,
                    double wall, double bond_updates) {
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
  io::Json ledger = io::Json::object();
  ledger["kinetic_J"] = peri::kinetic_energy(m.solid.points, m.solid.material.density);
  ledger["elastic_J"] = peri::elastic_energy(m.solid.points, m.solid.bonds, m.solid.material.law);
  if (m.water) ledger["water_potential_J"] = m.water->potential_energy(m.solid.points);
  if (m.ice_contact) {
    ledger["contact_J"] = m.ice_contact->potential_energy(m.solid.points);
    s["ice_contact_pairs"] = m.ice_contact->pairs_in_contact(m.solid.points);
    s["ice_contact_list_builds"] = m.ice_contact->rebuilds();
  }
  const auto p = peri::momentum(m.solid.points, m.solid.material.density);
  io::Json mom = io::Json::array();
  for (const double c : p) mom.push_back(c);
  ledger["momentum_kg_m_per_s"] = mom;
  s["ledger"] = ledger;
  memory_summary(s, m);
}

void run_verlet(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, const RunOptions& o,
                Continuation& cont) {
  const bool progress_on = o.progress;
  peri::StageProfile profile;
  LoadAnalysis analysis(sc, m);
  out.define_history("loads", history_columns(m, analysis));
  peri::VerletIntegrator verlet(m.solid, m.conditions);
  // The force stages after the bond forces; those the scene does not call for are not added.
  if (m.ice_contact)
    verlet.add_force_stage([&m](peri::Particles& p, double) { m.ice_contact->add_forces(p, m.solid.bonds); },
                           "ice-ice contact");
  if (m.water && m.water->any())
    verlet.add_force_stage([&m](peri::Particles& p, double) { m.water->add_forces(p, m.solid.bonds); }, "water");
  const double dt = m.time_step;
  const std::int64_t steps = sc.solver.max_steps > 0 ? sc.solver.max_steps
                                                     : static_cast<std::int64_t>(std::ceil(sc.solver.end_time / dt - 1e-9));
  Progress progress(progress_on);
  Timer timer;
  std::int64_t step = 0;
  // The energy balance the run guard checks: work of the boundary conditions and the water
  // drag by the trapezoid rule over every step, against the total energy at history steps.
  struct Balance {
    double work = 0.0, work_magnitude = 0.0, initial = 0.0, last_power = 0.0, last_constrained_kinetic = 0.0;
  } balance;
  auto constrained_kinetic = [&] { return peri::constrained_kinetic_energy(m.solid.points, m.conditions, m.solid.material.density); };
  auto power_now = [&] {
    return peri::boundary_power(m.solid.points, m.conditions, verlet.reactions(), verlet.time()) +
           (m.water ? m.water->last_drag_power() : 0.0);
  };
  auto total_energy = [&](double kinetic, double elastic) {
    return kinetic + elastic + (m.water ? m.water->potential_energy(m.solid.points) : 0.0) +
           (m.ice_contact ? m.ice_contact->potential_energy(m.solid.points) : 0.0) + peri::released_energy(m.solid.bonds);
  };
  double last_growth = 0.0;
  auto record = [&] {
    std::vector<double> row{verlet.time()};
    for (std::size_t c = 0; c < m.conditions.size(); ++c)
      if (m.conditions[c].kind != peri::ConditionKind::BodyForce)
        for (int d = 0; d < 3; ++d) row.push_back(verlet.reactions()[c][d]);
    const LoadAnalysis::Measures now{verlet.time(), peri::kinetic_energy(m.solid.points, m.solid.material.density),
                                     peri::elastic_energy(m.solid.points, m.solid.bonds, m.solid.material.law),
                                     peri::broken_bond_fraction(m.solid.bonds, m.solid.initial_bonds)};
    for (const double v : analysis.sample(m, verlet.reactions(), now)) row.push_back(v);
    row.push_back(now.kinetic);
    row.push_back(now.elastic);
    if (m.water) row.push_back(m.water->potential_energy(m.solid.points));
    if (m.ice_contact) row.push_back(m.ice_contact->potential_energy(m.solid.points));
    row.push_back(now.broken_fraction);
    out.append_history("loads", row);
    last_growth = total_energy(now.kinetic, now.elastic) - balance.initial - balance.work;
  };
  RunGuard guard(sc);
  auto save_checkpoint = [&] {
    out.flush();  // results.h5 must hold at least what the checkpoint says it does
    io::StateWriter w(cont.checkpoint);
    save_position(w, cont.resolved_case, position_of(out, step, {"loads"}));
    save_model(w, m);
    w.put("time", verlet.time());
    const std::vector<double> b{balance.work, balance.work_magnitude, balance.initial, balance.last_power,
                                balance.last_constrained_kinetic, last_growth};
    w.put("energy_balance", std::span<const double>(b));
    const auto a = analysis.state();
    w.put("load_analysis", std::span<const double>(a));
    w.put("guard_max_speed", guard.max_speed_seen());
    w.commit();
  };
  if (cont.from) {
    const io::StateReader& r = *cont.from;
    restore_model(r, m);
    verlet.resume_at(r.scalar("time"));
    const auto b = r.doubles("energy_balance", 6);
    balance = {b[0], b[1], b[2], b[3], b[4]};
    last_growth = b[5];
    analysis.restore(r.doubles("load_analysis"));
    out.truncate(cont.at.history_rows, cont.at.snapshots);
    step = cont.at.step;
  } else {
    verlet.start(0.0);
    balance.initial = total_energy(peri::kinetic_energy(m.solid.points, m.solid.material.density),
                                   peri::elastic_energy(m.solid.points, m.solid.bonds, m.solid.material.law));
    balance.last_power = power_now();
    balance.last_constrained_kinetic = constrained_kinetic();
    record();
    if (sc.output.snapshots > 0) write_snapshot(out, m.solid, 0.0, 0);
  }
  guard.check(m.solid, verlet.time(), step, out);  // the last good state to fall back on
  if (cont.from)  // after that check, which the uninterrupted run may not have made:
    guard.restore_max_speed(cont.from->scalar("guard_max_speed"));
  CheckpointClock clock(cont, steps);
  if (o.profile) verlet.set_profile(&profile);  // the steps only, not the start-up
  while (step < steps) {
    verlet.step(dt);
    ++step;
    peri::ScopedStage timed(o.profile ? &profile : nullptr, "guard and output");
    const double power = power_now();
    const double kinetic = constrained_kinetic();
    const double dw = 0.5 * dt * (balance.last_power + power) + (kinetic - balance.last_constrained_kinetic);
    balance.last_constrained_kinetic = kinetic;
    balance.work += dw;
    balance.work_magnitude += std::abs(dw);
    balance.last_power = power;
    if (step % sc.output.history_every == 0) {
      record();
      guard.check_energy(last_growth, balance.work_magnitude, balance.initial, m.solid, verlet.time(), step, out);
      guard.check(m.solid, verlet.time(), step, out);
      if (analysis.finished(sc.solver.stop_after_drop)) break;
    }
    if (interior_snapshot_at(step, steps, sc.output.snapshots)) write_snapshot(out, m.solid, verlet.time(), step);
    // After everything this step writes: the checkpoint's position in results.h5 is then
    // exactly the end of this step.
    clock.end_of_step(step, save_checkpoint);
    progress.update(static_cast<long>(step), static_cast<long>(steps), verlet.time());
  }
  progress.done();
  const double wall = timer.seconds();
  if (sc.output.snapshots > 0) write_snapshot(out, m.solid, verlet.time(), step);
  common_summary(summary, sc, m, step, verlet.time(), wall, static_cast<double>(m.solid.bonds.size()) * static_cast<double>(step));
  summary["max_point_speed_m_per_s"] = guard.max_speed_seen();
  if (o.profile) report_profile(profile, step - (cont.from ? cont.at.step : 0), wall, summary);
  summary["ledger"]["boundary_work_J"] = balance.work;
  summary["ledger"]["energy_growth_J"] = last_growth;
  analysis.summarise(summary);
  write_rubble_summary(summary, sc, m);
}

void run_adr(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, bool progress_on) {
  peri::AdrOptions o;
  o.max_iterations = sc.solver.adr_max_iterations;
  o.tolerance = sc.solver.adr_tolerance;
  Progress progress(progress_on);
  o.progress = [&](std::int64_t it, double residual) { progress.update_relaxation(static_cast<long>(it), residual, o.tolerance); };
  Timer timer;
  const peri::AdrResult r = peri::relax(m.solid, m.conditions, 0.0, o);
  progress.done();
  const double wall = timer.seconds();
  common_summary(summary, sc, m, r.iterations, 0.0, wall, static_cast<double>(m.solid.bonds.size()) * static_cast<double>(r.iterations));
  summary["adr_converged"] = r.converged;
  summary["adr_residual_ratio"] = r.residual_ratio;
  if (sc.analysis.kind == scene::AnalysisKind::BarTension || sc.analysis.kind == scene::AnalysisKind::Cantilever) {
    const CentreLine line = centre_line_check(sc, m);
    const bool shear = !line.exact_timoshenko.empty();
    std::vector<std::string> columns{"position_m", "computed_m", "exact_m"};
    if (shear) columns.push_back("exact_timoshenko_m");
    out.define_history("centre_line", columns);
    for (std::size_t i = 0; i < line.position.size(); ++i) {
      std::vector<double> row{line.position[i], line.computed[i], line.exact[i]};
      if (shear) row.push_back(line.exact_timoshenko[i]);
      out.append_history("centre_line", row);
    }
    summary["max_rel_error"] = line.max_rel_error;
    if (shear) summary["max_rel_error_timoshenko"] = line.max_rel_error_timoshenko;
  }
  if (sc.output.snapshots > 0) write_snapshot(out, m.solid, 0.0, r.iterations);
}

}  // namespace

namespace {

// --resume: DIR must hold an unfinished run of this same case. With a checkpoint, the run
// continues from it; without one (killed before the first), it starts again from the top.
void prepare_resume(const RunOptions& o, Continuation& cont) {
  const fs::path dir = o.out_dir;
  auto refuse = [&](const std::string& why) { throw scene::InputError("--out", 0, "--resume", why); };
  if (!fs::exists(dir / "case.resolved.yaml")) refuse("'" + dir.string() + "' holds no run to resume");
  if (fs::exists(dir / "summary.json"))
    refuse("the run in '" + dir.string() + "' is complete (summary.json is there); nothing to resume");
  if (fs::exists(cont.checkpoint) && fs::exists(dir / "results.h5")) {
    try {
      cont.from = std::make_unique<io::StateReader>(cont.checkpoint);
    } catch (const std::exception& e) {
      refuse(std::string(e.what()) + "; start a new run");
    }
    cont.at = restore_position(*cont.from, cont.resolved_case, cont.checkpoint);
    return;
  }
  if (io::read_text_file(dir / "case.resolved.yaml") != cont.resolved_case)
    refuse("the run in '" + dir.string() + "' is of another case; resume with the same case file and --set options");
  for (const char* f : {"results.h5", "results.xdmf"}) fs::remove(dir / f);  // no checkpoint yet: from the top
  std::cerr << "periship: no checkpoint in " << dir.string() << " yet; the run starts again from the beginning\n";
}

}  // namespace

int run_case(const RunOptions& o) {
  scene::Scene sc;
  Model m;
  Continuation cont;
  try {
    sc = scene::read_scene(o.case_file, o.overrides);
    if (!o.resume) prepare_output_dir(o.out_dir, o.overwrite);
    if (is_ship_only(sc)) {
      if (o.resume) throw scene::InputError("--resume", 0, "--resume", "a ship-only run is not checkpointed; run it again");
      return run_ship(sc, o);
    }
    if (o.threads > 0) omp_set_num_threads(o.threads);
    m = build_model(sc);
    if (is_coupled(sc)) set_coupled_time_step(sc, m);
    cont.checkpoint = checkpoint_path(o.out_dir);
    cont.resolved_case = resolved_case_yaml(sc, &m);
    const bool verlet = sc.solver.method == scene::Method::Verlet;
    cont.interval = verlet ? sc.output.checkpoint_interval : 0.0;
    cont.every = verlet ? sc.output.checkpoint_every : 0;
    cont.abort_at_step = abort_at_step_from_environment();
    if (o.resume) prepare_resume(o, cont);
  } catch (const scene::InputError& e) {
    std::cerr << "periship: " << e.what() << "\n";
    return 2;
  } catch (const ship::MeshError& e) {  // a parametric hull the given proportions break
    std::cerr << "periship: " << o.case_file.string() << ": key 'ship.hull': bad hull mesh: " << e.what() << "\n";
    return 2;
  }
  try {
    fs::create_directories(o.out_dir);
    const fs::path h5 = o.out_dir / "results.h5";
    if (o.overwrite)
      for (const char* f : {"results.h5", "results.xdmf", "summary.json", "case.resolved.yaml", "checkpoint.h5"})
        fs::remove(o.out_dir / f);
    if (!o.resume) io::write_text_file_atomically(o.out_dir / "case.resolved.yaml", cont.resolved_case);
    std::cerr << "periship: " << sc.name << ": " << m.solid.points.size() << " points, " << m.solid.bonds.size() / 2
              << " bonds, dt = " << m.time_step << " s, " << omp_get_max_threads() << " threads";
    if (cont.from) std::cerr << ", resumed at step " << cont.at.step;
    std::cerr << "\n";
    if (m.points_cut_by_hull > 0)
      std::cerr << "periship: the hull starts inside the ice: " << m.points_cut_by_hull
                << " points inside it or within the contact radius of it were removed (summary.json: points_cut_by_hull)\n";
    io::Json summary = io::Json::object();
    {
      io::ResultsFile out = cont.from ? io::ResultsFile::reopen(h5) : io::ResultsFile(h5);
      if (!cont.from) {
        std::vector<int> body(m.solid.points.body.begin(), m.solid.points.body.end());
        out.write_point_field_static("body", body);
      }
      if (is_coupled(sc))
        run_coupled(sc, m, out, summary, o, cont);
      else if (sc.solver.method == scene::Method::Verlet)
        run_verlet(sc, m, out, summary, o, cont);
      else
        run_adr(sc, m, out, summary, o.progress);
      out.close();
    }
    if (cont.from) summary["resumed_at_step"] = cont.at.step;
    io::write_text_file_atomically(o.out_dir / "summary.json", summary.dump(2) + "\n");
    fs::remove(cont.checkpoint);  // the run is complete: nothing left to resume
    std::cerr << "periship: results in " << o.out_dir.string() << "\n";
    return 0;
  } catch (const NumericalInstability& e) {
    std::cerr << "periship: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "periship: run failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace periship::app
