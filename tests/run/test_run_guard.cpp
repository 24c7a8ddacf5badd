// The run guard: a run driven unstable (a step 4x the stable one) stops with exit code 3, says
// what, where and when, and leaves the last good state in results.h5.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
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
  EXPECT_FALSE(fs::exists(out / "summary.json"));                       // no figures from a failed run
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

TEST(RunGuard, EnergyGrowingBeyondTheWorkPutInStopsTheRunBeforeAnyPointIsFast) {
  // 2.2x the stable step: the run grows unstable slowly; the energy balance (kinetic + elastic
  // + fracture against the loader's work) catches it while every point is still far below the
  // speed limit, as the message shows.
  const auto out = fresh_dir("energy_growth");
  const Outcome o = run_periship("run " + source_path("cases/calibration/compression.yaml") + " --out " + out.string() +
                                 " --quiet --set solver.time_step=6e-6 --set solver.end_time=3e-3");
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_NE(o.output.find("the total energy grew by"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("energy_growth_limit"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("the fastest point is point "), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("last good state"), std::string::npos) << o.output;
  // With the energy check off (solver.energy_growth_limit: 0) nothing else stops this run: no
  // point gets fast enough for the speed check, broken bonds soak the energy up, and it ends
  // "normally" with energy from nowhere: what the energy check is there to refuse.
  const auto off = fresh_dir("energy_growth_off");
  const Outcome o2 = run_periship("run " + source_path("cases/calibration/compression.yaml") + " --out " + off.string() +
                                  " --quiet --set solver.time_step=6e-6 --set solver.end_time=3e-3 "
                                  "--set solver.energy_growth_limit=0");
  ASSERT_EQ(o2.exit_code, 0) << o2.output;
  // measured 8.87 J from 1.2e-5 J of work (7.6e5 times it), against 0.049 times it in the
  // healthy run below: 100 lies orders of magnitude from both.
  EXPECT_GT(summary_value(off, "energy_growth_J"), 100.0 * std::abs(summary_value(off, "boundary_work_J")));
}

TEST(RunGuard, AHealthyRunWithFractureStaysWellInsideTheEnergyBalance) {
  // The compression test at 0.2 m/s breaks bonds and ends in a brittle collapse; its energy
  // (kinetic + elastic + fracture) stays within 10 % of the loader's work, against the guard's
  // 50 %. Measured 4.93 %: the collapse's fracture term depends on the step (2.4 % at a 1.3 %
  // shorter one), not on round-off (a 1e-7 change of the step moves it by 1e-5 of itself).
  const auto out = fresh_dir("energy_healthy");
  const Outcome o = run_periship("run " + source_path("cases/calibration/compression.yaml") + " --out " + out.string() +
                                 " --quiet --set conditions[1].velocity=[0,0,-0.2] --set conditions[1].ramp_time=0.5ms");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double work = summary_value(out, "boundary_work_J"), growth = summary_value(out, "energy_growth_J");
  EXPECT_GT(work, 1.0);                      // measured 7.27 J: the run did load the specimen
  EXPECT_LT(std::abs(growth), 0.10 * work);  // 2x the measured 4.93 %, for that step dependence
}
