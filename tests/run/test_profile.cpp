// periship run --profile: per-stage wall time on stderr and in summary.json; the stages a scene
// does not call for are not in the pipeline at all, so they have no row.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"

using namespace periship::test;

namespace {
// The "seconds" of a stage's row in summary.json's profile; NaN if the row is absent.
double stage_seconds(const periship::io::Json& summary, const std::string& stage) {
  const auto profile = summary.find("profile");
  if (profile == summary.end() || !profile->contains(stage)) return NAN;
  return profile->at(stage).at("seconds").get<double>();
}
const char* const kCoupledStages[] = {"bonds and fracture", "ice-ice contact", "ship-ice contact", "water",
                                      "integration",        "ship (Bullet)",   "ledger",           "guard and output"};
}  // namespace

TEST(Profile, AnIceOnlyRunTimesOnlyTheStagesItHas) {
  const auto dir = fresh_dir("profile_ice");
  const Outcome o = run_periship("run " + source_path("cases/calibration/compression.yaml") + " --out " + dir.string() +
                                 " --quiet --profile --set solver.end_time=0.2ms");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("profile over"), std::string::npos) << o.output;
  const periship::io::Json s = summary_json(dir);
  EXPECT_FALSE(std::isnan(stage_seconds(s, "bonds and fracture"))) << s;
  EXPECT_FALSE(std::isnan(stage_seconds(s, "integration")));
  for (const char* absent : {"water", "ice-ice contact", "ship-ice contact", "ship (Bullet)"})
    EXPECT_TRUE(std::isnan(stage_seconds(s, absent))) << absent << " in a compression test";
}

TEST(Profile, ACoupledRunTimesEveryStageOnceWithinTheWallTime) {
  const auto dir = fresh_dir("profile_coupled");
  const auto start = std::chrono::steady_clock::now();
  const Outcome o = run_periship("run " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + dir.string() +
                                 " --quiet --profile --set solver.end_time=0.05s");
  const double process_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const periship::io::Json s = summary_json(dir);
  double timed = 0.0;
  for (const char* stage : kCoupledStages) {
    const double t = stage_seconds(s, stage);
    ASSERT_FALSE(std::isnan(t)) << stage << " has no row";
    EXPECT_GE(t, 0.0) << stage;
    timed += t;
  }
  // A stage timed twice (a timer nested in another, or started twice) would make the timed
  // stages add up to more than the run's wall time (measured 95 % of it).
  const double wall = summary_value(dir, "wall_time_s");
  EXPECT_LE(timed, wall);
  // The run's own wall clock lies within the process's, measured from outside.
  EXPECT_LE(wall, process_wall);
  EXPECT_GT(wall, 0.0);
}

TEST(Profile, AStageTheCaseSwitchesOffLeavesThePipeline) {
  const auto dir = fresh_dir("profile_no_ice_ice");
  const Outcome o = run_periship("run " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + dir.string() +
                                 " --quiet --profile --set solver.end_time=0.02s --set contact.ice_ice=false");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const periship::io::Json s = summary_json(dir);
  EXPECT_TRUE(std::isnan(stage_seconds(s, "ice-ice contact"))) << s;
  for (const char* stage : kCoupledStages) {
    if (std::string(stage) == "ice-ice contact") continue;
    EXPECT_FALSE(std::isnan(stage_seconds(s, stage))) << stage;
  }
}
