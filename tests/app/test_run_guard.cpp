// The run guard: a run driven unstable (a step 4x the stable one) stops with exit code 3, says
// what, where and when, and leaves the last good state in results.h5.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>

#include "cli_support.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

TEST(RunGuard, AnUnstableRunStopsWithExitCode3AndKeepsTheLastGoodState) {
  const auto out = fresh_dir("unstable");
  const Outcome o = run_periship("run " + source_path("cases/calibration/compression.yaml") + " --out " + out.string() +
                                 " --quiet --set solver.time_step=1e-5 --set solver.end_time=5e-3");
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_NE(o.output.find("numerically unstable at t = "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("point "), std::string::npos);
  EXPECT_NE(o.output.find(" of body 0"), std::string::npos);
  EXPECT_NE(o.output.find("last good state"), std::string::npos);
  EXPECT_NE(o.output.find("solver.safety_factor"), std::string::npos);  // what to do about it
  EXPECT_FALSE(fs::exists(out / "summary.json"));  // no figures from a failed run
  const hid_t f = H5Fopen((out / "results.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0) << "results.h5 stays readable";
  const hid_t g = H5Gopen2(f, "/snapshots", H5P_DEFAULT);
  ASSERT_GE(g, 0);
  hsize_t n = 0;
  H5Gget_num_objs(g, &n);
  EXPECT_GE(n, 2u);  // the first snapshot and the last good state
  H5Gclose(g);
  H5Fclose(f);
}
