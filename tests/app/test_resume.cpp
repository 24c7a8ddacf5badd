// Nothing lost (issue 8): a run killed with SIGKILL at any moment and continued with --resume
// ends bitwise where an uninterrupted run ends (every dataset of results.h5, and the figures of
// summary.json), also on another thread count; results.h5 stays readable after the kill; and
// --resume refuses what it cannot continue (exit 2).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "cli_support.hpp"
#include "h5_compare.hpp"

extern char** environ;

using namespace periship::test;
namespace fs = std::filesystem;

namespace {

// A coupled run (ship in rubble, ice-ice contact, water) of 0.8 s with the bow at the field's
// edge from the start, so hull contact and fracture happen on both sides of the kill;
// checkpointed every 0.2 s of wall time. About 2 s of wall time on 2 threads: the later kill
// comes 0.7 s after the first checkpoint (0.4 s of it did not always leave room for that).
const std::string kCoupled = source_path("cases/coupling/rubble_transit.yaml") +
                             " --quiet --set solver.end_time=0.8s --set bodies[0].channel.x_min=5.0m"
                             " --set output.checkpoint_interval=0.2s";
// An ice-only Verlet run with fracture (the compression test at 0.2 m/s).
const std::string kVerlet = source_path("cases/calibration/compression.yaml") +
                            " --quiet --set conditions[1].velocity=[0,0,-0.2] --set conditions[1].ramp_time=0.5ms"
                            " --set solver.end_time=4ms --set output.checkpoint_interval=0.2s";

// Starts `periship run CASE --out DIR`, waits until it has written its first checkpoint, lets
// it run `after` longer and kills it with SIGKILL. Returns false if it finished first.
bool run_and_kill(const std::string& case_args, const fs::path& dir, std::chrono::milliseconds after) {
  const std::string cmd = std::string("exec ") + PERISHIP_BINARY + " run " + case_args + " --out " + dir.string() +
                          " --threads 2 > /dev/null 2>&1";
  pid_t pid = 0;
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return false;
  int status = 0;
  while (!fs::exists(dir / "checkpoint.h5")) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(after);
  const bool running = waitpid(pid, &status, WNOHANG) == 0;
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return running;
}

// summary.json without what depends on the wall and CPU clocks and the thread count.
std::string figures_of(const fs::path& dir) {
  std::istringstream in(summary_text(dir));
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("wall_time_s") == std::string::npos && line.find("cpu_time_s") == std::string::npos &&
        line.find("_per_s\"") == std::string::npos &&
        line.find("\"threads\"") == std::string::npos && line.find("resumed_at_step") == std::string::npos &&
        line.find("peak_process_bytes") == std::string::npos)
      out += line.substr(0, line.find_last_not_of(',') + 1) + "\n";  // the dropped line may have been last
  return out;
}

void expect_same_results(const fs::path& a, const fs::path& b) {
  const H5Contents ra = read_all_datasets((a / "results.h5").string()), rb = read_all_datasets((b / "results.h5").string());
  ASSERT_FALSE(ra.empty());
  ASSERT_EQ(ra.size(), rb.size());
  for (const auto& [name, values] : ra) {
    ASSERT_TRUE(rb.count(name)) << name;
    // Bitwise: == on doubles (no NaN in these results).
    EXPECT_TRUE(values == rb.at(name)) << name << " differs";
  }
  EXPECT_EQ(figures_of(a), figures_of(b));
}

}  // namespace

TEST(Resume, AKilledCoupledRunResumesToBitwiseTheUninterruptedResult) {
  const auto reference = fresh_dir("resume_coupled_ref");
  ASSERT_EQ(run_periship("run " + kCoupled + " --out " + reference.string() + " --threads 2").exit_code, 0);
  EXPECT_FALSE(fs::exists(reference / "checkpoint.h5")) << "a complete run leaves no checkpoint";
  // Killed right after its first checkpoint and at a later moment; resumed on 1 thread.
  for (const int after_ms : {0, 700}) {
    const auto dir = fresh_dir("resume_coupled_" + std::to_string(after_ms));
    ASSERT_TRUE(run_and_kill(kCoupled, dir, std::chrono::milliseconds(after_ms))) << "finished before the kill";
    EXPECT_FALSE(fs::exists(dir / "summary.json"));
    EXPECT_FALSE(read_all_datasets((dir / "results.h5").string()).empty()) << "results.h5 readable after kill -9";
    const Outcome o = run_periship("run " + kCoupled + " --out " + dir.string() + " --resume --threads 1");
    ASSERT_EQ(o.exit_code, 0) << o.output;
    EXPECT_NE(o.output.find("resumed at step"), std::string::npos) << o.output;
    expect_same_results(reference, dir);
  }
  EXPECT_GT(summary_value(reference, "damage_fraction"), 0.0) << "the run must include hull contact and fracture";
}

TEST(Resume, AKilledRunWithSleepingFloesResumesToBitwiseTheUninterruptedResult) {
  // The rigid bodies, the decisions' counters and the reset bond lengths are in the checkpoint.
  const std::string sleeping = kCoupled + " --set sleeping.enabled=true --set sleeping.check_every=20";
  const auto reference = fresh_dir("resume_sleep_ref");
  ASSERT_EQ(run_periship("run " + sleeping + " --out " + reference.string() + " --threads 2").exit_code, 0);
  const auto dir = fresh_dir("resume_sleep");
  // Killed right after its first checkpoint: with floes asleep the run is fast, and 700 ms
  // later it can already have finished on an idle machine.
  ASSERT_TRUE(run_and_kill(sleeping, dir, std::chrono::milliseconds(0))) << "finished before the kill";
  const Outcome o = run_periship("run " + sleeping + " --out " + dir.string() + " --resume --threads 1");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  expect_same_results(reference, dir);
  EXPECT_GE(summary_value(reference, "sleeps"), 1.0);
  EXPECT_GE(summary_value(reference, "wakes"), 1.0) << "a woken floe's reset lengths must be part of it";
}

TEST(Resume, AKilledIceRunWithFractureResumesToBitwiseTheUninterruptedResult) {
  const auto reference = fresh_dir("resume_verlet_ref");
  ASSERT_EQ(run_periship("run " + kVerlet + " --out " + reference.string()).exit_code, 0);
  const auto dir = fresh_dir("resume_verlet");
  ASSERT_TRUE(run_and_kill(kVerlet, dir, std::chrono::milliseconds(300))) << "finished before the kill";
  const Outcome o = run_periship("run " + kVerlet + " --out " + dir.string() + " --resume");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_GT(summary_value(dir, "resumed_at_step"), 0.0);
  EXPECT_GT(summary_value(dir, "damage_fraction"), 0.0) << "the resumed part must include fracture to test it";
  expect_same_results(reference, dir);
}

TEST(Resume, RefusesWhatItCannotContinue) {
  const auto dir = fresh_dir("resume_refusals");
  // Nothing there.
  Outcome o = run_periship("run " + kVerlet + " --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("no run to resume"), std::string::npos) << o.output;
  // Another case's checkpoint: refused, naming the first line that differs, and left intact.
  ASSERT_TRUE(run_and_kill(kVerlet, dir, std::chrono::milliseconds(0)));
  const auto before = read_all_datasets((dir / "checkpoint.h5").string());
  o = run_periship("run " + kVerlet + " --set material.youngs_modulus=2GPa --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("another case"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("youngs_modulus"), std::string::npos) << o.output;
  EXPECT_TRUE(before == read_all_datasets((dir / "checkpoint.h5").string()));
  // A checkpoint of a build before the sliced bond layout (no bond_slice_width): refused, and
  // left as it was.
  {
    const hid_t file = H5Fopen((dir / "checkpoint.h5").string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Ldelete(file, "bond_slice_width", H5P_DEFAULT), 0);
    H5Fclose(file);
  }
  const auto older = read_all_datasets((dir / "checkpoint.h5").string());
  o = run_periship("run " + kVerlet + " --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("older build"), std::string::npos) << o.output;
  EXPECT_TRUE(older == read_all_datasets((dir / "checkpoint.h5").string()));
  fs::remove(dir / "checkpoint.h5");
  // Finished: nothing to resume, and the results stay.
  ASSERT_EQ(run_periship("run " + kVerlet + " --out " + dir.string() + " --resume").exit_code, 0);
  o = run_periship("run " + kVerlet + " --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("is complete"), std::string::npos) << o.output;
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  // --resume with --overwrite is a contradiction.
  EXPECT_EQ(run_periship("run " + kVerlet + " --out " + dir.string() + " --resume --overwrite").exit_code, 2);
}

TEST(Resume, ARunKilledBeforeItsFirstCheckpointStartsAgainFromTheTop) {
  const auto reference = fresh_dir("resume_top_ref");
  const std::string no_checkpoints = kVerlet + " --set output.checkpoint_interval=0";
  ASSERT_EQ(run_periship("run " + no_checkpoints + " --out " + reference.string()).exit_code, 0);
  const auto dir = fresh_dir("resume_top");
  // A run that got as far as writing its case and some results, then died.
  fs::create_directories(dir);
  fs::copy_file(reference / "case.resolved.yaml", dir / "case.resolved.yaml");
  fs::copy_file(reference / "results.h5", dir / "results.h5");
  const Outcome o = run_periship("run " + no_checkpoints + " --out " + dir.string() + " --resume");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("starts again from the beginning"), std::string::npos) << o.output;
  expect_same_results(reference, dir);
}
