// `periship sweep`: every combination runs as its own process into DIR/vNNN, the table holds
// each run's figures (the same as a direct run of that variant, bitwise), and a bad variant is
// refused before anything runs.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run/cli_support.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

namespace {
std::vector<std::vector<std::string>> read_csv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}
// The folder of variant k: DIR/vNNN.
fs::path variant(const fs::path& dir, std::size_t k) {
  char name[8];
  std::snprintf(name, sizeof name, "v%03zu", k);
  return dir / name;
}

// A key of a variant's resolved case, as text (the setting the run really used).
std::string resolved(const fs::path& dir, const std::vector<std::string>& path) {
  YAML::Node n = YAML::LoadFile((dir / "case.resolved.yaml").string());
  for (const auto& key : path)  // reset, not =: a yaml-cpp assignment would write into the tree
    n.reset(std::isdigit(static_cast<unsigned char>(key[0])) ? n[std::stoi(key)] : n[key]);
  return n.as<std::string>();
}
}  // namespace

TEST(Sweep, RunsEveryVariantAndTabulatesWhatADirectRunGives) {
  const auto out = fresh_dir("sweep");
  const std::string base = source_path("cases/coupling/bow_pushes_floe.yaml");
  const Outcome o = run_periship("sweep " + base + " --vary ship.speed=0.5,1.0 --vary material.failure=both,none" +
                                 " --set solver.end_time=0.9 --out " + out.string() + " --jobs 2 --threads 1");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 5u);  // header + 2 x 2 variants
  EXPECT_EQ(rows[0][1], "ship.speed");
  EXPECT_EQ(rows[0][2], "material.failure");
  // v003 is speed 1.0 with failure none; run it directly and compare the peak.
  EXPECT_EQ(rows[4][1], "1.0");
  EXPECT_EQ(rows[4][2], "none");
  EXPECT_EQ(rows[4][3], "0");  // exit code
  const auto direct = fresh_dir("sweep_direct");
  const Outcome d = run_periship("run " + base + " --out " + direct.string() + " --quiet --threads 1 --set solver.end_time=0.9" +
                                 " --set ship.speed=1.0 --set material.failure=none");
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const periship::io::Json s = summary_json(direct);
  const std::size_t peak_column = static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), "ice_force_peak_N") -
                                                           rows[0].begin());
  ASSERT_LT(peak_column, rows[0].size());
  EXPECT_EQ(std::stod(rows[4][peak_column]), s.at("ice_force_peak_N").at("total").get<double>());
  EXPECT_GT(std::stod(rows[4][peak_column]), 0.0);
  EXPECT_TRUE(fs::exists(out / "v000" / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "v003.log"));
}

TEST(Sweep, ABadVariantIsRefusedBeforeAnythingRuns) {
  const auto out = fresh_dir("sweep_bad");
  const std::string base = source_path("cases/coupling/bow_pushes_floe.yaml");
  const Outcome o = run_periship("sweep " + base + " --vary ship.speed=0.5,-1 --out " + out.string());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("ship.speed"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(out));
  const Outcome malformed = run_periship("sweep " + base + " --vary ship.speed --out " + out.string());
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_NE(malformed.output.find("key.path=value1,value2"), std::string::npos) << malformed.output;
}

TEST(Sweep, UnderMpirunTheRanksShareTheVariantsAndRankZeroWritesTheTable) {
  // Two ranks, four variants: rank 0 runs v000 and v002, rank 1 v001 and v003 (variant k on
  // rank k mod 2), each reports its exit codes, and rank 0's table holds all four, each with
  // the figures of a run on its own.
  if (std::string(PERISHIP_MPIRUN).empty()) GTEST_SKIP() << "mpirun not found (Debian: openmpi-bin)";
  const auto dir = fresh_dir("sweep_mpi");
  const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + std::string(PERISHIP_MPIRUN) +
                          " -np 2 --oversubscribe " + PERISHIP_BINARY + " sweep " +
                          source_path("cases/calibration/compression.yaml") +
                          " --vary solver.end_time=0.1ms,0.2ms,0.3ms,0.4ms --threads 1 --out " + dir.string() + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[4096];
  while (fgets(buf, sizeof buf, pipe)) output += buf;
  ASSERT_EQ(pclose(pipe), 0) << output;
  EXPECT_NE(output.find("rank 0 of 2 runs 2"), std::string::npos) << output;
  EXPECT_NE(output.find("rank 1 of 2 runs 2"), std::string::npos) << output;
  std::ifstream rank1(dir / ".sweep_rank_1");
  std::stringstream r1;
  r1 << rank1.rdbuf();
  EXPECT_EQ(r1.str(), "1 0\n3 0\n");
  const auto rows = read_csv(dir / "sweep.csv");
  ASSERT_EQ(rows.size(), 5u);
  const double dt = summary_value(dir / "v000", "time_step_s");
  for (std::size_t k = 1; k <= 4; ++k) {
    EXPECT_EQ(rows[k][2], "0") << "exit code of v00" << k - 1;
    // steps = ceil(end_time / dt): the figures are each variant's own.
    EXPECT_EQ(std::stol(rows[k][4]), static_cast<long>(std::ceil(1e-4 * static_cast<double>(k) / dt - 1e-9)));
  }
}

TEST(Study, MovesOneSettingAtATimeAndComparesWithTheFinestRun) {
  // periship study over a short coupled case: the reference is the case at half its spacing,
  // the bow starts in the field (the overlapped ice is cut away), so all meet ice at once;
  // every other row moves one setting (spacing x 2, half the safety factor, horizon 4.0,
  // contact stiffness x 1/2 and x 2, no ice-ice contact, no drag, sleeping floes). The oracles
  // are the variants' own outputs: each ran with its setting (its resolved case), and its
  // deviation is its own summary.json's mean over the reference run's.
  const auto dir = fresh_dir("study");
  const Outcome o = run_periship(
      "study " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + dir.string() +
      " --jobs 2 --threads 1 --set solver.end_time=0.1s --set bodies[0].channel.x_min=4.8m --set ship.ramp_time=0s");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto rows = read_csv(dir / "sweep.csv");
  ASSERT_EQ(rows.size(), 11u);  // header + 10 settings
  const auto& head = rows[0];
  auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  ASSERT_LT(col("mean_vs_reference"), head.size());
  EXPECT_NE(rows[1][col("setting")].find("reference: dx 0.125"), std::string::npos);
  EXPECT_EQ(std::stod(rows[1][col("mean_vs_reference")]), 0.0);
  const double ref_mean = summary_value(variant(dir, 0), "ice_force_mean_N.total");
  ASSERT_GT(ref_mean, 0.0);
  for (std::size_t r = 2; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r][col("exit_code")], "0") << rows[r][col("setting")];
    const double mean = summary_value(variant(dir, r - 1), "ice_force_mean_N.total");
    // The table keeps 6 significant digits: 1e-5 of a deviation of order 1.
    EXPECT_NEAR(std::stod(rows[r][col("mean_vs_reference")]), mean / ref_mean - 1.0, 1e-5) << rows[r][col("setting")];
  }
  // Each variant ran with its own setting and only that (spacing of the case: 0.25 m).
  EXPECT_DOUBLE_EQ(std::stod(resolved(variant(dir, 0), {"bodies", "0", "spacing"})), 0.125);
  EXPECT_DOUBLE_EQ(std::stod(resolved(variant(dir, 1), {"bodies", "0", "spacing"})), 0.25);
  EXPECT_DOUBLE_EQ(std::stod(resolved(variant(dir, 2), {"bodies", "0", "spacing"})), 0.5);
  EXPECT_DOUBLE_EQ(std::stod(resolved(variant(dir, 3), {"solver", "safety_factor"})), 0.3);
  EXPECT_DOUBLE_EQ(std::stod(resolved(variant(dir, 3), {"bodies", "0", "spacing"})), 0.25);
  EXPECT_EQ(rows[8][col("setting")], "approximation: no ice-ice contact");
  EXPECT_EQ(resolved(variant(dir, 7), {"contact", "ice_ice"}), "false");
  EXPECT_EQ(rows[9][col("setting")], "approximation: no water drag");
  EXPECT_EQ(resolved(variant(dir, 8), {"water", "drag"}), "false");
  EXPECT_EQ(rows[10][col("setting")], "approximation: sleeping floes (2 m)");
  EXPECT_EQ(resolved(variant(dir, 9), {"sleeping", "enabled"}), "true");
  EXPECT_EQ(resolved(variant(dir, 9), {"water", "drag"}), "true");
}

TEST(Study, WithSeedsRepeatsEverySettingOnEachFieldAgainstThatFieldsReference) {
  // periship study --seeds 1,2: the ten settings once per rubble seed. Each seed's rows are
  // compared with that seed's own finest run: each deviation is the variant's own summary.json
  // mean over its seed's reference run's; the two fields differ (another Voronoi draw), so their
  // references do too.
  const auto dir = fresh_dir("study_seeds");
  const Outcome o = run_periship("study " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + dir.string() +
                                 " --seeds 1,2 --jobs 2 --threads 1 --set solver.end_time=0.1s" +
                                 " --set bodies[0].channel.x_min=4.8m --set ship.ramp_time=0s");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto rows = read_csv(dir / "sweep.csv");
  ASSERT_EQ(rows.size(), 21u);  // header + 2 seeds x 10 settings
  const auto& head = rows[0];
  auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  ASSERT_LT(col("seed"), head.size());
  for (const std::size_t first : {1u, 11u}) {
    const std::string seed = rows[first][col("seed")];
    EXPECT_EQ(seed, first == 1 ? "1" : "2");
    EXPECT_NE(rows[first][col("setting")].find("reference: dx 0.125"), std::string::npos);
    const double ref_mean = summary_value(variant(dir, first - 1), "ice_force_mean_N.total");
    ASSERT_GT(ref_mean, 0.0);
    for (std::size_t r = first; r < first + 10; ++r) {
      ASSERT_EQ(rows[r][col("exit_code")], "0") << rows[r][col("setting")];
      EXPECT_EQ(rows[r][col("seed")], seed);
      EXPECT_EQ(resolved(variant(dir, r - 1), {"bodies", "0", "seed"}), seed);
      EXPECT_EQ(rows[r][col("setting")], rows[r - first + 1][col("setting")]);
      const double mean = summary_value(variant(dir, r - 1), "ice_force_mean_N.total");
      EXPECT_NEAR(std::stod(rows[r][col("mean_vs_reference")]), mean / ref_mean - 1.0, 1e-5);  // 6 digits kept
    }
  }
  EXPECT_NE(summary_value(variant(dir, 0), "ice_force_mean_N.total"), summary_value(variant(dir, 10), "ice_force_mean_N.total"));
}

TEST(Study, SeedsOnACaseWithoutRubbleAreRefusedNamingTheOption) {
  const auto dir = fresh_dir("study_seeds_no_rubble");
  const Outcome o = run_periship("study " + source_path("cases/coupling/bow_pushes_floe.yaml") + " --out " + dir.string() +
                                 " --seeds 1,2");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("--seeds"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("bow_pushes_floe.yaml"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir));
}
