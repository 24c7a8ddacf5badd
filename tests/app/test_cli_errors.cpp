// Bad input: exit code 2, a message naming file, line and key, and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_support.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

namespace {
const char* kMinimal = R"(name: tiny
bodies:
  - name: cube
    shape: box
    min: [0, 0, 0]
    max: [20 mm, 20 mm, 20 mm]
    spacing: 5 mm
solver:
  steps: 3
output:
  snapshots: 2
)";
}  // namespace

TEST(CliErrors, UnknownKeyNamesFileLineAndSuggestion) {
  std::string text = kMinimal;
  text.replace(text.find("solver:\n  steps: 3"), 18, "solver:\n  steps: 3\n  safty_factor: 0.5");
  const auto file = write_case("typo", text);
  const auto out = fresh_dir("typo");
  const Outcome o = run_periship("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find(file.string() + ":10: key 'solver.safty_factor'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("did you mean 'safety_factor'"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(out));  // nothing written
}

TEST(CliErrors, WrongUnitAndOutOfRangeAreRefused) {
  std::string text = kMinimal;
  text.replace(text.find("spacing: 5 mm"), 13, "spacing: 5 kg");
  Outcome o = run_periship("check " + write_case("unit", text).string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find(":7: key 'bodies[0].spacing'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("mass"), std::string::npos) << o.output;
  o = run_periship("check " + write_case("range", kMinimal).string() + " --set solver.safety_factor=1.5");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("--set solver.safety_factor=1.5"), std::string::npos) << o.output;
}

TEST(CliErrors, InconsistentKeysAreRefused) {
  std::string text = kMinimal;
  text.replace(text.find("spacing: 5 mm"), 13, "spacing: 50 mm");  // thicker than the box
  Outcome o = run_periship("check " + write_case("thin", text).string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("bodies[0].spacing"), std::string::npos) << o.output;
  text = kMinimal;
  text += "conditions:\n  - region: nowhere\n    kind: fixed\n";
  o = run_periship("check " + write_case("region", text).string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("no region named 'nowhere'"), std::string::npos) << o.output;
}

TEST(CliErrors, MissingFileAndBadArguments) {
  EXPECT_EQ(run_periship("run /nonexistent.yaml --out /tmp/x").exit_code, 2);
  EXPECT_EQ(run_periship("run").exit_code, 2);
  EXPECT_EQ(run_periship("frobnicate x.yaml").exit_code, 2);
  EXPECT_EQ(run_periship("run " + write_case("args", kMinimal).string()).exit_code, 2);  // no --out
  EXPECT_EQ(run_periship("run " + write_case("args", kMinimal).string() + " --out /tmp/y --threads 0").exit_code, 2);
}

TEST(CliRun, WritesOutputsAndRefusesToOverwrite) {
  const auto file = write_case("ok", kMinimal);
  const auto out = fresh_dir("ok");
  Outcome o = run_periship("run " + file.string() + " --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* f : {"summary.json", "results.h5", "results.xdmf", "case.resolved.yaml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto written = fs::last_write_time(out / "summary.json");
  o = run_periship("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("not empty"), std::string::npos) << o.output;
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), written);  // the earlier run is intact
  EXPECT_EQ(run_periship("run " + file.string() + " --out " + out.string() + " --overwrite").exit_code, 0);
  // The resolved case is itself a valid case that checks clean.
  EXPECT_EQ(run_periship("check " + (out / "case.resolved.yaml").string()).exit_code, 0);
}
