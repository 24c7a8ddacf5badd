// periship run --profile (issue 7): per-stage wall time on stderr and in summary.json; the
// stages a scene does not call for are not in the pipeline at all, so they have no row.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_support.hpp"

using namespace periship::test;

TEST(Profile, AnIceOnlyRunTimesOnlyTheStagesItHas) {
  const auto dir = fresh_dir("profile_ice");
  const Outcome o = run_periship("run " + source_path("cases/calibration/compression.yaml") + " --out " + dir.string() +
                                 " --quiet --profile --set solver.end_time=0.2ms");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("profile over"), std::string::npos) << o.output;
  const std::string s = summary_text(dir);
  EXPECT_NE(s.find("\"bonds and fracture\""), std::string::npos) << s;
  EXPECT_NE(s.find("\"integration\""), std::string::npos);
  for (const char* absent : {"\"water\"", "\"ice-ice contact\"", "\"ship-ice contact\"", "\"ship (Bullet)\""})
    EXPECT_EQ(s.find(absent), std::string::npos) << absent << " in a compression test";
}

TEST(Profile, ACoupledRunTimesEveryStageAndTheSharesAddUp) {
  const auto dir = fresh_dir("profile_coupled");
  const Outcome o = run_periship("run " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + dir.string() +
                                 " --quiet --profile --set solver.end_time=0.05s");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string s = summary_text(dir);
  double shares = 0.0;
  for (const char* stage : {"bonds and fracture", "ice-ice contact", "ship-ice contact", "water", "integration",
                            "ship (Bullet)", "ledger", "guard and output", "untimed"}) {
    const auto at = s.find("\"" + std::string(stage) + "\"");
    ASSERT_NE(at, std::string::npos) << stage;
    const auto share = s.find("\"share\":", at);
    shares += std::stod(s.substr(share + 8));
  }
  // Every stage plus the untimed rest is the whole wall time (the boundary-condition row,
  // empty here, rounds to 0).
  EXPECT_NEAR(shares, 1.0, 0.02);
}
