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

// Reads one number from summary.json by its key, or by a dotted path ("ice_force_peak_N.total":
// the first "total" after "ice_force_peak_N"); NaN if absent.
inline double summary_value(const std::filesystem::path& dir, const std::string& key) {
  const std::string text = summary_text(dir);
  std::size_t at = 0, from = 0;
  std::string part;
  for (std::size_t start = 0; start <= key.size();) {
    const std::size_t dot = std::min(key.find('.', start), key.size());
    part = key.substr(start, dot - start);
    at = text.find("\"" + part + "\":", from);
    if (at == std::string::npos) return NAN;
    from = at + part.size() + 3;
    start = dot + 1;
  }
  return std::stod(text.substr(from));
}

inline std::string source_path(const std::string& rel) { return std::string(PERISHIP_SOURCE_DIR) + "/" + rel; }

}  // namespace periship::test
