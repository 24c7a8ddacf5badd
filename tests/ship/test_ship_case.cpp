// The ship section of a case file and ship-only runs of `periship run`: the open-water case
// against the T = R(V) oracle, and input errors that name the file, line and key (exit 2).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "run/cli_support.hpp"
#include "io/io_test_support.hpp"
#include "scene/error_of.hpp"
#include "scene/scene.hpp"
#include "ship/build_ship.hpp"
#include "ship/hydrostatics.hpp"
#include "ship/mesh_io_stl.hpp"
#include "ship/parametric_hull.hpp"
#include "ship/wigley_hull.hpp"
#include "tolerance.hpp"
#include "temp_files.hpp"

using namespace periship;
using periship::test::near_rel;
using periship::test::summary_value;

namespace {

// ITTC-1957 written out again, independently of ship::ResistanceModel.
double ittc_speed(double thrust, double rho, double S, double L, double k, double nu) {
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double v = 0.5 * (lo + hi);
    const double cf = 0.075 / std::pow(std::log10(v * L / nu) - 2.0, 2);
    (0.5 * rho * S * v * v * (1 + k) * cf < thrust ? lo : hi) = v;
  }
  return 0.5 * (lo + hi);
}

std::vector<double> history(const std::filesystem::path& dir, const std::string& column) {
  const io::H5Handle f = io::test::open_readonly(dir / "results.h5");
  std::vector<hsize_t> dims;
  return io::test::read_doubles(f.get(), "/history/ship/" + column, dims);
}

std::string write_case(const std::string& name, const std::string& text) {
  const auto path = test::temp_path("periship_ship_", name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

const std::string kShipOnly =
    "name: t\n"
    "ship:\n"
    "  hull: {kind: wigley, length: 1 m, triangle_size: 10 mm}\n"
    "  mode: prescribed_speed\n"
    "  speed: 1 kn\n"
    "solver:\n"
    "  end_time: 1 s\n";

}  // namespace

TEST(ShipCase, OpenWaterCaseSettlesWhereThrustEqualsResistance) {
  const auto dir = test::fresh_dir("open_water");
  const test::Outcome o = test::run_periship("run " + test::source_path("cases/ship/open_water.yaml") + " --out " + dir.string() +
                                             " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double v = summary_value(dir, "final_speed_m_per_s");
  // The oracle: V where 5 N = R(V), with the hull's wetted area, L = Lpp, k = 0.2, fresh water.
  const double v_bal = ittc_speed(5.0, 1000.0, summary_value(dir, "wetted_area_m2"), 4.3671, 0.2, 1.1386e-6);
  std::printf("open-water case: %.6f m/s against %.6f (T = R): %.2e\n", v, v_bal, v / v_bal - 1);
  // measured -1.85e-5: what is left of the approach 300 s (9 time constants (m + a) / R'(V) of
  // 33 s) after the last thrust step, from 4 to 5 N; 5e-5.
  EXPECT_TRUE(near_rel(v, v_bal, 5e-5));
  // measured 0: the same bisection of the same line; 1e-9 allows a bisection that stops earlier.
  EXPECT_TRUE(near_rel(summary_value(dir, "target_speed_m_per_s"), v_bal, 1e-9));
  // Comparison with the paper's Table 1, "CB about 0.65": measured 0.6489; +-0.005 is the
  // rounding of a two-digit figure.
  EXPECT_NEAR(summary_value(dir, "block_coefficient"), 0.65, 0.005);
  // The history holds the run: thrust on its staircase, the last speed the summary's.
  const auto t = history(dir, "time_s"), speed = history(dir, "surge_speed_m_per_s"), thrust = history(dir, "thrust_N");
  ASSERT_EQ(t.size(), 1800u / 0.5 + 1);  // every 50 steps of 10 ms, and the start
  EXPECT_EQ(speed.back(), v);
  EXPECT_EQ(thrust[static_cast<std::size_t>(700.0 / 0.5)], 2.0);
  EXPECT_EQ(history(dir, "heave_m").back(), 0.0);  // dofs: surge
  // The resolved case reads back as a case, and the output folder is not overwritten.
  EXPECT_EQ(test::run_periship("check " + (dir / "case.resolved.yaml").string()).exit_code, 0);
  const test::Outcome again = test::run_periship("run " + test::source_path("cases/ship/open_water.yaml") + " --out " +
                                                 dir.string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find("is not empty"), std::string::npos) << again.output;
}

TEST(ShipCase, WigleyDerivedValuesMatchClosedForm) {
  const scene::Scene sc = scene::read_scene_string(kShipOnly, "t.yaml", {});
  ASSERT_TRUE(sc.ship);
  EXPECT_TRUE(near_rel(sc.ship->draft, 0.0625, 1e-15));  // default T = 0.0625 L
  EXPECT_TRUE(near_rel(sc.ship->speed, 1852.0 / 3600.0, 1e-15));
  const ship::ShipDerived d = ship::derive_ship(*sc.ship);
  // The mass is rho times the 10 mm mesh's own displaced volume (measured 0: the same sum).
  ship::Pose level;
  level.translation = ship::Vec3(0, 0, -0.0625);
  const double mesh_volume = ship::hydrostatics(ship::wigley_hull({1.0, 0.1, 0.0625, 0.09375, 0.01}), level).volume;
  EXPECT_TRUE(near_rel(d.mass, 1000.0 * mesh_volume, 1e-12));
  // Against the closed forms: measured -0.520 % on V (so on the mass and CB), the 10 mm mesh's
  // chords (second order in the triangle size, WigleyHull.ErrorFallsWithTriangleSize); 0.6 %.
  EXPECT_TRUE(near_rel(d.mass, 1000.0 * 4.0 / 9.0 * 1.0 * 0.1 * 0.0625, 0.006));
  EXPECT_TRUE(near_rel(d.block_coefficient, 4.0 / 9.0, 0.006));
  // KB = 5/8 T: measured +0.103 %, the same chords; 0.15 %.
  EXPECT_TRUE(near_rel(d.design.centre_of_buoyancy.z(), 0.625 * 0.0625, 0.0015));
}

TEST(ShipCase, BowSegmentAndGyrationRadiiThroughTheScene) {
  const std::string bow =
      "ship:\n  hull: {kind: container_bow, triangle_size: 50 mm}\n  speed: 0.5 m/s\n"
      "  gyration_radii: [0.2 m, 1 m, 1.1 m]\n  kg: 0.15 m\nsolver: {end_time: 1 s}\n";
  const std::string whole = "ship:\n  hull: {kind: container, triangle_size: 50 mm}\n  speed: 0.5 m/s\nsolver: {end_time: 1 s}\n";
  const auto b = ship::derive_ship(*scene::read_scene_string(bow, "bow.yaml", {}).ship);
  const auto w = ship::derive_ship(*scene::read_scene_string(whole, "whole.yaml", {}).ship);
  // The fore 40 % of a hull whose entrance is finer than its midbody holds less than 40 % of the
  // displacement (a cut further aft, at 50 %, fails this).
  EXPECT_LT(b.mass, 0.4 * w.mass);
  // Regression pin of the hull generator at 50 mm triangles: the bow's share, measured 0.342964
  // (printed below); 1e-4 catches a change of the lines or of the cut, not round-off (1e-15).
  std::printf("bow segment: %.5f of the whole hull's displacement\n", b.mass / w.mass);
  EXPECT_NEAR(b.mass / w.mass, 0.34296, 1e-4);
  EXPECT_TRUE(near_rel(b.inertia.z(), b.mass * 1.1 * 1.1, 1e-15));  // m k^2: measured 0 (one product)
  EXPECT_EQ(b.centre_of_mass.z(), 0.15);
  EXPECT_TRUE(near_rel(b.centre_of_mass.x(), b.design.centre_of_buoyancy.x(), 1e-15));  // no trim: measured 0 (a copy)
}

TEST(ShipCase, FileHullGivesTheSameShipAsTheGeneratedOne) {
  // The case names the file this process wrote (beside the case, in the temp folder): a fixed
  // name once read a stale file an earlier run had left, and failed on a clean machine.
  const auto hull = test::temp_path("periship_ship_hull_", "hull.stl");
  ship::write_stl_binary(ship::container_hull(ship::ContainerHullParams::table1(4.3671, 0.05)), hull);
  const std::string file_case = "ship:\n  hull: {kind: file, path: " + hull.filename().string() +
                                "}\n  draft: 0.2050638260869565 m\n  speed: 0.5 m/s\nsolver: {end_time: 1 s}\n";
  const std::string gen_case =
      "ship:\n  hull: {kind: container, triangle_size: 50 mm}\n  speed: 0.5 m/s\nsolver: {end_time: 1 s}\n";
  const auto a = ship::derive_ship(*scene::read_scene(write_case("file", file_case), {}).ship);
  const auto b = ship::derive_ship(*scene::read_scene_string(gen_case, "gen.yaml", {}).ship);
  // Binary STL stores float32 coordinates (6e-8 relative each): measured 5.1e-9 on the mass and
  // 1.5e-8 on the wetted area; 1e-6, as in MeshIo.RoundTripKeepsHydrostatics.
  EXPECT_TRUE(near_rel(a.mass, b.mass, 1e-6));
  EXPECT_TRUE(near_rel(a.design.wetted_area, b.design.wetted_area, 1e-6));
}

TEST(ShipCase, InputErrorsNameFileLineAndKey) {
  using scene::error_of;
  auto read = [](const std::string& yaml) { return [yaml] { scene::read_scene_string(yaml, "c.yaml", {}); }; };
  const std::string typo = kShipOnly.substr(0, kShipOnly.find("solver:")) + "  draftt: 1 m\nsolver:\n  end_time: 1 s\n";
  const std::string e1 = error_of(read(typo));
  EXPECT_NE(e1.find("c.yaml:6: key 'ship.draftt': unknown key 'draftt' (did you mean 'draft'?)"), std::string::npos) << e1;
  const std::string unit = "ship:\n  hull: {kind: wigley}\n  speed: 3 N\nsolver: {end_time: 1 s}\n";
  const std::string e2 = error_of(read(unit));
  EXPECT_NE(e2.find("c.yaml:3: key 'ship.speed'"), std::string::npos) << e2;
  EXPECT_NE(e2.find("expected a velocity"), std::string::npos) << e2;
  const std::string both =
      "ship:\n  mode: thrust\n  thrust: 1 N\n  thrust_curve: {time: [0], force: [1 N]}\nsolver: {end_time: 1 s}\n";
  EXPECT_NE(error_of(read(both)).find("key 'ship.thrust_curve'"), std::string::npos);
  const std::string dofs = "ship:\n  speed: 1 m/s\n  dofs: heave\nsolver: {end_time: 1 s}\n";
  EXPECT_NE(error_of(read(dofs)).find("c.yaml:3: key 'ship.dofs'"), std::string::npos);
  const std::string bow = "ship:\n  hull: {kind: container_bow, bow_length: 1 m}\n  speed: 1 m/s\nsolver: {end_time: 1 s}\n";
  EXPECT_NE(error_of(read(bow)).find("c.yaml:2: key 'ship.hull.bow_length'"), std::string::npos) << error_of(read(bow));
  const std::string kin = "ship:\n  speed: 1 m/s\n  dofs: all\nsolver: {end_time: 1 s}\n";
  EXPECT_NE(error_of(read(kin)).find("c.yaml:3: key 'ship.dofs': a prescribed-speed ship is moved kinematically"),
            std::string::npos);
  const std::string draft =
      "ship:\n  hull: {kind: wigley, length: 1 m, depth: 0.05 m}\n  speed: 1 m/s\nsolver: {end_time: 1 s}\n";
  EXPECT_NE(error_of(read(draft)).find("the draft must be below the deck"), std::string::npos);
}

TEST(ShipCase, BrokenHullFileExitsWithCode2AndSaysWhere) {
  const auto hole = test::temp_path("periship_ship_hole_", "hole.obj");
  std::ofstream(hole) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                         "f 1 3 2\nf 1 4 3\nf 1 2 5\nf 2 3 5\nf 3 4 5\n";
  const std::string c = write_case("hole", "ship:\n  hull:\n    kind: file\n    path: " + hole.filename().string() +
                                               "\n  draft: 0.2 m\n  speed: 1 m/s\nsolver: {end_time: 1 s}\n");
  const test::Outcome o = test::run_periship("run " + c + " --out " + test::fresh_dir("hole").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("_hole.yaml:4: key 'ship.hull.path': bad hull mesh: " + hole.filename().string() + ":"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("not closed (a hole)"), std::string::npos) << o.output;
  const test::Outcome missing = test::run_periship(
      "check " +
      write_case("missing",
                 "ship:\n  hull: {kind: file, path: nothing.stl}\n  draft: 1 m\n  speed: 1 m/s\nsolver: {end_time: 1 s}\n"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("key 'ship.hull.path': no hull file"), std::string::npos) << missing.output;
}

TEST(ShipCase, AdrIsRefusedForAShipRun) {
  const std::string c = write_case("adr", kShipOnly + "  method: adr\n");
  const test::Outcome o = test::run_periship("run " + c + " --out " + test::fresh_dir("ship_adr").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("key 'solver.method'"), std::string::npos) << o.output;
}

TEST(ShipCase, HeaveDecayCaseOscillatesWithTheNaturalPeriod) {
  // cases/ship/heave_decay.yaml: the Wigley hull free in six degrees of freedom, released 1 mm
  // high. Period from the upward zero crossings of the heave against 2 pi sqrt(m / (rho g A_wp))
  // with the closed-form A_wp = 2/3 L B and with the mesh's (summary.json), m the mesh's.
  const auto dir = test::fresh_dir("heave_decay");
  const test::Outcome o = test::run_periship("run " + test::source_path("cases/ship/heave_decay.yaml") + " --out " +
                                             dir.string() + " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const auto t = history(dir, "time_s"), z = history(dir, "heave_m"), roll = history(dir, "roll_rad");
  std::vector<double> up;
  for (std::size_t i = 1; i < z.size(); ++i)
    if (z[i - 1] < 0 && z[i] >= 0) up.push_back(t[i - 1] + (t[i] - t[i - 1]) * -z[i - 1] / (z[i] - z[i - 1]));
  ASSERT_GE(up.size(), 8u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  const double closed = 2 * M_PI * std::sqrt(summary_value(dir, "mass_kg") / (1000.0 * 9.81 * 2.0 / 3.0 * 1.0 * 0.1));
  std::printf("heave decay case: period %.5f s, closed form %.5f (%.2e), mesh %.5f (%.2e)\n", period, closed, period / closed - 1,
              summary_value(dir, "heave_natural_period_s"), period / summary_value(dir, "heave_natural_period_s") - 1);
  // measured +2.3e-4 against the mesh's: the one-sided softening at the waterline (the mesh's
  // sections are straight between vertex levels), as in Heave.NaturalPeriodAndEnergy (+1.4e-4
  // there at 0.625 mm; it goes as the amplitude); 3.5e-4.
  EXPECT_TRUE(near_rel(period, summary_value(dir, "heave_natural_period_s"), 3.5e-4));
  // measured +2.8e-4 against the closed form: the same, plus half the mesh's A_wp deficit (1e-4); 4.5e-4.
  EXPECT_TRUE(near_rel(period, closed, 4.5e-4));
  double max_roll = 0;
  for (const double r : roll) max_roll = std::max(max_roll, std::abs(r));
  // A pure heave release of the symmetric hull excites no roll: measured 2.6e-17 rad, round-off; 1e-12.
  EXPECT_LT(max_roll, 1e-12);
}
