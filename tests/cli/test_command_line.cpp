// The command line: what each option fills (read in process), what --help and --version print
// and how bad arguments are refused (through the binary). The oracles are the option table of
// docs/user-guide.md and the version in CMakeLists.txt.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli/command_line.hpp"
#include "run/cli_support.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

namespace {

periship::cli::CommandLine read(std::vector<std::string> args) {
  args.insert(args.begin(), "periship");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  return periship::cli::read_command_line(static_cast<int>(argv.size()), argv.data(), "periship test");
}

// Each command's options (docs/user-guide.md, "The command line").
const std::map<std::string, std::set<std::string>>& options_of() {
  static const std::map<std::string, std::set<std::string>> m = {
      {"run", {"--out", "--set", "--threads", "--overwrite", "--resume", "--profile", "--quiet"}},
      {"check", {"--set", "--quiet"}},
      {"sweep", {"--out", "--set", "--threads", "--overwrite", "--quiet", "--vary", "--jobs"}},
      {"study", {"--out", "--set", "--threads", "--overwrite", "--quiet", "--seeds", "--jobs"}},
      {"keys", {}}};
  return m;
}

// The option lines of a help text ("  --out DIR   the output folder ..."): option -> description.
std::map<std::string, std::string> option_lines(const std::string& help) {
  static const std::regex line(R"(^  (--[a-z]+)((?: [^ ]+)*) {2,}(\S.*)$)");
  std::map<std::string, std::string> out;
  std::istringstream in(help);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_match(l, m, line)) out[m[1]] = m[3];
  }
  return out;
}

}  // namespace

TEST(CommandLine, EachOptionFillsItsField) {
  auto c = read({"run", "--set", "a.b=1", "case.yaml", "--set", "c=[0,0,1]", "--out", "d1", "--out", "d2", "--threads", "3",
                 "--quiet", "--profile", "--resume"});
  ASSERT_FALSE(c.exit_code);
  EXPECT_EQ(c.command, "run");
  EXPECT_EQ(c.run.case_file, "case.yaml");  // --set takes one value: the case file after it stays the case file
  EXPECT_EQ(c.run.overrides, (std::vector<std::string>{"a.b=1", "c=[0,0,1]"}));
  EXPECT_EQ(c.run.out_dir, "d2");  // a repeated option: the last
  EXPECT_EQ(c.run.threads, 3);
  EXPECT_FALSE(c.run.progress);
  EXPECT_TRUE(c.run.profile);
  EXPECT_TRUE(c.run.resume);
  EXPECT_FALSE(c.run.overwrite);

  c = read({"sweep", "case.yaml", "--vary", "ship.speed=0.5,1", "--vary", "conditions[1].velocity=[0,0,-0.1],[0,0,-0.2]", "--out",
            "d", "--jobs", "4", "--threads", "2", "--overwrite", "--set", "x=1"});
  ASSERT_FALSE(c.exit_code);
  EXPECT_EQ(c.command, "sweep");
  EXPECT_EQ(c.sweep.case_file, "case.yaml");
  EXPECT_EQ(c.sweep.out_dir, "d");
  ASSERT_EQ(c.sweep.vary.size(), 2u);
  EXPECT_EQ(c.sweep.vary[0].first, "ship.speed");
  EXPECT_EQ(c.sweep.vary[0].second, (std::vector<std::string>{"0.5", "1"}));
  EXPECT_EQ(c.sweep.vary[1].first, "conditions[1].velocity");
  EXPECT_EQ(c.sweep.vary[1].second, (std::vector<std::string>{"[0,0,-0.1]", "[0,0,-0.2]"}));
  EXPECT_EQ(c.sweep.jobs, 4);
  EXPECT_EQ(c.sweep.threads, 2);
  EXPECT_TRUE(c.sweep.overwrite);
  EXPECT_EQ(c.sweep.overrides, (std::vector<std::string>{"x=1"}));

  c = read({"study", "case.yaml", "--out", "d", "--seeds", "1,2,3"});
  ASSERT_FALSE(c.exit_code);
  EXPECT_EQ(c.sweep.seeds, (std::vector<std::string>{"1", "2", "3"}));

  c = read({"check", "case.yaml", "--set", "x=1"});
  ASSERT_FALSE(c.exit_code);
  EXPECT_EQ(c.command, "check");
  EXPECT_EQ(c.run.overrides, (std::vector<std::string>{"x=1"}));
}

TEST(CommandLine, ThreadsAndJobsAreWholeNumbersInTheirRanges) {
  // --threads 1 to 1024, --jobs 1 to 256, in base 10 (user guide); the bounds themselves are taken.
  EXPECT_EQ(read({"run", "c.yaml", "--out", "d", "--threads", "1024"}).run.threads, 1024);
  EXPECT_EQ(read({"run", "c.yaml", "--out", "d", "--threads", "1"}).run.threads, 1);
  EXPECT_EQ(read({"sweep", "c.yaml", "--out", "d", "--jobs", "256"}).sweep.jobs, 256);
  for (const char* bad : {"0", "1025", "-1", "2.5", "0x10", "four", ""})
    EXPECT_EQ(read({"run", "c.yaml", "--out", "d", "--threads", bad}).exit_code, 2) << bad;
  for (const char* bad : {"0", "257", "1.0"})
    EXPECT_EQ(read({"sweep", "c.yaml", "--out", "d", "--jobs", bad}).exit_code, 2) << bad;
}

TEST(CommandLine, HelpListsEachCommandsOwnOptionsWithADescription) {
  std::set<std::string> all;
  for (const auto& [command, options] : options_of()) all.insert(options.begin(), options.end());
  for (const auto& [command, options] : options_of()) {
    const Outcome o = run_periship(command + " --help");
    EXPECT_EQ(o.exit_code, 0) << command << "\n" << o.output;
    const auto listed = option_lines(o.output);
    for (const auto& opt : all) {
      if (options.count(opt)) {
        ASSERT_TRUE(listed.count(opt)) << command << " --help does not list " << opt << "\n" << o.output;
        EXPECT_GE(listed.at(opt).size(), 10u) << command << " " << opt << ": " << listed.at(opt);
      } else {
        EXPECT_FALSE(listed.count(opt)) << command << " --help lists " << opt << ", an option of another command";
      }
    }
    if (command != "keys") {
      EXPECT_NE(o.output.find("CASE.yaml REQUIRED"), std::string::npos) << o.output;
    }
  }
  const Outcome top = run_periship("--help");
  EXPECT_EQ(top.exit_code, 0);
  for (const auto& [command, options] : options_of())
    EXPECT_TRUE(std::regex_search(top.output, std::regex("\n  " + command + " +\\S"))) << command << "\n" << top.output;
  const Outcome none = run_periship("");  // no command: the help, but exit 2
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.output, top.output);
}

TEST(CommandLine, VersionIsTheProjectsAndNamesTheCommit) {
  std::ifstream cmake(source_path("CMakeLists.txt"));
  const std::string text{std::istreambuf_iterator<char>(cmake), std::istreambuf_iterator<char>()};
  std::smatch project;
  ASSERT_TRUE(std::regex_search(text, project, std::regex(R"(project\(periship VERSION ([0-9.]+))")));
  const Outcome o = run_periship("--version");
  EXPECT_EQ(o.exit_code, 0) << o.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_match(o.output, m, std::regex(R"(periship (\S+) \(commit ([0-9a-f]{7,40}|unknown)\)\n)"))) << o.output;
  EXPECT_EQ(m[1], project[1].str());
  // From a git checkout the commit is one of the repository's (the one the build was configured
  // at, which need not be the newest).
  const bool git = fs::exists(source_path(".git")) && std::system("git --version > /dev/null 2>&1") == 0;
  if (git) {
    ASSERT_NE(m[2], "unknown");
    const std::string verify = "git -C " + source_path("") + " cat-file -e " + m[2].str() + "^{commit} 2>/dev/null";
    EXPECT_EQ(std::system(verify.c_str()), 0) << m[2];
  }
}

TEST(CommandLine, BadArgumentsExit2NamingTheOption) {
  const std::string file = write_case("cli_args", "name: tiny\nsolver:\n  steps: 1\n").string();
  const auto out = fresh_dir("cli_args_out");
  const std::pair<std::string, std::string> cases[] = {
      {"run " + file + " --out " + out.string() + " --frobnicate 3", "unknown option '--frobnicate'"},
      {"check " + file + " --resume", "unknown option '--resume'"},  // run's option
      {"check " + file + " --out " + out.string(), "unknown option '--out'"},
      {"run " + file + " --out " + out.string() + " --vary a=1,2", "unknown option '--vary'"},
      {"study " + file + " --out " + out.string() + " --vary a=1,2", "unknown option '--vary'"},
      {"sweep " + file + " --out " + out.string() + " --seeds 1,2", "unknown option '--seeds'"},
      {"run " + file + " " + file + " --out " + out.string(), "more than one case file given ('" + file + "')"},
      {"run " + file + " --out " + out.string() + " --threads four", "--threads needs a whole number >= 1"},
      {"run " + file + " --out " + out.string() + " --threads 1025", "--threads needs a whole number >= 1"},
      {"sweep " + file + " --out " + out.string() + " --vary a=1,2 --jobs 0", "--jobs needs a whole number >= 1"},
      {"study " + file + " --out " + out.string() + " --seeds 1,,2", "--seeds needs a list of rubble seeds"},
      {"sweep " + file + " --out " + out.string() + " --vary a=", "--vary a=: use --vary key.path=value1,value2,..."},
      {"run " + file + " --out", "--out"},
      {"run " + file + " --out " + out.string() + " --resume --overwrite",
       "--resume continues the run in --out; it cannot be combined with --overwrite"},
      {"sweep " + file + " --vary a=1,2", "sweep needs --out DIR"},
      {"study " + file, "study needs --out DIR"},
      {"keys extra", "keys takes no arguments ('extra')"}};
  for (const auto& [args, message] : cases) {
    const Outcome o = run_periship(args);
    EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.output;
    EXPECT_NE(o.output.find("periship: " + message), std::string::npos) << args << "\n" << o.output;
  }
  EXPECT_FALSE(fs::exists(out));
}
