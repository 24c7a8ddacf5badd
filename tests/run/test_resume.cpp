// Nothing lost: a run killed with SIGKILL and continued with --resume ends bitwise where an
// uninterrupted run ends (every dataset of results.h5, and the figures of summary.json), also
// on other thread counts and after a second kill; results.h5 stays readable after the kill;
// and --resume refuses what it cannot continue (exit 2). The runs checkpoint every N steps
// (output.checkpoint_every) and kill themselves right after a given step
// (PERISHIP_ABORT_AT_STEP), so every kill falls between the same two checkpoints on any
// machine.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "cli_support.hpp"
#include "h5_compare.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

namespace {

// A coupled run (ship in rubble, ice-ice contact, water) of 0.8 s, 13,502 steps, with the bow
// at the field's edge from the start, so hull contact and fracture happen on both sides of
// the kills. No wall-clock checkpoints: the killed runs add output.checkpoint_every.
const std::string kCoupled = source_path("cases/coupling/rubble_transit.yaml") +
                             " --quiet --set solver.end_time=0.8s --set bodies[0].channel.x_min=5.0m"
                             " --set output.checkpoint_interval=0";
// Its "coupled" history has a row at step 0, every 50 steps and at the last: step s (a
// multiple of 50) is row s / 50.
const std::int64_t kCoupledHistoryEvery = 50;
std::vector<double> coupled_history(const fs::path& dir, const std::string& column) {
  const H5Contents all = read_all_datasets((dir / "results.h5").string());
  const std::vector<double> v = all.count("history/coupled/" + column) ? all.at("history/coupled/" + column)
                                                                       : std::vector<double>{};
  const auto steps = static_cast<std::size_t>(summary_value(dir, "steps"));  // 13,502 here
  EXPECT_EQ(v.size(), steps / kCoupledHistoryEvery + 2) << column;
  return v;
}
// An ice-only Verlet run with fracture (the compression test at 0.2 m/s): 1,861 steps
// planned, stopped at step 1,400 once the load has halved after its peak (stop_after_drop);
// history every 20 steps, snapshots at steps 0, 372, 744, 1117 and where it stops.
const std::string kVerlet = source_path("cases/calibration/compression.yaml") +
                            " --quiet --set conditions[1].velocity=[0,0,-0.2] --set conditions[1].ramp_time=0.5ms"
                            " --set solver.end_time=4ms --set output.checkpoint_interval=0";
const std::string kVerletCheckpointed = kVerlet + " --set output.checkpoint_every=300";  // 300, 600, 900, 1200

std::string every(std::int64_t steps) { return " --set output.checkpoint_every=" + std::to_string(steps); }
std::string threads(int n) { return " --threads " + std::to_string(n); }

// `periship run ARGS --out DIR --threads N` with PERISHIP_ABORT_AT_STEP=STEP, which makes it
// kill itself with SIGKILL right after that step (after the step's checkpoint, if it has one).
// True if it died so. With --resume in ARGS it continues DIR first.
bool run_killed_after(std::int64_t step, const std::string& args, const fs::path& dir, int n) {
  const std::string cmd = "exec env PERISHIP_ABORT_AT_STEP=" + std::to_string(step) + " " + PERISHIP_BINARY + " run " + args +
                          " --out " + dir.string() + threads(n) + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());  // `exec`: the status is periship's own
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// Resumes DIR to the end on N threads and checks that it continued from step `from`.
void resume_from(std::int64_t from, const std::string& args, const fs::path& dir, int n) {
  const Outcome o = run_periship("run " + args + " --out " + dir.string() + " --resume" + threads(n));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("resumed at step " + std::to_string(from) + "\n"), std::string::npos) << o.output;
  EXPECT_EQ(summary_value(dir, "resumed_at_step"), static_cast<double>(from));
}

// `j` without the single values that depend on the wall and CPU clocks, the thread count and
// the process's allocations, at any depth: the times, the memory peak, the thread count, the
// two rates per wall second, and the memory the ice-ice list holds (a restored list holds its
// saved size, an uninterrupted one its largest build's).
void drop_clock_figures(periship::io::Json& j) {
  auto clock_dependent = [](const std::string& k) {
    const auto has = [&](const char* part) { return k.find(part) != std::string::npos; };
    return has("wall_time_s") || has("cpu_time_s") || has("peak_process_bytes") || has("resumed_at_step") || k == "threads" ||
           k == "bond_updates_per_s" || k == "points_steps_per_s" || k == "contact_list_bytes_per_point" ||
           k == "state_bytes_per_point";
  };
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();)
      if (!it->is_structured() && clock_dependent(it.key()))
        it = j.erase(it);
      else
        drop_clock_figures(*it++);
  } else if (j.is_array()) {
    for (auto& v : j) drop_clock_figures(v);
  }
}

periship::io::Json figures_of(const fs::path& dir) {
  periship::io::Json j = summary_json(dir);
  drop_clock_figures(j);
  return j;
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
  const periship::io::Json fa = figures_of(a), fb = figures_of(b);
  ASSERT_TRUE(fa.is_object());
  EXPECT_EQ(fa, fb) << periship::io::Json::diff(fa, fb).dump();
}

std::size_t differing_datasets(const fs::path& a, const fs::path& b) {
  const H5Contents ra = read_all_datasets((a / "results.h5").string()), rb = read_all_datasets((b / "results.h5").string());
  std::size_t n = 0;
  for (const auto& [name, values] : ra) n += !rb.count(name) || values != rb.at(name);
  return n;
}

// Adds `by` to the middle value of a dataset of doubles in an HDF5 file (for the points: one
// inside the specimen, away from the held and driven ends).
void add_to_middle(const fs::path& file, const char* dataset, double by) {
  const hid_t f = H5Fopen(file.string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0) << file;
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  ASSERT_GE(d, 0) << dataset;
  const hid_t space = H5Dget_space(d);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  ASSERT_FALSE(v.empty());
  ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  v[v.size() / 2] += by;
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

// What a killed run left: results.h5 readable, no summary.json, a checkpoint if it got that far.
H5Contents left_by_kill(const fs::path& dir) {
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  const H5Contents left = read_all_datasets((dir / "results.h5").string());
  EXPECT_FALSE(left.empty()) << "results.h5 readable after kill -9";
  return left;
}

std::size_t rows(const H5Contents& c, const std::string& dataset) { return c.count(dataset) ? c.at(dataset).size() : 0; }

// An uninterrupted run on 1 thread, made once per test process (ctest runs each test in its
// own) and shared by the tests of that process that compare with it.
const fs::path& uninterrupted(const std::string& name, const std::string& args) {
  static std::map<std::string, fs::path> done;
  if (!done.count(name)) {
    const auto dir = fresh_dir(name);
    const Outcome o = run_periship("run " + args + " --out " + dir.string() + threads(1));
    EXPECT_EQ(o.exit_code, 0) << o.output;
    EXPECT_FALSE(fs::exists(dir / "checkpoint.h5")) << "a complete run leaves no checkpoint";
    done[name] = dir;
  }
  return done.at(name);
}

// ARGS with a checkpoint every `at` steps, killed 100 steps past the first on 2 threads into
// NAME and resumed from it on 3; every result must be the uninterrupted run's (NAME_ref).
void expect_resumed_as_uninterrupted(const std::string& name, const std::string& args, std::int64_t at) {
  const fs::path& reference = uninterrupted(name + "_ref", args);
  const std::string checkpointed = args + every(at);
  const auto dir = fresh_dir(name);
  ASSERT_TRUE(run_killed_after(at + 100, checkpointed, dir, 2)) << "the run did not kill itself";
  left_by_kill(dir);
  resume_from(at, checkpointed, dir, 3);
  expect_same_results(reference, dir);
}

}  // namespace

TEST(Resume, ACoupledRunKilledTwiceResumesToBitwiseTheUninterruptedResult) {
  const fs::path& reference = uninterrupted("resume_coupled_ref", kCoupled);
  const std::string args = kCoupled + every(2500);  // checkpoints at 2500, 5000, 7500, 10000, 12500
  const auto dir = fresh_dir("resume_coupled");
  // Killed between the first two checkpoints on 2 threads; resumed on 3 and killed between
  // the next two, after the snapshot at step 6751; resumed to the end on 1.
  ASSERT_TRUE(run_killed_after(2600, args, dir, 2)) << "the run did not kill itself";
  left_by_kill(dir);
  ASSERT_TRUE(run_killed_after(6800, args + " --resume", dir, 3)) << "the resumed run did not kill itself";
  const H5Contents left = left_by_kill(dir);
  // The kill left rows and a snapshot past the checkpoint at 5000 (flushed with the snapshot):
  // the resumed run must cut them. The ice load has a row at step 0 and every step.
  EXPECT_GT(rows(left, "history/ice_load/time_s"), 5001u);
  EXPECT_TRUE(left.count("snapshots/000001/damage")) << "the snapshot at step 6751";
  resume_from(5000, args, dir, 1);
  expect_same_results(reference, dir);
  // The hull rides with the snapshots (cut back and written again with them, compared above),
  // and results.xdmf, rebuilt from the reopened file, is the uninterrupted run's.
  const H5Contents done = read_all_datasets((dir / "results.h5").string());
  EXPECT_TRUE(done.count("hull/vertices") && done.count("snapshots/000001/hull_position") &&
              done.count("snapshots/000002/hull_contact_force"));
  const auto text = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_NE(text(dir / "results.xdmf").find("/snapshots/000002/hull_position"), std::string::npos);
  EXPECT_EQ(text(reference / "results.xdmf"), text(dir / "results.xdmf"));
  // Fracture on both sides of the last resume.
  const std::vector<double> broken = coupled_history(reference, "broken_bond_fraction");
  ASSERT_GT(broken.size(), 5000 / kCoupledHistoryEvery);
  EXPECT_GT(broken[5000 / kCoupledHistoryEvery], 0.0);
  EXPECT_GT(broken.back(), broken[5000 / kCoupledHistoryEvery]);
}

TEST(Resume, AKilledRunWithSleepingFloesResumesToBitwiseTheUninterruptedResult) {
  // The rigid bodies, the decisions' counters and the reset bond lengths are in the checkpoint.
  const std::string sleeping = kCoupled + " --set sleeping.enabled=true --set sleeping.check_every=20";
  ASSERT_NO_FATAL_FAILURE(expect_resumed_as_uninterrupted("resume_sleep", sleeping, 4000));
  const fs::path& reference = uninterrupted("resume_sleep_ref", sleeping);
  EXPECT_GE(summary_value(reference, "sleeps"), 1.0);
  // At the checkpoint some floes sleep, and floes woke both before it (their reset bond
  // lengths are in it) and after it: the awake fraction rises on each side of step 4000
  // (measured: in the rows of steps 3900 and 12400).
  const std::vector<double> awake = coupled_history(reference, "awake_fraction");
  const std::size_t at = 4000 / kCoupledHistoryEvery;
  ASSERT_GT(awake.size(), at);
  EXPECT_LT(awake[at], 1.0);
  auto rises = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from + 1; k <= to; ++k)
      if (awake[k] > awake[k - 1]) return true;
    return false;
  };
  EXPECT_TRUE(rises(0, at)) << "a wake before the checkpoint";
  EXPECT_TRUE(rises(at, awake.size() - 1)) << "a wake after the checkpoint";
}

TEST(Resume, AKilledRunWithRigidTouchingFloesResumesToBitwiseTheUninterruptedResult) {
  // Which floes move every step, and the calm counters, are in the checkpoint too.
  const std::string rigid = kCoupled +
                            " --set bodies[0].concentration=0.9 --set sleeping.enabled=true --set sleeping.check_every=20"
                            " --set sleeping.rigid_touching=true";
  ASSERT_NO_FATAL_FAILURE(expect_resumed_as_uninterrupted("resume_rigid", rigid, 8000));
  const fs::path& reference = uninterrupted("resume_rigid_ref", rigid);
  // The first floe turns rigid at step 7250 (measured), so rigid floes move on both sides of
  // the checkpoint: fewer points deform than are awake.
  const std::vector<double> awake = coupled_history(reference, "awake_fraction");
  const std::vector<double> deforming = coupled_history(reference, "deforming_fraction");
  const std::size_t at = 8000 / kCoupledHistoryEvery;
  ASSERT_GT(deforming.size(), at + 1);
  EXPECT_LT(deforming[at], awake[at]);
  EXPECT_LT(deforming.back(), awake.back());
  // and pieces change state after it (measured: the deforming fraction rises at step 9750), so
  // the restored states and counters decide something.
  EXPECT_NE(deforming.back(), deforming[at]) << "a transition after the checkpoint";
}

TEST(Resume, AKilledRunWithFrictionResumesToBitwiseTheUninterruptedResult) {
  // The contacts' dissipated power at the checkpoint starts the next step's trapezoid rule:
  // it is in the checkpoint, and the summary's ledger (compared) would differ without it. At
  // step 11900 the bow touches floes (measured: steps 11867-11967) that slide on other floes.
  const std::string friction =
      kCoupled + " --set bodies[0].concentration=0.9 --set contact.hull_friction=0.05 --set contact.ice_friction=0.1";
  ASSERT_NO_FATAL_FAILURE(expect_resumed_as_uninterrupted("resume_friction", friction, 11900));
  EXPECT_LT(summary_value(uninterrupted("resume_friction_ref", friction), "ledger.contact_dissipation_J"), 0.0);
}

TEST(Resume, AKilledRunInAFieldThatNeverEndsResumesToBitwiseTheUninterruptedResult) {
  // How often each floe was put back (its reference positions follow) and the step count of
  // the checks are in the checkpoint. Floes come back at steps 53,100, 57,460 and 59,800
  // (measured), on both sides of the checkpoint at 55,000; sleeping floes are released.
  const std::string endless = source_path("cases/coupling/endless_transit.yaml") +
                              " --quiet --set solver.end_time=4s --set sleeping.enabled=true --set sleeping.check_every=20"
                              " --set output.checkpoint_interval=0";
  ASSERT_NO_FATAL_FAILURE(expect_resumed_as_uninterrupted("resume_endless", endless, 55000));
  EXPECT_GE(summary_value(uninterrupted("resume_endless_ref", endless), "recycling.floes_recycled"), 3.0);
}

TEST(Resume, AKilledIceRunWithFractureResumesToBitwiseTheUninterruptedResult) {
  const fs::path& reference = uninterrupted("resume_verlet_ref", kVerlet);
  const auto dir = fresh_dir("resume_verlet");
  // Between the checkpoints at 600 and 900, after the snapshot at 744.
  ASSERT_TRUE(run_killed_after(850, kVerletCheckpointed, dir, 2)) << "the run did not kill itself";
  const H5Contents left = left_by_kill(dir);
  EXPECT_GT(rows(left, "history/loads/time_s"), 600u / 20 + 1) << "rows past the checkpoint, to be cut";
  EXPECT_TRUE(left.count("snapshots/000002/damage")) << "the snapshot at step 744, to be cut";
  // Negative control: the same, with a point's velocity in the checkpoint nudged by 1 mm/s,
  // ends otherwise: the resumed run goes on from the checkpoint's state (a run that started
  // again from the top would match the reference all the same).
  const auto nudged = fresh_dir("resume_verlet_nudged");
  fs::copy(dir, nudged);
  add_to_middle(nudged / "checkpoint.h5", "ice.vz", 1e-3);
  resume_from(600, kVerletCheckpointed, nudged, 1);
  EXPECT_GT(differing_datasets(reference, nudged), 0u);
  resume_from(600, kVerletCheckpointed, dir, 1);
  EXPECT_GT(summary_value(dir, "damage_fraction"), 0.0) << "the resumed part must include fracture to test it";
  expect_same_results(reference, dir);
}

TEST(Resume, RefusesWhatItCannotContinue) {
  // The Verlet run cut to 466 steps (1 ms), checkpointed every 100.
  const std::string shorter = kVerlet + " --set solver.end_time=1ms", short_run = shorter + every(100);
  const auto dir = fresh_dir("resume_refusals");
  // Nothing there.
  Outcome o = run_periship("run " + short_run + " --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("no run to resume"), std::string::npos) << o.output;
  // Another case's checkpoint: refused, naming the first line that differs, and left intact.
  ASSERT_TRUE(run_killed_after(150, short_run, dir, 1)) << "the run did not kill itself";
  const auto before = read_all_datasets((dir / "checkpoint.h5").string());
  ASSERT_FALSE(before.empty());
  o = run_periship("run " + short_run + " --set material.youngs_modulus=2GPa --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("another case"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("youngs_modulus"), std::string::npos) << o.output;
  EXPECT_TRUE(before == read_all_datasets((dir / "checkpoint.h5").string()));
  // The checkpoint schedule is part of the case: resuming on another one is refused too.
  o = run_periship("run " + shorter + every(200) + " --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("checkpoint_every: 100"), std::string::npos) << o.output;
  // A checkpoint of an older build (no bonds.slice_width, as before the keyed entries): refused,
  // and left as it was.
  {
    const hid_t file = H5Fopen((dir / "checkpoint.h5").string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Ldelete(file, "bonds.slice_width", H5P_DEFAULT), 0);
    H5Fclose(file);
  }
  const auto older = read_all_datasets((dir / "checkpoint.h5").string());
  o = run_periship("run " + short_run + " --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("older build"), std::string::npos) << o.output;
  EXPECT_TRUE(older == read_all_datasets((dir / "checkpoint.h5").string()));
  fs::remove(dir / "checkpoint.h5");
  // One whose state layout is older (no state_layout, as before the floe contacts): refused too.
  ASSERT_TRUE(run_killed_after(150, short_run + " --overwrite", dir, 1)) << "the run did not kill itself";
  {
    const hid_t file = H5Fopen((dir / "checkpoint.h5").string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Ldelete(file, "state_layout", H5P_DEFAULT), 0);
    H5Fclose(file);
  }
  o = run_periship("run " + short_run + " --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("older build"), std::string::npos) << o.output;
  fs::remove(dir / "checkpoint.h5");
  // Finished: nothing to resume, and the results stay.
  ASSERT_EQ(run_periship("run " + short_run + " --out " + dir.string() + " --resume").exit_code, 0);
  o = run_periship("run " + short_run + " --out " + dir.string() + " --resume");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("is complete"), std::string::npos) << o.output;
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  // --resume with --overwrite is a contradiction.
  o = run_periship("run " + short_run + " --out " + dir.string() + " --resume --overwrite");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--overwrite"), std::string::npos) << o.output;
}

TEST(Resume, ARunKilledBeforeItsFirstCheckpointStartsAgainFromTheTop) {
  const fs::path& reference = uninterrupted("resume_verlet_ref", kVerlet);
  const auto dir = fresh_dir("resume_top");
  // Killed at step 100, before the first checkpoint (300): case.resolved.yaml and a partial
  // results.h5, no checkpoint.
  ASSERT_TRUE(run_killed_after(100, kVerletCheckpointed, dir, 2)) << "the run did not kill itself";
  ASSERT_TRUE(fs::exists(dir / "case.resolved.yaml"));
  EXPECT_FALSE(fs::exists(dir / "checkpoint.h5"));
  const Outcome o = run_periship("run " + kVerletCheckpointed + " --out " + dir.string() + " --resume" + threads(1));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("starts again from the beginning"), std::string::npos) << o.output;
  expect_same_results(reference, dir);
}
