// Consistency between the keys of a case: each check refuses a case that a demanding user
// would call wrong, and its message names the file, the line and the key, and says what would
// be accepted. Read-time checks through read_scene_string, build-time ones through build_model.
#include <gtest/gtest.h>

#include <string>

#include "run/model.hpp"
#include "scene/error_of.hpp"
#include "scene/scene.hpp"

using namespace periship;
using scene::error_of;

namespace {

// A ship in a rubble field, every line numbered for the expectations below.
const char* kCoupled = R"(name: coupled
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 5.3 m, y_min: -4 m, length: 12 m, width: 8 m}
    thickness: 0.5 m
    concentration: 0.6
    mean_floe_area: 3 m^2
water:
  level: 0 m
ship:
  hull: {kind: wigley, length: 10 m}
  mode: prescribed_speed
  speed: 1.5 m/s
solver:
  end_time: 2 s
)";

// Two boxes with regions and conditions.
const char* kBoxes = R"(name: boxes
bodies:
  - name: a
    shape: box
    min: [0, 0, 0]
    max: [1 m, 1 m, 0.5 m]
    spacing: 0.25 m
  - name: b
    shape: box
    min: [2 m, 0, 0]
    max: [3 m, 1 m, 0.5 m]
    spacing: 0.25 m
regions:
  - name: end
    min: [0, 0, 0]
    max: [0.25 m, 1 m, 0.5 m]
  - name: top
    min: [0, 0, 0.25 m]
    max: [1 m, 1 m, 0.5 m]
conditions:
  - region: end
    kind: fixed
solver:
  end_time: 1 ms
)";

std::string read_error(const std::string& text, const std::vector<std::string>& sets = {}) {
  return error_of([&] { (void)scene::read_scene_string(text, "case.yaml", sets); });
}
std::string build_error(const std::string& text, const std::vector<std::string>& sets = {}) {
  return error_of([&] { (void)run::build_model(scene::read_scene_string(text, "case.yaml", sets)); });
}
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(CaseChecks, TheSeedCasesPass) {
  EXPECT_EQ(read_error(kCoupled), "(no InputError)");
  EXPECT_EQ(build_error(kBoxes), "(no InputError)");
}

TEST(CaseChecks, SpacingLargerThanTheIceThickness) {
  const std::string e = read_error(kCoupled, {"bodies[0].spacing=0.6 m"});
  EXPECT_TRUE(
      has(e, "--set bodies[0].spacing=0.6 m: key 'bodies[0].spacing': the spacing 0.6 m is larger than the ice thickness 0.5 m"))
      << e;
  EXPECT_TRUE(has(e, "accepted: a spacing of at most the thickness")) << e;
  std::string text = kCoupled;
  text.replace(text.find("spacing: 0.25 m"), 15, "spacing: 1 m");
  EXPECT_TRUE(has(read_error(text), "case.yaml:5: key 'bodies[0].spacing'")) << read_error(text);
}

TEST(CaseChecks, FloesSmallerThanAPoint) {
  std::string e = read_error(kCoupled, {"bodies[0].mean_floe_area=0.1 m^2"});
  EXPECT_TRUE(has(e, "key 'bodies[0].mean_floe_area'")) << e;
  EXPECT_TRUE(has(e, "accepted: at least 4 spacing^2 = 0.25 m^2")) << e;
  std::string text = kCoupled;
  text.replace(text.find("    mean_floe_area"), 0, "    min_floe_area: 0.01 m^2\n");
  e = read_error(text);
  EXPECT_TRUE(has(e, "case.yaml:9: key 'bodies[0].min_floe_area'")) << e;
  EXPECT_TRUE(has(e, "smaller than one point's area")) << e;
  e = read_error(kCoupled, {"bodies[0].min_floe_area=2.9 m^2"});
  EXPECT_TRUE(has(e, "below 0.9 of mean_floe_area (at most 2.7 m^2)")) << e;
}

TEST(CaseChecks, ChannelNarrowerThanTheShipOrThanTwoPoints) {
  std::string e = read_error(kCoupled,
                             {"bodies[0].channel.width=0.9 m", "bodies[0].concentration=1", "bodies[0].mean_floe_area=1 m^2"});
  EXPECT_TRUE(has(e, "key 'bodies[0].channel.width': the channel (0.9 m wide) is narrower than the ship's beam (1 m)")) << e;
  e = read_error(kCoupled, {"bodies[0].channel.width=0.3 m"});
  EXPECT_TRUE(has(e, "less than two lattice spacings")) << e;
  e = read_error(kCoupled, {"bodies[0].channel.length=1 m", "bodies[0].channel.width=1 m"});
  EXPECT_TRUE(has(e, "smaller than one mean floe")) << e;
}

TEST(CaseChecks, ShipAgainstTheIce) {
  // Starting with its aft end inside the channel: floes would fill the hull.
  std::string e = read_error(kCoupled, {"ship.start_x=12 m"});
  EXPECT_TRUE(has(e, "key 'ship.start_x': the ship starts inside the rubble field of bodies[0]")) << e;
  EXPECT_TRUE(has(e, "start_x <= 10.3 m")) << e;
  // The bow already in the ice (the aft end outside) is allowed: the overlap is resolved.
  EXPECT_EQ(read_error(kCoupled, {"ship.start_x=2 m"}), "(no InputError)");
  // A lane that misses the field, and a field behind the ship.
  e = read_error(kCoupled, {"ship.start_y=10 m"});
  EXPECT_TRUE(has(e, "key 'ship.start_y'")) << e;
  EXPECT_TRUE(has(e, "never meets any ice body")) << e;
  EXPECT_TRUE(has(read_error(kCoupled, {"ship.start_x=30 m"}), "never meets any ice body"));
  // ... unless the ice can drift to it.
  EXPECT_EQ(read_error(kCoupled, {"ship.start_y=10 m", "water.current=[0, 0.2, 0]"}), "(no InputError)");
  // A model-scale hull in full-scale ice: the ice reaches below the keel.
  e = read_error(kCoupled, {"ship.draft=0.3 m"});
  EXPECT_TRUE(has(e, "key 'ship.draft': the ice of bodies[0] reaches 0.439 m below the waterline, deeper than the ship's keel"))
      << e;
  // Two waters.
  e = read_error(kCoupled, {"ship.water_density=1000 kg/m^3"});
  EXPECT_TRUE(has(e, "key 'ship.water_density'")) << e;
  EXPECT_TRUE(has(e, "there is one water")) << e;
  e = read_error(kCoupled, {"ship.kg=2 m"});
  EXPECT_TRUE(has(e, "above the deck")) << e;
}

TEST(CaseChecks, IceDenserThanWaterSinks) {
  const std::string e = read_error(kCoupled, {"material.density=1100 kg/m^3"});
  EXPECT_TRUE(has(e, "key 'material.density'")) << e;
  EXPECT_TRUE(has(e, "sinks without end")) << e;
  EXPECT_EQ(read_error(kCoupled, {"material.density=1100 kg/m^3", "water.buoyancy=false"}), "(no InputError)");
}

TEST(CaseChecks, TooManyPointsForTheMachine) {
  const std::string e = read_error(kBoxes, {"bodies[1].spacing=1 mm"});
  EXPECT_TRUE(has(e, "--set bodies[1].spacing=1 mm: key 'bodies[1].spacing': the case would hold about 5e+08 lattice points"))
      << e;
  EXPECT_TRUE(has(e, "is the spacing in the right unit?")) << e;
}

TEST(CaseChecks, ThinCylinderAndPolygon) {
  const char* cyl =
      "bodies:\n  - {shape: cylinder, centre: [0, 0, 0], radius: 0.1, length: 1, spacing: 0.25}\nsolver: {steps: 1}\n";
  EXPECT_TRUE(has(read_error(cyl), "diameter is smaller than one lattice spacing")) << read_error(cyl);
  const char* poly =
      "bodies:\n  - {shape: polygon, vertices_x: [0, 1, 2], vertices_y: [0, 1, 2], z_min: 0, z_max: 1, spacing: 0.25}\n"
      "solver: {steps: 1}\n";
  EXPECT_TRUE(has(read_error(poly), "key 'bodies[0].vertices_x': the polygon encloses 0")) << read_error(poly);
}

TEST(CaseChecks, SolverKeysAgainstEachOther) {
  std::string e = read_error(kBoxes, {"solver.steps=10"});
  EXPECT_TRUE(has(e, "key 'solver.steps': give end_time or steps, not both")) << e;
  e = read_error(kBoxes, {"solver.time_step=1 s"});
  EXPECT_TRUE(has(e, "case.yaml:24: key 'solver.end_time': end_time 0.001 s is shorter than one time step (1 s)")) << e;
  e = read_error(kBoxes, {"solver.stop_after_drop=0.5"});
  EXPECT_TRUE(has(e, "key 'solver.stop_after_drop'")) << e;
  EXPECT_TRUE(has(e, "would never stop early")) << e;
  // Found at build time, from the stable step: still the key's line.
  e = build_error(kBoxes, {"solver.end_time=1 us"});
  EXPECT_TRUE(has(e, "--set solver.end_time=1 us: key 'solver.end_time': end_time 1e-06 s is shorter than one time step")) << e;
  // A ship alone steps 10 ms by default.
  EXPECT_TRUE(has(read_error("ship: {hull: {kind: wigley, length: 1 m}, speed: 1 m/s}\nsolver: {end_time: 5 ms}\n"),
                  "shorter than one time step (0.01 s)"));
}

TEST(CaseChecks, AnalysisKeysAgainstTheConditions) {
  std::string text = kBoxes;
  text += "analysis:\n  kind: compression\n  region: top\n  area: 1 m^2\n  gauge_length: 1 m\n";
  std::string e = read_error(text);
  EXPECT_TRUE(has(e, "case.yaml:27: key 'analysis.region': region 'top' carries no fixed or velocity condition")) << e;
  const std::string bar =
      std::string(kBoxes) +
      "analysis: {kind: bar_tension, area: 1, force: 1, line_start: [0, 0, 0], line_end: [1, 0, 0], exclude_ends: 0.6}\n";
  e = read_error(bar);
  EXPECT_TRUE(has(e, "key 'analysis.exclude_ends'")) << e;
  EXPECT_TRUE(has(e, "accepted: exclude_ends < half the line")) << e;
}

TEST(CaseChecks, ResistanceWindowAndStartSpeed) {
  const std::vector<std::string> window{"analysis.kind=resistance", "analysis.from_x=6 m", "analysis.to_x=10 m"};
  EXPECT_EQ(read_error(kCoupled, window), "(no InputError)");
  std::vector<std::string> sets = window;
  sets.push_back("analysis.to_x=5 m");
  std::string e = read_error(kCoupled, sets);
  EXPECT_TRUE(has(e, "--set analysis.to_x=5 m: key 'analysis.to_x': the measuring window needs to_x > from_x")) << e;
  e = read_error(kCoupled, {"analysis.kind=resistance", "analysis.from_x=6 m"});
  EXPECT_TRUE(has(e, "key 'analysis.to_x'")) << e;
  e = read_error(kBoxes, {"analysis.kind=resistance", "analysis.from_x=6 m", "analysis.to_x=10 m"});
  EXPECT_TRUE(has(e, "key 'analysis.kind': a resistance analysis measures a ship among ice")) << e;
  // Thrust mode: `speed` is the speed at t = 0; switching mode by --set, thrust removed with ~.
  const std::vector<std::string> thrust{"ship.mode=thrust", "ship.thrust=2 kN"};
  EXPECT_EQ(read_error(kCoupled, thrust), "(no InputError)");
  sets = thrust;
  sets.push_back("ship.speed=-1 m/s");
  EXPECT_TRUE(has(read_error(kCoupled, sets), "key 'ship.speed'"));
  sets = thrust;
  sets.insert(sets.end(), {"ship.mode=prescribed_speed"});
  e = read_error(kCoupled, sets);
  EXPECT_TRUE(has(e, "key 'ship.thrust'")) << e;  // a thrust a prescribed ship would ignore
  sets.push_back("ship.thrust=~");
  EXPECT_EQ(read_error(kCoupled, sets), "(no InputError)");
}

TEST(CaseChecks, RegionThatHoldsNoPointNamesItsLine) {
  // Region "top" is used by no condition, and still checked.
  const std::string e = build_error(kBoxes, {"regions[1].min=[5 m, 5 m, 5 m]", "regions[1].max=[6 m, 6 m, 6 m]"});
  EXPECT_TRUE(has(e, "--set regions[1].min=[5 m, 5 m, 5 m]: key 'regions[1]': region 'top' holds no point")) << e;
  std::string text = kBoxes;
  text.replace(text.find("max: [0.25 m, 1 m, 0.5 m]"), 25, "max: [0.1 m, 1 m, 0.5 m]");
  const std::string f = build_error(text);
  EXPECT_TRUE(has(f, "case.yaml:15: key 'regions[0]': region 'end' holds no point")) << f;
}

TEST(CaseChecks, APointHeldByTwoConditions) {
  std::string text = kBoxes;
  const std::string second = "  - region: top\n    kind: velocity\n    velocity: [0, 0, -1 mm/s]\n";
  text.insert(text.find("solver:"), second);
  const std::string e = build_error(text);
  EXPECT_TRUE(has(e, "case.yaml:23: key 'conditions[1].region'")) << e;
  EXPECT_TRUE(has(e, "motion prescribed by conditions[0] (region 'end') and by this one (region 'top')")) << e;
  // Split by components, the same regions are fine.
  text.insert(text.find("solver:"), "    components: z\n");
  std::string ok = text;
  ok.replace(ok.find("    kind: fixed\n"), 16, "    kind: fixed\n    components: xy\n");
  EXPECT_EQ(build_error(ok), "(no InputError)");
}

TEST(CaseChecks, OverlappingBodies) {
  const std::string e = build_error(kBoxes, {"bodies[1].min=[0.5 m, 0, 0]"});
  EXPECT_TRUE(has(e, "case.yaml:9: key 'bodies[1]': overlaps bodies[0]")) << e;
  EXPECT_TRUE(has(e, "bodies must not overlap")) << e;
  // Side by side one spacing apart (the lattice neighbours of two floes) is not an overlap.
  EXPECT_EQ(build_error(kBoxes, {"bodies[1].min=[1 m, 0, 0]", "bodies[1].max=[2 m, 1 m, 0.5 m]"}), "(no InputError)");
}

TEST(CaseChecks, ADeviceIsNotReadForEver) {
  const std::string e = error_of([] { (void)scene::read_scene("/dev/zero", {}); });
  EXPECT_TRUE(has(e, "/dev/zero: cannot read case file: it is not a regular file")) << e;
}

TEST(CaseChecks, LengthsBeyond1000kmAndSubMicronSpacings) {
  std::string e = read_error(kCoupled, {"water.level=9223372036854775808 m"});
  EXPECT_TRUE(has(e, "key 'water.level': a length beyond 1000 km")) << e;
  e = read_error(kBoxes, {"bodies[0].min=[0, 0, -1e7 km]"});
  EXPECT_TRUE(has(e, "key 'bodies[0].min[2]': a length beyond 1000 km")) << e;
  e = read_error(kBoxes, {"bodies[0].spacing=1e-9"});
  EXPECT_TRUE(has(e, "key 'bodies[0].spacing': must be in [1e-06 m")) << e;
}

TEST(CaseChecks, CheckpointEveryIsAWholeNumberOfStepsFromZero) {
  const std::string text = std::string(kBoxes) + "output:\n  checkpoint_every: N\n";  // the key on line 26
  auto with = [&](const std::string& value) { return std::string(text).replace(text.find(": N"), 3, ": " + value); };
  std::string e = read_error(with("-5"));
  EXPECT_TRUE(has(e, "case.yaml:26: key 'output.checkpoint_every': must be in [0, ")) << e;
  EXPECT_TRUE(has(e, "(got -5)")) << e;
  e = read_error(with("2.5"));
  EXPECT_TRUE(has(e, "case.yaml:26: key 'output.checkpoint_every': \"2.5\" is not a whole number")) << e;
  e = read_error(with("300 s"));  // a wall time belongs in checkpoint_interval
  EXPECT_TRUE(has(e, "case.yaml:26: key 'output.checkpoint_every'")) << e;
  e = read_error(kBoxes, {"output.checkpoint_every=-1"});
  EXPECT_TRUE(has(e, "--set output.checkpoint_every=-1: key 'output.checkpoint_every'")) << e;
  // Accepted: 0 (off, the default) and a step count, read as given.
  EXPECT_EQ(read_error(with("0")), "(no InputError)");
  EXPECT_EQ(scene::read_scene_string(with("250"), "case.yaml", {}).output.checkpoint_every, 250);
  EXPECT_EQ(scene::read_scene_string(kBoxes, "case.yaml", {}).output.checkpoint_every, 0);
}

TEST(CaseChecks, LoadFilterIsAPositiveTimeForAShipAmongIce) {
  std::string e = read_error(kCoupled, {"output.load_filter=-0.1 s"});
  EXPECT_TRUE(has(e, "--set output.load_filter=-0.1 s: key 'output.load_filter'")) << e;
  e = read_error(kCoupled, {"output.load_filter=0.2 m"});  // a length is not a time
  EXPECT_TRUE(has(e, "key 'output.load_filter'")) << e;
  e = read_error(kBoxes, {"output.load_filter=0.2 s"});
  EXPECT_TRUE(has(e, "key 'output.load_filter': only a ship among ice has an ice load to filter")) << e;
  // Accepted and read as given; absent: 0, the horizon's time.
  EXPECT_EQ(scene::read_scene_string(kCoupled, "case.yaml", {"output.load_filter=250 ms"}).output.load_filter, 0.25);
  EXPECT_EQ(scene::read_scene_string(kCoupled, "case.yaml", {}).output.load_filter, 0.0);
}
