// periship: run, check, sweep, study and keys (the command line: cli/command_line.hpp).
// Exit codes: 0 done, 2 bad input (the message names the file, line and key, or the option),
// 3 numerically unstable (the last good state is in results.h5), 1 other failure.
#include <iostream>

#include "cli/command_line.hpp"
#include "cli/study.hpp"
#include "cli/sweep.hpp"
#include "run/model.hpp"
#include "run/resolved_case.hpp"
#include "run/run_case.hpp"
#include "run/run_coupled.hpp"
#include "scene/case_keys.hpp"

namespace {

using namespace periship;

// `periship check`: validate a case (every key, and that it builds) without running it, and
// print the resolved case. Returns 0 or 2.
int check_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return run::input_exit_code(file, [&] {
    const scene::Scene sc = scene::read_scene(file, overrides);
    if (sc.bodies.empty()) {  // ship only
      std::cout << run::resolved_case_yaml(sc, nullptr);
      return;
    }
    run::Model m = run::build_model(sc);                         // regions that hold no point are input errors too
    if (run::is_coupled(sc)) run::set_coupled_time_step(sc, m);  // the hull's contact spring shortens the step, as in a run
    std::cout << run::resolved_case_yaml(sc, &m);
  });
}

}  // namespace

int main(int argc, char** argv) {
  cli::CommandLine c = cli::read_command_line(argc, argv, "periship " PERISHIP_VERSION " (commit " PERISHIP_COMMIT ")");
  if (c.exit_code) return *c.exit_code;
  if (c.command == "keys") {
    std::cout << scene::case_keys_markdown();
    return 0;
  }
  if (c.command == "check") return check_case(c.run.case_file, c.run.overrides);
  if (c.command == "run") return run::run_case(c.run);
  if (c.command == "study") {
    const int input = run::input_exit_code(c.sweep.case_file, [&] { c.sweep.labelled = cli::study_variants(c.sweep); });
    if (input != 0) return input;
  }
  return cli::run_sweep(c.sweep);
}
