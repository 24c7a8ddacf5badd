#include "app/sweep.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <yaml-cpp/yaml.h>

#include "app/run_case.hpp"
#include "io/json_writer.hpp"
#include "scene/input_error.hpp"
#include "scene/scene.hpp"

namespace periship::app {
namespace fs = std::filesystem;
namespace {

struct Variant {
  std::vector<std::string> values;  // one per varied key
  std::vector<std::string> sets;    // the --set arguments
  fs::path dir;
  int exit_code = -1;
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
pid_t start(const SweepOptions& o, const Variant& v, const fs::path& log) {
  std::vector<std::string> args{fs::read_symlink("/proc/self/exe").string(), "run", o.case_file.string(), "--out",
                                v.dir.string(), "--quiet"};
  if (o.threads > 0) { args.push_back("--threads"); args.push_back(std::to_string(o.threads)); }
  for (const auto& s : o.overrides) { args.push_back("--set"); args.push_back(s); }
  for (const auto& s : v.sets) { args.push_back("--set"); args.push_back(s); }
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) { dup2(fd, 1); dup2(fd, 2); close(fd); }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

std::string figure(const YAML::Node& s, const std::string& key, const std::string& sub = "") {
  // No `n = n[sub]`: assigning a YAML::Node writes into the node it refers to.
  const YAML::Node n = s[key];
  if (!n) return "";
  const YAML::Node m = sub.empty() ? n : n[sub];
  return m && m.IsScalar() ? m.as<std::string>() : "";
}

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
    if (c == ',' && depth == 0) { values.push_back(current); current.clear(); continue; }
    current += c;
  }
  values.push_back(current);
  for (const auto& v : values)
    if (v.empty()) throw scene::InputError(std::string("--vary ").append(text), 0, text.substr(0, eq), "an empty value in the list");
  return {text.substr(0, eq), values};
}

int run_sweep(const SweepOptions& o) {
  std::vector<Variant> variants = combinations(o);
  try {
    if (o.vary.empty()) throw scene::InputError("--vary", 0, "", "a sweep needs at least one --vary key=v1,v2,...");
    for (auto& v : variants) {  // every variant must be a valid case before anything runs
      std::vector<std::string> sets = o.overrides;
      sets.insert(sets.end(), v.sets.begin(), v.sets.end());
      scene::read_scene(o.case_file, sets);
    }
    prepare_output_dir(o.out_dir, o.overwrite);
  } catch (const scene::InputError& e) {
    std::cerr << "periship: " << e.what() << "\n";
    return 2;
  }
  fs::create_directories(o.out_dir);
  char name[32];
  for (std::size_t k = 0; k < variants.size(); ++k) {
    std::snprintf(name, sizeof name, "v%03zu", k);
    variants[k].dir = o.out_dir / name;
    if (o.overwrite) fs::remove_all(variants[k].dir);
  }
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  std::cerr << "periship: sweep of " << variants.size() << " variants, " << o.jobs << " at a time\n";
  while (next < variants.size() || !running.empty()) {
    while (next < variants.size() && static_cast<int>(running.size()) < o.jobs) {
      const fs::path log = o.out_dir / variants[next].dir.filename().string().append(".log");
      running[start(o, variants[next], log)] = next;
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
  std::string csv = "variant";
  for (const auto& [key, values] : o.vary) csv.append(",").append(csv_field(key));
  csv += ",exit_code,points,steps,sim_time_s,wall_time_s,bond_updates_per_s,damage_fraction,"
         "ice_force_peak_N,ice_force_peak_x_N,ice_force_mean_N,ice_force_mean_x_N,ice_load_events\n";
  bool all_ok = true;
  for (const auto& v : variants) {
    csv += v.dir.filename().string();
    for (const auto& value : v.values) csv.append(",").append(csv_field(value));
    csv.append(",").append(std::to_string(v.exit_code));
    YAML::Node s;
    if (v.exit_code == 0 && fs::exists(v.dir / "summary.json")) s = YAML::LoadFile((v.dir / "summary.json").string());
    for (const auto& [k, sub] : std::vector<std::pair<std::string, std::string>>{
             {"points", ""}, {"steps", ""}, {"sim_time_s", ""}, {"wall_time_s", ""}, {"bond_updates_per_s", ""},
             {"damage_fraction", ""}, {"ice_force_peak_N", "total"}, {"ice_force_peak_N", "x"},
             {"ice_force_mean_N", "total"}, {"ice_force_mean_N", "x"}, {"ice_load_events", ""}})
      csv.append(",").append(s ? figure(s, k, sub) : std::string());
    csv += "\n";
    all_ok = all_ok && v.exit_code == 0;
  }
  io::write_text_file_atomically(o.out_dir / "sweep.csv", csv);
  std::cerr << "periship: table in " << (o.out_dir / "sweep.csv").string() << "\n";
  return all_ok ? 0 : 1;
}

}  // namespace periship::app
