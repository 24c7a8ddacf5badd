#pragma once
// Runs the periship binary (or any command) as a user would and captures its exit code and output.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include "io/json.hpp"
#include "temp_files.hpp"

namespace periship::test {

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line; its last command's stderr goes to the output too.
inline Outcome run_command(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  Outcome o;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) o.output += buf.data();
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

inline Outcome run_periship(const std::string& args) { return run_command(std::string(PERISHIP_BINARY) + " " + args); }

// A temp folder unique to this test process (two test runs on one machine must not share).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = temp_path("periship_test_", name);
  std::filesystem::remove_all(dir);
  return dir;
}

// Writes a case file into the temp folder, under a name unique to this test process.
inline std::filesystem::path write_case(const std::string& name, const std::string& text) {
  const auto path = temp_path("periship_case_", name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

// DIR/summary.json as text.
inline std::string summary_text(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// DIR/summary.json parsed; null when it is absent or not JSON.
inline io::Json summary_json(const std::filesystem::path& dir) {
  return io::Json::parse(summary_text(dir), nullptr, /*allow_exceptions=*/false);
}

// The first member named `key` in `j` at any depth, in the order of the file (depth first);
// nullptr if none.
inline const io::Json* first_member(const io::Json& j, const std::string& key) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      if (k == key) return &v;
      if (const io::Json* in = first_member(v, key)) return in;
    }
  } else if (j.is_array()) {
    for (const auto& v : j)
      if (const io::Json* in = first_member(v, key)) return in;
  }
  return nullptr;
}

// One number from summary.json by its key, or by a dotted path ("ice_force_peak_N.total": the
// first "total" inside the first "ice_force_peak_N"), each part found at any depth below the
// one before; NaN if absent, null or not a number.
inline double summary_value(const std::filesystem::path& dir, const std::string& key) {
  const io::Json summary = summary_json(dir);
  const io::Json* at = &summary;
  for (std::size_t start = 0; start <= key.size();) {
    const std::size_t dot = std::min(key.find('.', start), key.size());
    at = first_member(*at, key.substr(start, dot - start));
    if (!at) return NAN;
    start = dot + 1;
  }
  return at->is_number() ? at->get<double>() : NAN;
}

inline std::string source_path(const std::string& rel) { return std::string(PERISHIP_SOURCE_DIR) + "/" + rel; }

}  // namespace periship::test
