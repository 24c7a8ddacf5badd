#pragma once
// The command line, read with CLI11: the command and its options. `periship COMMAND --help`
// lists a command's options; docs/user-guide.md describes them.
#include <optional>
#include <string>

#include "cli/sweep.hpp"
#include "run/run_case.hpp"

namespace periship::cli {

struct CommandLine {
  std::string command;  // run, check, sweep, study or keys
  run::RunOptions run;  // run and check
  SweepOptions sweep;   // sweep and study
  // Set when there is nothing to run: 0 after --help or --version (printed on stdout), 2 for bad
  // arguments (the message, naming the option, on stderr) and for no command (the help on stdout).
  std::optional<int> exit_code;
};

// `version`: what --version prints.
CommandLine read_command_line(int argc, const char* const* argv, const std::string& version);

}  // namespace periship::cli
