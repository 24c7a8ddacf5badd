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
  EXPECT_GT(summary_value(off, "energy_growth_J"), 100.0 * std::abs(summary_value(off, "boundary_work_J")));
}

TEST(RunGuard, AHealthyRunWithFractureStaysWellInsideTheEnergyBalance) {
  // The compression test at 0.2 m/s breaks bonds and ends in a brittle collapse; its energy
  // (kinetic + elastic + fracture) stays within 10 % of the loader's work (measured 4.9 %,
  // the fracture term being first order in dt), against the guard's 50 %.
  const auto out = fresh_dir("energy_healthy");
  const Outcome o = run_periship("run " + source_path("cases/calibration/compression.yaml") + " --out " + out.string() +
                                 " --quiet --set conditions[1].velocity=[0,0,-0.2] --set conditions[1].ramp_time=0.5ms");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double work = summary_value(out, "boundary_work_J"), growth = summary_value(out, "energy_growth_J");
  EXPECT_GT(work, 1.0);
  EXPECT_LT(std::abs(growth), 0.10 * work);
}
