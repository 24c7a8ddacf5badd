// results.xdmf as ParaView reads it: tests/run/paraview_results_xdmf.py opens two coupled
// runs' results.xdmf with ParaView's Xdmf3 readers and checks every time step against
// results.h5 (the hull at its pose, the ice points and their fields). Skipped where ParaView's
// Python (Debian's python3-paraview) is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "cli_support.hpp"

using namespace periship::test;

namespace {

bool paraview_python_present() { return std::system("/usr/bin/python3 -c 'import paraview.simple, h5py' > /dev/null 2>&1") == 0; }

}  // namespace

TEST(ParaView, OpensACoupledRunWithTheHullBesideTheIceAtEveryTimeStep) {
  if (!paraview_python_present()) GTEST_SKIP() << "ParaView's Python (python3-paraview) is not installed";
  // An impact with the hull in contact at some of the snapshots (a flat bow, upright), and a
  // free Wigley hull that pitches and rolls as it strikes a floe.
  const auto impact = fresh_dir("paraview_impact"), free = fresh_dir("paraview_free");
  Outcome o = run_periship("run " + source_path("cases/coupling/floe_impact.yaml") + " --out " + impact.string() +
                           " --quiet --set output.snapshots=9");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  o = run_periship("run " + source_path("cases/coupling/bow_pushes_floe.yaml") + " --out " + free.string() +
                   " --quiet --set ship.mode=thrust --set ship.thrust=2kN --set ship.dofs=all"
                   " --set solver.end_time=0.5s --set output.snapshots=3");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string cmd = "/usr/bin/python3 " + source_path("tests/run/paraview_results_xdmf.py") + " " + impact.string() + " " +
                          free.string() + " 2>&1";
  Outcome check;
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buf[4096];
  while (fgets(buf, sizeof buf, pipe)) check.output += buf;
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << check.output;
  EXPECT_NE(check.output.find("9 time steps checked"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("3 time steps checked"), std::string::npos) << check.output;
}
