#include "run/run_case.hpp"

#include <omp.h>

#include <chrono>
#include <iostream>

#include "run/analysis.hpp"
#include "run/model.hpp"
#include "run/progress.hpp"
#include "run/resolved_case.hpp"
#include "run/run_coupled.hpp"
#include "run/run_guard.hpp"
#include "run/run_ice.hpp"
#include "run/run_loop.hpp"
#include "run/snapshot.hpp"
#include "run/run_ship.hpp"
#include "io/json.hpp"
#include "io/text_file.hpp"
#include "io/results_file.hpp"
#include "peri/adr.hpp"
#include "scene/input_error.hpp"
#include "ship/mesh_validation.hpp"

namespace periship::run {
namespace fs = std::filesystem;

void prepare_output_dir(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw scene::InputError("--out", 0, "--out", "'" + dir.string() + "' exists and is not a folder");
  if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec) && !overwrite)
    throw scene::InputError("--out", 0, "--out", "'" + dir.string() + "' is not empty; choose a new folder or pass --overwrite");
}

int input_exit_code(const fs::path& case_file, const std::function<void()>& f) {
  try {
    f();
    return 0;
  } catch (const scene::InputError& e) {
    std::cerr << "periship: " << e.what() << "\n";
  } catch (const ship::MeshError& e) {
    std::cerr << "periship: " << case_file.string() << ": key 'ship.hull': bad hull mesh: " << e.what() << "\n";
  }
  return 2;
}

namespace {

void run_adr(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, bool progress_on) {
  peri::AdrOptions o;
  o.max_iterations = sc.solver.adr_max_iterations;
  o.tolerance = sc.solver.adr_tolerance;
  Progress progress(progress_on);
  o.progress = [&](std::int64_t it, double residual) {
    progress.update_relaxation(static_cast<long>(it), residual, o.tolerance);
  };
  const auto start = std::chrono::steady_clock::now();
  const peri::AdrResult r = peri::relax(m.solid, m.conditions, 0.0, o);
  progress.done();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary_header(summary, sc, m, r.iterations, 0.0, wall,
                 static_cast<double>(m.solid.bonds.size()) * static_cast<double>(r.iterations));
  ice_ledger_summary(summary, m);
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
  if (sc.output.snapshots > 0) write_snapshot(out, m.solid, nullptr, 0.0, r.iterations);
}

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
  const int input = input_exit_code(o.case_file, [&] {
    cont.abort_at_step = abort_at_step_from_environment();  // before any work: a bad value is said at once
    sc = scene::read_scene(o.case_file, o.overrides);
    if (!o.resume) prepare_output_dir(o.out_dir, o.overwrite);
    const bool ship_only = is_ship_only(sc);
    if (ship_only) {
      if (o.resume) throw scene::InputError("--resume", 0, "--resume", "a ship-only run is not checkpointed; run it again");
      if (sc.solver.method != scene::Method::Verlet)
        throw scene::InputError(sc.file.string(), 0, "solver.method", "a ship-only run steps in time; use verlet (the default)");
      if (sc.output.checkpoint_every > 0)
        throw scene::InputError(sc.file.string(), 0, "output.checkpoint_every",
                                "a ship-only run is short and is not checkpointed; leave checkpoint_every out");
    }
    if (o.threads > 0) omp_set_num_threads(o.threads);
    m = ship_only ? ship_only_model(sc) : build_model(sc);
    if (is_coupled(sc)) set_coupled_time_step(sc, m);
    cont.checkpoint = o.out_dir / "checkpoint.h5";
    cont.resolved_case = resolved_case_yaml(sc, ship_only ? nullptr : &m);
    // ADR relaxations and ship-only runs are short and not checkpointed.
    const bool checkpointed = sc.solver.method == scene::Method::Verlet && !ship_only;
    cont.interval = checkpointed ? sc.output.checkpoint_interval : 0.0;
    cont.every = checkpointed ? sc.output.checkpoint_every : 0;
    if (o.resume) prepare_resume(o, cont);
  });
  if (input != 0) return input;
  try {
    fs::create_directories(o.out_dir);
    const fs::path h5 = o.out_dir / "results.h5";
    if (o.overwrite)
      for (const char* f : {"results.h5", "results.xdmf", "summary.json", "case.resolved.yaml", "checkpoint.h5"})
        fs::remove(o.out_dir / f);
    if (!o.resume) io::write_text_file_atomically(o.out_dir / "case.resolved.yaml", cont.resolved_case);
    if (!is_ship_only(sc)) {  // run_ship says what its ship is
      std::cerr << "periship: " << sc.name << ": " << m.solid.points.size() << " points, " << m.solid.bonds.size() / 2
                << " bonds, dt = " << m.time_step << " s, " << omp_get_max_threads() << " threads";
      if (cont.from) std::cerr << ", resumed at step " << cont.at.step;
      std::cerr << "\n";
    }
    if (m.points_cut_by_hull > 0)
      std::cerr << "periship: the hull starts inside the ice: " << m.points_cut_by_hull
                << " points inside it or within the contact radius of it were removed (summary.json: points_cut_by_hull)\n";
    io::Json summary = io::Json::object();
    {
      io::ResultsFile out = cont.from ? io::ResultsFile::reopen(h5) : io::ResultsFile(h5);
      if (!cont.from && !is_ship_only(sc)) out.write_point_field_static("body", m.solid.points.body);
      if (sc.solver.method == scene::Method::Verlet) {  // a ship-only or coupled run always steps in time
        const auto run = is_ship_only(sc) ? ship_run(sc, m, out) : is_coupled(sc) ? coupled_run(sc, m, out) : ice_run(sc, m, out);
        run_steps(sc, m, out, summary, o, cont, *run);
      } else {
        run_adr(sc, m, out, summary, o.progress);
      }
      out.close();
    }
    if (cont.from) summary["resumed_at_step"] = cont.at.step;
    io::write_text_file_atomically(o.out_dir / "summary.json", io::json_file_text(summary));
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

}  // namespace periship::run
