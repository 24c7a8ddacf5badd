// Fuzz test of the case reader and the hull readers: a deterministic mutation loop (seeded
// std::mt19937_64) over valid inputs, and a replay of the checked-in corpus (tests/fuzz_corpus).
// Every input must either be accepted or refused with the project's input error
// (scene::InputError for cases, ship::MeshError for hull files): no other exception, no crash,
// and no input may take longer than the watchdog's limit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "run/model.hpp"
#include "fuzz_support.hpp"
#include "scene/check_scene.hpp"
#include "scene/input_error.hpp"
#include "scene/scene.hpp"
#include "ship/mesh_io_obj.hpp"
#include "ship/mesh_io_stl.hpp"
#include "ship/mesh_validation.hpp"
#include "ship/wigley_hull.hpp"
#include "temp_files.hpp"

using namespace periship;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// A hang in one input aborts the run after this long; a parse takes well under 10 ms (the
// sanitizer build about 10x that), so 5 s only ever trips on a real hang.
constexpr std::chrono::milliseconds kPerInputLimit{5000};
// Models are built only for inputs this small, so the loop stays quick: the build-time checks
// (regions, overlaps, time step) are exercised on the tiny cases of the corpus.
constexpr double kBuildPointLimit = 3000;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path temp(const std::string& name) { return periship::test::temp_path("periship_fuzz_", name); }

enum class Kind { Case, Stl, Obj };

struct Result {
  bool accepted = false;
  std::string foreign;  // what() of an exception that is not an input error; empty when none
  std::string message;  // the input error's, when refused
};

Result feed(Kind kind, const std::string& input) {
  Result r;
  try {
    if (kind == Kind::Case) {
      const scene::Scene sc = scene::read_scene_string(input, "fuzz.yaml", {});
      double points = 0;
      for (const auto& b : sc.bodies) points += scene::estimated_points(b);
      if (!sc.bodies.empty() && points < kBuildPointLimit) (void)run::build_model(sc);
    } else {
      const ship::HullMesh m = kind == Kind::Stl ? ship::parse_stl(input, "fuzz.stl") : ship::parse_obj(input, "fuzz.obj");
      ship::validate_mesh(m, "fuzz");
    }
    r.accepted = true;
  } catch (const scene::InputError& e) {
    r.message = e.what();
    if (kind != Kind::Case) r.foreign = "scene::InputError from a hull reader";
  } catch (const ship::MeshError& e) {
    r.message = e.what();
    if (kind == Kind::Case) r.foreign = std::string("ship::MeshError escaped the case reader: ") + e.what();
  } catch (const std::exception& e) {
    r.foreign = std::string(typeid(e).name()) + ": " + e.what();
  } catch (...) {
    r.foreign = "a non-std exception";
  }
  return r;
}

// A tiny case whose model is built in the loop: two boxes, regions, conditions, water.
const char* kTinyCase = R"(name: tiny
material: {youngs_modulus: 1.8 GPa, density: 900 kg/m^3}
bodies:
  - {name: a, shape: box, min: [0, 0, -0.4 m], max: [1 m, 1 m, 0.1 m], spacing: 0.25 m}
  - {name: b, shape: cylinder, centre: [2 m, 0.5 m, -0.4 m], radius: 0.5 m, length: 0.5 m, spacing: 0.25 m}
water: {level: 0 m}
regions:
  - {name: left, min: [0, 0, -0.4 m], max: [0.25 m, 1 m, 0.1 m]}
conditions:
  - {region: left, kind: velocity, velocity: [0.1 m/s, 0, 0], ramp_time: 1 ms}
solver: {end_time: 1 ms}
output: {history_every: 1, snapshots: 2}
)";

struct Seed {
  Kind kind;
  std::string name, bytes;
};

std::vector<Seed> seeds() {
  std::vector<Seed> s;
  for (const char* c : {"cases/calibration/compression.yaml", "cases/calibration/cantilever_adr.yaml",
                        "cases/rubble/small_field.yaml", "cases/coupling/rubble_transit.yaml",
                        "cases/coupling/bow_pushes_floe.yaml", "cases/ship/heave_decay.yaml", "cases/ship/open_water.yaml"})
    s.push_back({Kind::Case, c, slurp(fs::path(PERISHIP_SOURCE_DIR) / c)});
  s.push_back({Kind::Case, "tiny", kTinyCase});
  // Hulls: a unit cube (12 triangles) and a coarse Wigley hull, each as ASCII STL, binary STL, OBJ.
  ship::HullMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.push_back(ship::Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const ship::HullMesh wigley = ship::wigley_hull({1.0, 0.1, 0.0625, 0.09375, 0.1});
  for (const auto& [name, mesh] : {std::pair{"cube", cube}, std::pair{"wigley", wigley}}) {
    ship::validate_mesh(mesh, name);  // the seeds themselves are valid
    ship::write_stl_ascii(mesh, temp(std::string(name) + "_a.stl"));
    ship::write_stl_binary(mesh, temp(std::string(name) + "_b.stl"));
    ship::write_obj(mesh, temp(std::string(name) + ".obj"));
    s.push_back({Kind::Stl, std::string(name) + " ascii stl", slurp(temp(std::string(name) + "_a.stl"))});
    s.push_back({Kind::Stl, std::string(name) + " binary stl", slurp(temp(std::string(name) + "_b.stl"))});
    s.push_back({Kind::Obj, std::string(name) + " obj", slurp(temp(std::string(name) + ".obj"))});
  }
  return s;
}

}  // namespace

TEST(Fuzz, SeedsAreValidInputs) {
  for (const Seed& s : seeds()) {
    const Result r = feed(s.kind, s.bytes);
    EXPECT_TRUE(r.accepted) << s.name << " " << r.foreign;
  }
}

TEST(Fuzz, MutatedCasesAndHullFilesAreAcceptedOrRefusedCleanly) {
  const std::vector<Seed> corpus = seeds();
  // 12,000 inputs: 1,000 mutants of each of the 8 cases and 6 hull files, hull mutants with
  // a share of the cases' count since each is cheap. Seeded: the same inputs every run.
  // PERISHIP_FUZZ_SEED and PERISHIP_FUZZ_ROUNDS (a multiplier) explore further by hand.
  const char* seed_env = std::getenv("PERISHIP_FUZZ_SEED");
  const char* rounds_env = std::getenv("PERISHIP_FUZZ_ROUNDS");
  const int rounds = rounds_env ? std::max(1, std::atoi(rounds_env)) : 1;
  const int kCaseMutants = 1000 * rounds, kHullMutants = 670 * rounds;
  test::Mutator mutate(seed_env ? std::strtoull(seed_env, nullptr, 10) : 20261213);
  test::Watchdog watchdog(kPerInputLimit, temp("hang_input.bin"));
  // PERISHIP_FUZZ_LOG=FILE writes each input's outcome, to compare two builds.
  const char* log_env = std::getenv("PERISHIP_FUZZ_LOG");
  std::ofstream log;
  if (log_env) log.open(log_env);
  int inputs = 0, accepted = 0, foreign = 0;
  double slowest = 0.0;
  const auto start = Clock::now();
  for (const Seed& seed : corpus) {
    const int n = seed.kind == Kind::Case ? kCaseMutants : kHullMutants;
    for (int k = 0; k < n; ++k) {
      const std::string input = mutate.mutate(seed.bytes, seed.kind != Kind::Stl || k % 2 == 0);
      watchdog.start(seed.name + " mutant " + std::to_string(k), input);
      const auto t0 = Clock::now();
      const Result r = feed(seed.kind, input);
      slowest = std::max(slowest, std::chrono::duration<double>(Clock::now() - t0).count());
      watchdog.done();
      ++inputs;
      accepted += r.accepted;
      if (log) log << seed.name << " " << k << " " << (r.accepted ? "accepted" : "refused") << " " << r.message << "\n";
      if (!r.foreign.empty()) {
        const fs::path dump = temp("failure_" + std::to_string(foreign++));
        std::ofstream(dump, std::ios::binary) << input;
        ADD_FAILURE() << seed.name << " mutant " << k << ": " << r.foreign << " (input saved to " << dump.string() << ")";
      }
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::cout << "fuzz: " << inputs << " inputs (" << accepted << " accepted, " << inputs - accepted << " refused) in " << seconds
            << " s, slowest input " << slowest * 1e3 << " ms, " << foreign << " foreign exceptions\n";
  RecordProperty("inputs", inputs);
  RecordProperty("seconds", std::to_string(seconds));
  // 12020 (8 cases x 1000 + 6 hull files x 670): a guard that the seed list has not shrunk
  EXPECT_GE(inputs, 10000);
  EXPECT_EQ(foreign, 0);
}

// Every file of tests/fuzz_corpus is replayed: the inputs the loop found troublesome (a stray
// ',' that hung yaml-cpp's LoadAll, a water level of 2^63 m that put two points on one
// position) and hand-made edge cases. A name starting with "refused_" must be refused with
// an input error, "accepted_" accepted; none may escape with another exception.
TEST(Fuzz, CorpusReplays) {
  const fs::path dir = fs::path(PERISHIP_SOURCE_DIR) / "tests/fuzz_corpus";
  ASSERT_TRUE(fs::is_directory(dir));
  test::Watchdog watchdog(kPerInputLimit, temp("hang_corpus.bin"));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".yaml" && ext != ".stl" && ext != ".obj") continue;
    const Kind kind = ext == ".yaml" ? Kind::Case : ext == ".stl" ? Kind::Stl : Kind::Obj;
    const std::string input = slurp(entry.path());
    watchdog.start(entry.path().filename().string(), input);
    const Result r = feed(kind, input);
    watchdog.done();
    ++files;
    EXPECT_EQ(r.foreign, "") << entry.path().filename();
    const std::string name = entry.path().filename().string();
    if (name.rfind("refused_", 0) == 0) {
      EXPECT_FALSE(r.accepted) << name;
    } else if (name.rfind("accepted_", 0) == 0) {
      EXPECT_TRUE(r.accepted) << name;
    }
  }
  EXPECT_GE(files, 10);  // 26 corpus files now: a guard that the folder was found and read
}
