// periship: run, check, sweep, study and keys (the command line: cli/command_line.hpp).
// Exit codes: 0 done, 2 bad input (the message names the file, line and key, or the option),
// 3 numerically unstable (the last good state is in results.h5), 1 other failure.
#include <iostream>

#include "cli/check_case.hpp"
#include "cli/command_line.hpp"
#include "cli/study.hpp"
#include "cli/sweep.hpp"
#include "run/run_case.hpp"
#include "scene/case_keys.hpp"

int main(int argc, char** argv) {
  using namespace periship;
  cli::CommandLine c = cli::read_command_line(argc, argv, "periship " PERISHIP_VERSION " (commit " PERISHIP_COMMIT ")");
  if (c.exit_code) return *c.exit_code;
  if (c.command == "keys") {
    std::cout << scene::case_keys_markdown();
    return 0;
  }
  if (c.command == "check") return cli::check_case(c.run.case_file, c.run.overrides);
  if (c.command == "run") return run::run_case(c.run);
  if (c.command == "study") {
    const int input = run::input_exit_code(c.sweep.case_file, [&] { c.sweep.labelled = cli::study_variants(c.sweep); });
    if (input != 0) return input;
  }
  return cli::run_sweep(c.sweep);
}
