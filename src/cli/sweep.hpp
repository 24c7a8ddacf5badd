#pragma once
// `periship sweep CASE.yaml --vary key.path=v1,v2,... [--vary ...] --out DIR [--jobs N]`: runs
// every combination of the varied values as its own `periship run` process (at most N at a
// time), each into DIR/vNNN, then writes DIR/sweep.csv with the varied values and the run's
// figures (tools/plot_sweep.py draws them).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace periship::cli {

// One variant of a labelled sweep (periship study): its label, the group it is compared within
// (the rubble seed in a several-seed study; empty when there is one group) and its --set list.
struct LabelledVariant {
  std::string label, group;
  std::vector<std::string> sets;
};

struct SweepOptions {
  std::filesystem::path case_file, out_dir;
  std::vector<std::string> overrides;                                  // --set, applied to every variant
  std::vector<std::pair<std::string, std::vector<std::string>>> vary;  // key -> values
  // Instead of the combinations of `vary`: these variants. The table then has a "setting" column
  // (and a "seed" column when groups are given), and the first variant of each group is the
  // reference its other variants' peak and mean ice load are compared with (periship study).
  std::vector<LabelledVariant> labelled;
  std::vector<std::string> seeds;  // periship study --seeds: the rubble seeds to repeat the study over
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

}  // namespace periship::cli
