#pragma once
// `periship sweep CASE.yaml --vary key.path=v1,v2,... [--vary ...] --out DIR [--jobs N]`: runs
// every combination of the varied values as its own `periship run` process (at most N at a
// time), each into DIR/vNNN, then writes DIR/sweep.csv with the varied values and the run's
// figures (tools/plot_sweep.py draws them).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace periship::app {

struct SweepOptions {
  std::filesystem::path case_file, out_dir;
  std::vector<std::string> overrides;  // --set, applied to every variant
  std::vector<std::pair<std::string, std::vector<std::string>>> vary;  // key -> values
  // Instead of the combinations of `vary`: these variants, each a label and its --set list; the
  // table then has a "setting" column, and the first variant is the reference the others'
  // peak and mean ice load are compared with (periship study).
  std::vector<std::pair<std::string, std::vector<std::string>>> labelled;
  int jobs = 1;
  int threads = 0;  // per variant (0: OpenMP's default)
  bool overwrite = false;
};

// "key=v1,v2,[0,0,1]" -> key and its values, split at commas outside brackets. Throws
// scene::InputError (file "--vary") when malformed.
std::pair<std::string, std::vector<std::string>> parse_vary(const std::string& text);

// Every variant is read and checked before any runs (bad input: exit 2, nothing written).
// Returns 0 when every variant finished, 1 when one failed, 2 for bad input.
int run_sweep(const SweepOptions& options);

}  // namespace periship::app
