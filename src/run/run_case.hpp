#pragma once
// `periship run`: build the model, integrate (Verlet) or relax (ADR), write the results.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace periship::run {

struct RunOptions {
  std::filesystem::path case_file;
  std::filesystem::path out_dir;
  std::vector<std::string> overrides;  // --set key.path=value
  int threads = 0;                     // 0: OpenMP's default
  bool overwrite = false;
  bool resume = false;   // continue the unfinished run in out_dir from its checkpoint
  bool profile = false;  // time each stage of a step and report the shares (--profile)
  bool progress = true;  // progress line on stderr for runs longer than a few seconds
};

// Returns the process exit code: 0 done, 2 bad input (nothing written), 3 numerically
// unstable (run/run_guard.hpp), 1 other failure.
// Messages go to stderr.
int run_case(const RunOptions& options);

// Calls f; bad input, a scene::InputError or a ship::MeshError (a parametric hull the case's
// proportions break), is said on stderr and gives 2, else 0.
int input_exit_code(const std::filesystem::path& case_file, const std::function<void()>& f);

// Refuses a non-empty output folder unless overwrite; throws scene::InputError (key "--out").
void prepare_output_dir(const std::filesystem::path& dir, bool overwrite);

}  // namespace periship::run
