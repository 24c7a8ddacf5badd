#include "cli/command_line.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>
#include <vector>

#include "scene/input_error.hpp"

namespace periship::cli {

namespace {

// strtol in base 10 rather than CLI11's integer conversion, which also takes 0x10 and 0b11.
int whole_number(const std::string& text, const std::string& flag, long max) {
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || n < 1 || n > max) throw CLI::ValidationError(flag + " needs a whole number >= 1");
  return static_cast<int>(n);
}

// Every command allows extras, so that periship, not CLI11, words the first one no option took.
std::string leftover(const CLI::App& app, const CLI::App* command) {
  const bool top = !app.remaining().empty();
  if (!top && (command == nullptr || command->remaining().empty())) return "";
  const std::string first = (top ? app : *command).remaining().front();
  if (first.starts_with('-')) return "unknown option '" + first + "'";
  if (top) return "unknown command '" + first + "'";
  return command->get_name() == "keys" ? "keys takes no arguments ('" + first + "')"
                                       : "more than one case file given ('" + first + "')";
}

// The rules CLI11 is not told: --out where a command writes, --resume not with --overwrite.
std::string missing_or_conflicting(const CommandLine& c) {
  if (c.command.empty() || c.command == "keys" || c.command == "check") return "";
  if ((c.command == "run" ? c.run.out_dir : c.sweep.out_dir).empty()) return c.command + " needs --out DIR";
  if (c.run.resume && c.run.overwrite) return "--resume continues the run in --out; it cannot be combined with --overwrite";
  return "";
}

}  // namespace

CommandLine read_command_line(int argc, const char* const* argv, const std::string& version) {
  CLI::App app{"periship: peridynamic sea ice around a rigid ship (Bullet)", "periship"};
  app.set_version_flag("--version", version, "print the version and the git commit of the build");
  app.footer("Exit codes: 0 done, 2 bad input, 3 numerically unstable, 1 other failure.");
  app.allow_extras();            // inherited by the commands; leftover() names what is left
  app.require_subcommand(0, 1);  // none: the help, exit 2
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated --out: the last

  CommandLine c;
  // A command that reads a case into `t` (both option structs name these fields alike); `writes`:
  // it runs into --out. Sweep and study always run their variants quietly.
  auto command = [&](const char* name, const char* description, auto& t, bool writes) {
    CLI::App* cmd = app.add_subcommand(name, description);
    cmd->add_option("case", t.case_file, "the case file")->required()->type_name("CASE.yaml");
    cmd->add_option("--set", t.overrides, "override a case key (key.path=value); repeatable, applied in order")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);  // so that a case file after it stays the case file
    cmd->add_flag_callback(
        "--quiet", [&c] { c.run.progress = false; }, "no progress line on stderr (run prints one)");
    if (!writes) return cmd;
    cmd->add_option("--out", t.out_dir, "the output folder (required), absent or empty")->type_name("DIR");
    cmd->add_option_function<std::string>(
           "--threads", [&t](const std::string& v) { t.threads = whole_number(v, "--threads", 1024); },
           "OpenMP threads of each run, 1 to 1024; default OMP_NUM_THREADS")
        ->type_name("N");
    cmd->add_flag("--overwrite", t.overwrite, "write into a folder that is not empty");
    return cmd;
  };
  CLI::App* run = command("run", "run a case into --out", c.run, true);
  run->add_flag("--resume", c.run.resume, "continue the unfinished run in --out from its checkpoint");
  run->add_flag("--profile", c.run.profile, "time every stage of every step (stderr and summary.json)");
  command("check", "check a case and print it resolved, without running it", c.run, false);
  CLI::App* sweep = command("sweep", "run every combination of the --vary values, into --out/vNNN", c.sweep, true);
  sweep
      ->add_option_function<std::vector<std::string>>(
          "--vary",
          [&c](const std::vector<std::string>& vs) {
            for (const auto& v : vs) c.sweep.vary.push_back(parse_vary(v));  // scene::InputError
          },
          "the values of one key (at least one --vary); repeatable")
      ->type_name("KEY=V1,V2,...")
      ->allow_extra_args(false);
  CLI::App* study = command("study", "what accuracy costs: one setting at a time moved, into --out/vNNN", c.sweep, true);
  study
      ->add_option_function<std::string>(
          "--seeds",
          [&c](const std::string& v) {
            try {
              c.sweep.seeds = parse_vary("seed=" + v).second;
            } catch (const scene::InputError&) {
              throw CLI::ValidationError("--seeds needs a list of rubble seeds, e.g. --seeds 1,2,3");
            }
          },
          "repeat the study on each of these rubble seeds")
      ->type_name("S1,S2,...");
  for (CLI::App* cmd : {sweep, study})
    cmd->add_option_function<std::string>(
           "--jobs", [&c](const std::string& v) { c.sweep.jobs = whole_number(v, "--jobs", 256); },
           "variants run at once, 1 to 256; default 1")
        ->type_name("N");
  app.add_subcommand("keys", "print the reference of every case key (markdown, docs/case-keys.md)");

  std::string error;
  try {
    app.parse(argc, argv);
    const auto chosen = app.get_subcommands();
    c.command = chosen.empty() ? "" : chosen[0]->get_name();
    error = leftover(app, chosen.empty() ? nullptr : chosen[0]);
    if (error.empty()) error = missing_or_conflicting(c);
  } catch (const CLI::Success& e) {  // --help, --version
    c.exit_code = app.exit(e);
    return c;
  } catch (const CLI::RequiredError&) {  // the case file is all CLI11 is told is required
    error = "no case file given";
  } catch (const CLI::ParseError& e) {
    error = e.what();
  } catch (const scene::InputError& e) {
    error = e.what();
  }
  if (!error.empty()) {
    const auto chosen = app.get_subcommands();
    std::cerr << "periship: " << error << "\nperiship " << (chosen.empty() ? "" : chosen[0]->get_name() + " ")
              << "--help lists the options\n";
    c.exit_code = 2;
  } else if (c.command.empty()) {
    std::cout << app.help();
    c.exit_code = 2;
  }
  return c;
}

}  // namespace periship::cli
