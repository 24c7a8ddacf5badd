// Bad input writes nothing: `periship run BAD.yaml --out DIR` exits 2 and leaves DIR as it was:
// absent when it was absent, and an earlier run's results untouched even with --overwrite.
// Errors found while reading, while building the model (points) and in a hull file alike.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "run/cli_support.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

namespace {

const char* kGood = R"(name: tiny
bodies:
  - name: cube
    shape: box
    min: [0, 0, 0]
    max: [20 mm, 20 mm, 20 mm]
    spacing: 5 mm
regions:
  - name: base
    min: [0, 0, 0]
    max: [20 mm, 20 mm, 5 mm]
conditions:
  - region: base
    kind: fixed
solver:
  steps: 3
output:
  snapshots: 2
)";

// Every file of a folder with its size and contents, to compare before and after.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    files[fs::relative(e.path(), dir).string()] = ss.str();
  }
  return files;
}

struct Bad {
  std::string name, args;  // --set arguments that break kGood
};
const Bad kBad[] = {
    {"read_time", "--set bodies[0].spacing=50mm"},                                // thicker than the box
    {"unknown_key", "--set solver.safty_factor=0.5"},                             // a typo
    {"build_time", "--set regions[0].min=[1,1,1] --set regions[0].max=[2,2,2]"},  // region holds no point
    {"end_time", "--set solver.steps=0 --set solver.end_time=1ns"},               // shorter than the stable step
    {"hull_file", "--set ship.hull.kind=file --set ship.hull.path=missing.stl --set ship.draft=1mm --set ship.speed=0"},
    {"checkpoint_every", "--set output.checkpoint_every=-5"},            // negative
    {"checkpoint_every_fraction", "--set output.checkpoint_every=2.5"},  // not a whole number of steps
};

}  // namespace

TEST(NothingWritten, BadInputLeavesAnAbsentFolderAbsent) {
  const fs::path file = write_case("good", kGood);
  for (const Bad& b : kBad) {
    const fs::path out = fresh_dir("nw_absent_" + b.name);
    const Outcome o = run_periship("run " + file.string() + " --out " + out.string() + " --quiet " + b.args);
    EXPECT_EQ(o.exit_code, 2) << b.name << ": " << o.output;
    EXPECT_FALSE(fs::exists(out)) << b.name;
  }
}

TEST(NothingWritten, BadInputLeavesAnEarlierRunIntactEvenWithOverwrite) {
  const fs::path file = write_case("good", kGood);
  const fs::path out = fresh_dir("nw_earlier");
  const Outcome first = run_periship("run " + file.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto before = snapshot(out);
  ASSERT_EQ(before.count("summary.json"), 1u);
  for (const Bad& b : kBad) {
    const Outcome o = run_periship("run " + file.string() + " --out " + out.string() + " --quiet --overwrite " + b.args);
    EXPECT_EQ(o.exit_code, 2) << b.name << ": " << o.output;
    EXPECT_EQ(snapshot(out), before) << b.name << ": the earlier run's files changed";
  }
}
