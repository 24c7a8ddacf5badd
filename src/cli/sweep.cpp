#include "cli/sweep.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <iostream>
#include <map>

#include "run/run_case.hpp"
#include "io/json.hpp"
#include "io/text_file.hpp"
#include "scene/input_error.hpp"
#include "scene/scene.hpp"

namespace periship::cli {
namespace fs = std::filesystem;
namespace {

struct Variant {
  std::vector<std::string> values;  // one per varied key
  std::vector<std::string> sets;    // the --set arguments
  fs::path dir;
  int exit_code = -1;
  std::string group;  // labelled sweeps: compared with the first variant of the same group
};

std::vector<Variant> combinations(const SweepOptions& o) {
  std::vector<Variant> out{Variant{}};
  for (const auto& [key, values] : o.vary) {
    std::vector<Variant> next;
    for (const auto& v : out)
      for (const auto& value : values) {
        Variant w = v;
        w.values.push_back(value);
        w.sets.push_back(std::string(key).append("=").append(value));
        next.push_back(std::move(w));
      }
    out = std::move(next);
  }
  return out;
}

// Starts `periship run` for a variant, its output into DIR/vNNN.log. Returns the child's pid.
pid_t start(const SweepOptions& o, const Variant& v) {
  const std::string log = v.dir.string() + ".log";
  std::vector<std::string> args{
      fs::read_symlink("/proc/self/exe").string(), "run", o.case_file.string(), "--out", v.dir.string(), "--quiet"};
  if (o.threads > 0) args.insert(args.end(), {"--threads", std::to_string(o.threads)});
  for (const auto* sets : {&o.overrides, &v.sets})
    for (const auto& s : *sets) args.insert(args.end(), {"--set", s});
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// This process's place under mpirun: Open MPI (OMPI_COMM_WORLD_*) or MPICH/PMI (PMI_*) set
// these in every rank's environment, so the sweep needs no MPI library; alone, rank 0 of 1.
struct Ranks {
  int rank = 0, size = 1;
  std::string job;  // the launcher's job id, to tell this sweep's marker from an old one
};
Ranks ranks_from_environment() {
  Ranks r;
  auto number = [](const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : fallback;
  };
  for (const auto& [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, std::pair{"PMI_RANK", "PMI_SIZE"}})
    if (std::getenv(size)) {
      r = {number(rank, 0), number(size, 1), ""};
      break;
    }
  for (const char* id : {"PMIX_NAMESPACE", "OMPI_MCA_ess_base_jobid", "PMI_JOBID"})
    if (const char* v = std::getenv(id)) {
      r.job = v;
      break;
    }
  if (r.size < 1 || r.rank < 0 || r.rank >= r.size) r = Ranks{};
  return r;
}

// Waits (polling the shared folder) until `ready` holds, at most `seconds`; false on timeout.
template <class Ready>
bool wait_for(Ready ready, double seconds) {
  for (double waited = 0.0; waited < seconds; waited += 0.2) {
    if (ready()) return true;
    usleep(200000);
  }
  return ready();
}

// s at `path`, "key" or "key.sub"; nullptr when absent.
const io::Json* member(const io::Json& s, const std::string& path) {
  const auto dot = path.find('.');
  const auto n = s.find(path.substr(0, dot));  // end() on a value that is not an object
  if (n == s.end()) return nullptr;
  return dot == std::string::npos ? &*n : member(*n, path.substr(dot + 1));
}

// A figure as the table shows it: a number or flag in the summary's own text, a string as it
// is; empty when absent, null (a NaN) or not a single value.
std::string figure(const io::Json& s, const std::string& path) {
  const io::Json* m = member(s, path);
  if (!m || m->is_null() || m->is_structured()) return "";
  return m->is_string() ? m->get<std::string>() : m->dump();
}

// A number of a summary; NaN when absent or not a number.
double number(const io::Json& s, const std::string& path) {
  const io::Json* m = member(s, path);
  return m && m->is_number() ? m->get<double>() : NAN;
}

// The summary figures of the table (points to ice_load_events), as paths for member().
constexpr const char* kFigures =
    "points steps sim_time_s wall_time_s cpu_time_s bond_updates_per_s damage_fraction ice_force_peak_N.total "
    "ice_force_peak_N.x ice_force_mean_N.total ice_force_mean_N.x ice_load_events";

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q.append(c == '"' ? 2 : 1, c);
  return q.append("\"");
}

}  // namespace

std::pair<std::string, std::vector<std::string>> parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw scene::InputError(std::string("--vary ").append(text), 0, "", "use --vary key.path=value1,value2,...");
  std::vector<std::string> values;
  std::string current;
  int depth = 0;
  for (const char c : text.substr(eq + 1)) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      values.push_back(current);
      current.clear();
      continue;
    }
    current += c;
  }
  values.push_back(current);
  for (const auto& v : values)
    if (v.empty())
      throw scene::InputError(std::string("--vary ").append(text), 0, text.substr(0, eq), "an empty value in the list");
  return {text.substr(0, eq), values};
}

int run_sweep(const SweepOptions& o) {
  std::vector<Variant> variants = o.labelled.empty() ? combinations(o) : std::vector<Variant>{};
  for (const auto& l : o.labelled) variants.push_back(Variant{{l.label}, l.sets, {}, -1, l.group});
  const bool grouped = std::any_of(o.labelled.begin(), o.labelled.end(),
                                   [](const LabelledVariant& l) { return !l.group.empty(); });
  const Ranks ranks = ranks_from_environment();
  const fs::path marker = o.out_dir / ".sweep_started";
  const int input = run::input_exit_code(o.case_file, [&] {
    if (o.vary.empty() && o.labelled.empty())
      throw scene::InputError("--vary", 0, "", "a sweep needs at least one --vary key=v1,v2,...");
    for (auto& v : variants) {  // every variant must be a valid case before anything runs
      std::vector<std::string> sets = o.overrides;
      sets.insert(sets.end(), v.sets.begin(), v.sets.end());
      scene::read_scene(o.case_file, sets);
    }
    if (ranks.rank == 0) run::prepare_output_dir(o.out_dir, o.overwrite);
  });
  if (input != 0) return input;
  // Under mpirun, rank 0 prepares the folder and the others start once it says so.
  if (ranks.rank == 0) {
    fs::create_directories(o.out_dir);
    if (ranks.size > 1) io::write_text_file_atomically(marker, ranks.job + "\n");
  } else if (!wait_for([&] { return fs::exists(marker) && io::read_text_file(marker) == ranks.job + "\n"; }, 120.0)) {
    std::cerr << "periship: rank " << ranks.rank << ": rank 0 did not start the sweep in " << o.out_dir.string() << "\n";
    return 1;
  }
  // This rank's share: variants k with k mod ranks == rank (all of them when alone).
  std::vector<std::size_t> mine;
  char name[32];
  for (std::size_t k = 0; k < variants.size(); ++k) {
    std::snprintf(name, sizeof name, "v%03zu", k);
    variants[k].dir = o.out_dir / name;
    if (static_cast<int>(k % static_cast<std::size_t>(ranks.size)) != ranks.rank) continue;
    mine.push_back(k);
    if (o.overwrite) fs::remove_all(variants[k].dir);  // only its own: another rank may be running one
  }
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  std::cerr << "periship: sweep of " << variants.size() << " variants, " << o.jobs << " at a time";
  if (ranks.size > 1) std::cerr << "; rank " << ranks.rank << " of " << ranks.size << " runs " << mine.size();
  std::cerr << "\n";
  while (next < mine.size() || !running.empty()) {
    while (next < mine.size() && static_cast<int>(running.size()) < o.jobs) {
      running[start(o, variants[mine[next]])] = mine[next];
      ++next;
    }
    int status = 0;
    const pid_t done = waitpid(-1, &status, 0);
    if (done < 0) break;
    const std::size_t k = running.at(done);
    running.erase(done);
    variants[k].exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    std::cerr << "periship: " << variants[k].dir.filename().string() << " (";
    for (std::size_t i = 0; i < variants[k].sets.size(); ++i) std::cerr << (i ? ", " : "") << variants[k].sets[i];
    std::cerr << ") exit " << variants[k].exit_code << "\n";
  }
  if (ranks.size > 1) {
    // Each rank reports its exit codes; rank 0 gathers them and writes the table.
    std::string done;
    for (const std::size_t k : mine) done += std::to_string(k) + " " + std::to_string(variants[k].exit_code) + "\n";
    io::write_text_file_atomically(o.out_dir / (".sweep_rank_" + std::to_string(ranks.rank)), done);
    if (ranks.rank != 0)
      return std::all_of(mine.begin(), mine.end(), [&](std::size_t k) { return variants[k].exit_code == 0; }) ? 0 : 1;
    for (int r = 1; r < ranks.size; ++r) {
      const fs::path report = o.out_dir / (".sweep_rank_" + std::to_string(r));
      if (!wait_for([&] { return fs::exists(report); }, 7.0 * 24 * 3600)) return 1;
      std::istringstream in(io::read_text_file(report));
      std::size_t k;
      int code;
      while (in >> k >> code)
        if (k < variants.size()) variants[k].exit_code = code;
    }
  }
  std::string csv = "variant";
  if (!o.labelled.empty()) csv += ",setting";
  if (grouped) csv += ",seed";
  for (const auto& [key, values] : o.vary) csv.append(",").append(csv_field(key));
  csv +=
      ",exit_code,points,steps,sim_time_s,wall_time_s,cpu_time_s,bond_updates_per_s,damage_fraction,"
      "ice_force_peak_N,ice_force_peak_x_N,ice_force_mean_N,ice_force_mean_x_N,ice_load_events";
  if (!o.labelled.empty()) csv += ",peak_vs_reference,mean_vs_reference";
  csv += "\n";
  // A variant's summary; an empty object for a variant that failed or wrote none.
  auto load_summary = [](const Variant& v) {
    if (v.exit_code != 0 || !fs::exists(v.dir / "summary.json")) return io::Json::object();
    return io::Json::parse(io::read_text_file(v.dir / "summary.json"));
  };
  // Each group's reference figures (its first variant, met first below), for the relative deviations.
  std::map<std::string, std::pair<double, double>> reference_peak_mean;
  bool all_ok = true;
  for (const auto& v : variants) {
    csv += v.dir.filename().string();
    for (const auto& value : v.values) csv.append(",").append(csv_field(value));
    if (grouped) csv.append(",").append(csv_field(v.group));
    csv.append(",").append(std::to_string(v.exit_code));
    const io::Json s = load_summary(v);
    std::istringstream figures(kFigures);
    for (std::string path; figures >> path;) csv.append(",").append(figure(s, path));
    if (!o.labelled.empty()) {
      const double peak = number(s, "ice_force_peak_N.total");
      const double mean = number(s, "ice_force_mean_N.total");
      char rel[64];
      const auto [ref_peak, ref_mean] = reference_peak_mean.try_emplace(v.group, peak, mean).first->second;
      std::snprintf(rel, sizeof rel, ",%.6g,%.6g", peak / ref_peak - 1.0, mean / ref_mean - 1.0);
      csv += rel;
    }
    csv += "\n";
    all_ok = all_ok && v.exit_code == 0;
  }
  io::write_text_file_atomically(o.out_dir / "sweep.csv", csv);
  std::cerr << "periship: table in " << (o.out_dir / "sweep.csv").string() << "\n";
  return all_ok ? 0 : 1;
}

}  // namespace periship::cli
