#include "app/run_case.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "app/analysis.hpp"
#include "app/model.hpp"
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
}

void run_verlet(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, bool progress_on) {
  LoadAnalysis analysis(sc, m);
  out.define_history("loads", history_columns(m, analysis));
  peri::VerletIntegrator verlet(m.solid, m.conditions);
  // The force stages after the bond forces; those the scene does not call for are not added.
  if (m.ice_contact)
    verlet.add_force_stage([&m](peri::Particles& p, double) { m.ice_contact->add_forces(p, m.solid.bonds); });
  if (m.water && m.water->any())
    verlet.add_force_stage([&m](peri::Particles& p, double) { m.water->add_forces(p, m.solid.bonds); });
  verlet.start(0.0);
  const double dt = m.time_step;
  const std::int64_t steps = sc.solver.max_steps > 0 ? sc.solver.max_steps
                                                     : static_cast<std::int64_t>(std::ceil(sc.solver.end_time / dt - 1e-9));
  const std::int64_t snap_every = sc.output.snapshots > 1 ? std::max<std::int64_t>(1, steps / (sc.output.snapshots - 1)) : steps + 1;
  Progress progress(progress_on);
  Timer timer;
  std::int64_t step = 0;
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
  };
  record();
  if (sc.output.snapshots > 0) write_snapshot(out, m.solid, 0.0, 0);
  RunGuard guard(sc);
  guard.check(m.solid, 0.0, 0, out);
  while (step < steps) {
    verlet.step(dt);
    ++step;
    if (step % sc.output.history_every == 0) {
      guard.check(m.solid, verlet.time(), step, out);
      record();
      if (analysis.finished(sc.solver.stop_after_drop)) break;
    }
    if (sc.output.snapshots > 1 && step % snap_every == 0 && step < steps) write_snapshot(out, m.solid, verlet.time(), step);
    progress.update(static_cast<long>(step), static_cast<long>(steps), verlet.time());
  }
  progress.done();
  const double wall = timer.seconds();
  if (sc.output.snapshots > 0) write_snapshot(out, m.solid, verlet.time(), step);
  common_summary(summary, sc, m, step, verlet.time(), wall, static_cast<double>(m.solid.bonds.size()) * static_cast<double>(step));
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

int run_case(const RunOptions& o) {
  scene::Scene sc;
  Model m;
  try {
    sc = scene::read_scene(o.case_file, o.overrides);
    prepare_output_dir(o.out_dir, o.overwrite);
    if (is_ship_only(sc)) return run_ship(sc, o);
    if (o.threads > 0) omp_set_num_threads(o.threads);
    m = build_model(sc);
    if (is_coupled(sc)) set_coupled_time_step(sc, m);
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
      for (const char* f : {"results.h5", "results.xdmf", "summary.json", "case.resolved.yaml"}) fs::remove(o.out_dir / f);
    io::write_text_file_atomically(o.out_dir / "case.resolved.yaml", resolved_case_yaml(sc, &m));
    std::cerr << "periship: " << sc.name << ": " << m.solid.points.size() << " points, " << m.solid.bonds.size() / 2
              << " bonds, dt = " << m.time_step << " s, " << omp_get_max_threads() << " threads\n";
    io::Json summary = io::Json::object();
    {
      io::ResultsFile out(h5);
      std::vector<int> body(m.solid.points.body.begin(), m.solid.points.body.end());
      out.write_point_field_static("body", body);
      if (is_coupled(sc))
        run_coupled(sc, m, out, summary, o.progress);
      else if (sc.solver.method == scene::Method::Verlet)
        run_verlet(sc, m, out, summary, o.progress);
      else
        run_adr(sc, m, out, summary, o.progress);
      out.close();
    }
    io::write_text_file_atomically(o.out_dir / "summary.json", summary.dump(2) + "\n");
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
