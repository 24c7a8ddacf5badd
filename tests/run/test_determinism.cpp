// Runs are deterministic: the same coupled case (ship, rubble with ice-ice contact, water,
// fracture), with and without sleeping floes, writes bitwise the same results.h5 on 1, 2 and
// 3 threads (3 on 2 cores splits the points otherwise than 2), and a second run on 2 threads
// repeats the first.
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "cli_support.hpp"
#include "h5_compare.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

namespace {

const std::string kCoupled = "run " + source_path("cases/coupling/rubble_transit.yaml") +
                             " --quiet --set solver.end_time=0.3s --set bodies[0].channel.x_min=5.0m";

// Runs ARGS once per thread count (into NAME_<k>) and requires every dataset of results.h5
// bitwise equal to the first run's. Returns the first run's folder.
fs::path expect_bitwise_same_on(const std::string& args, const std::string& name, std::initializer_list<int> threads) {
  fs::path first;
  H5Contents a;
  int k = 0;
  for (const int n : threads) {
    const auto dir = fresh_dir(name + "_" + std::to_string(k++));
    const Outcome o = run_periship(args + " --out " + dir.string() + " --threads " + std::to_string(n));
    EXPECT_EQ(o.exit_code, 0) << o.output;
    const H5Contents b = read_all_datasets((dir / "results.h5").string());
    if (first.empty()) {
      first = dir;
      a = b;
      EXPECT_FALSE(a.empty());
      continue;
    }
    EXPECT_EQ(a.size(), b.size()) << n << " threads";
    for (const auto& [dataset, values] : a) {
      const auto it = b.find(dataset);
      EXPECT_TRUE(it != b.end() && values == it->second) << dataset << " differs on " << n << " threads";
    }
  }
  return first;
}

}  // namespace

TEST(Determinism, ACoupledRunIsBitwiseTheSameOnOneTwoAndThreeThreadsAndWhenRepeated) {
  const fs::path one = expect_bitwise_same_on(kCoupled, "det", {1, 2, 3, 2});
  EXPECT_GT(summary_value(one, "damage_fraction"), 0.0) << "contact and fracture must be part of it";
}

TEST(Determinism, ARunWithSleepingFloesIsBitwiseTheSameOnOneTwoAndThreeThreads) {
  const fs::path one = expect_bitwise_same_on(kCoupled + " --set sleeping.enabled=true --set sleeping.check_every=20",
                                              "det_sleep", {1, 2, 3});
  EXPECT_GE(summary_value(one, "sleeps"), 1.0);
}

TEST(Determinism, ARunWithRigidTouchingFloesIsBitwiseTheSameOnOneTwoAndThreeThreads) {
  // To 0.6 s: the first floe turns rigid at 0.43 s (measured).
  const fs::path one = expect_bitwise_same_on(kCoupled +
                                                  " --set solver.end_time=0.6s --set bodies[0].concentration=0.9"
                                                  " --set sleeping.enabled=true --set sleeping.check_every=20"
                                                  " --set sleeping.rigid_touching=true",
                                              "det_rigid", {1, 2, 3});
  EXPECT_GE(summary_value(one, "rigid_turns"), 1.0);
}
