#include "scene/case_reader.hpp"

#include <gtest/gtest.h>

#include "scene/error_of.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <unistd.h>  // getpid: a temp file name unique to this run
#include "temp_files.hpp"

namespace periship::scene {
namespace {

Section load(const std::string& yaml) { return Section::load_string(yaml, "case.yaml"); }

TEST(InputErrorFormat, FileLineKeyMessage) {
  const InputError e("case.yaml", 12, "solver.dt", "must be > 0");
  EXPECT_STREQ(e.what(), "case.yaml:12: key 'solver.dt': must be > 0");
  EXPECT_EQ(e.file(), "case.yaml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "solver.dt");
  EXPECT_EQ(e.message(), "must be > 0");
  // Unknown line and whole-file errors leave those parts out.
  EXPECT_STREQ(InputError("x.yaml", 0, "", "the case file is empty").what(), "x.yaml: the case file is empty");
}

TEST(CaseReader, QuantitiesFromNumbersAndUnitStrings) {
  Section s = load("spacing: 70 mm\nE: 2e9\nspeed: \"7 kn\"\n");
  EXPECT_EQ(s.quantity("spacing", Dimension::Length, 1.0), 0.07);
  EXPECT_EQ(s.quantity("E", Dimension::Pressure, std::nullopt, Range::positive()), 2e9);
  EXPECT_EQ(s.quantity("speed", Dimension::Velocity, 0.0), 7.0 * 1852.0 / 3600.0);
  EXPECT_EQ(s.quantity("absent", Dimension::Time, 0.25), 0.25);
  EXPECT_TRUE(s.has("E"));
  EXPECT_FALSE(s.has("nope"));
  EXPECT_NO_THROW(s.finish());
}

TEST(CaseReader, UnitErrorsNameFileLineAndKey) {
  Section ship = load("name: test\nship:\n  speed: 3 mps\n  mass: 7 kg\n").child("ship");
  EXPECT_EQ(error_of([&] { ship.quantity("speed", Dimension::Velocity, 0); }),
            "case.yaml:3: key 'ship.speed': unknown unit \"mps\"; accepted for a velocity: "
            "m/s, mm/s, cm/s, km/h, kn");
  EXPECT_EQ(error_of([&] { ship.quantity("mass", Dimension::Velocity, 0); }),
            "case.yaml:4: key 'ship.mass': \"7 kg\" has unit \"kg\", which is a mass; expected "
            "a velocity (accepted units: m/s, mm/s, cm/s, km/h, kn)");
}

TEST(CaseReader, RequiredQuantityMissing) {
  Section root = load("solver:\n  dt: 1 ms\n");
  Section solver = root.child("solver");
  EXPECT_EQ(error_of([&] { solver.quantity("end_time", Dimension::Time, std::nullopt); }),
            "case.yaml:1: key 'solver.end_time': required key is missing; expected a time "
            "(accepted units: s, ms, us, min, h)");
}

TEST(CaseReader, RangeErrorsInSi) {
  Section s = load("a: -3\nb: -3000 mm\nc: 1.5\nd: 0\ne: 150 %\n");
  EXPECT_EQ(error_of([&] { s.quantity("a", Dimension::Length, 1, Range::positive()); }),
            "case.yaml:1: key 'a': must be > 0 (got -3 m)");
  EXPECT_EQ(error_of([&] { s.quantity("b", Dimension::Length, 1, Range::non_negative()); }),
            "case.yaml:2: key 'b': must be >= 0 (got -3000 mm = -3 m)");
  EXPECT_EQ(error_of([&] { s.quantity("c", Dimension::Length, 1, Range::between(0.1, 1)); }),
            "case.yaml:3: key 'c': must be in [0.1 m, 1 m] (got 1.5 m)");
  EXPECT_EQ(error_of([&] {
              s.quantity("d", Dimension::Time, 1, {0, 1, false, false});
            }),
            "case.yaml:4: key 'd': must be in (0, 1 s) (got 0 s)");
  EXPECT_EQ(error_of([&] { s.quantity("e", Dimension::Dimensionless, 1, Range::between(0, 1)); }),
            "case.yaml:5: key 'e': must be in [0, 1] (got 150 % = 1.5)");
  // The bounds themselves are accepted when inclusive.
  EXPECT_EQ(s.quantity("d", Dimension::Time, 1, Range::non_negative()), 0.0);
}

TEST(CaseReader, UnknownKeySuggestsNearestWithLine) {
  Section root = load(
      "solver:\n"
      "  dt: 1 ms\n"
      "  end_time: 2 s\n"
      "  safty_factor: 0.4\n");
  Section solver = root.child("solver");
  solver.quantity("dt", Dimension::Time, 0);
  solver.quantity("end_time", Dimension::Time, 0);
  solver.quantity("safety_factor", Dimension::Dimensionless, 0.5);  // absent, but queried
  const std::string what = error_of([&] { solver.finish(); });
  EXPECT_NE(what.find(":4:"), std::string::npos) << what;
  EXPECT_NE(what.find("solver.safty_factor"), std::string::npos) << what;
  EXPECT_EQ(what,
            "case.yaml:4: key 'solver.safty_factor': unknown key 'safty_factor' "
            "(did you mean 'safety_factor'?)");
  try {
    solver.finish();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "solver.safty_factor");
  }
}

TEST(CaseReader, UnknownKeyWithoutCloseMatchListsAcceptedKeys) {
  Section s = load("dt: 1\nhorizon: 3\nbanana: 2\n");
  s.quantity("dt", Dimension::Time, 0);
  s.quantity("horizon", Dimension::Length, 0);
  EXPECT_EQ(error_of([&] { s.finish(); }), "case.yaml:3: key 'banana': unknown key 'banana' (accepted here: dt, horizon)");
}

TEST(CaseReader, FinishChecksOnlyItsOwnLevel) {
  Section root = load("solver:\n  dtt: 1\nname: x\n");
  Section solver = root.child("solver");
  root.text("name", "");
  EXPECT_NO_THROW(root.finish());  // the typo is one level down
  solver.quantity("dt", Dimension::Time, 0);
  EXPECT_EQ(error_of([&] { solver.finish(); }), "case.yaml:2: key 'solver.dtt': unknown key 'dtt' (did you mean 'dt'?)");
  // A second view of the same child shares the record of read keys.
  Section again = root.child("solver");
  again.quantity("dtt", Dimension::Time, 0);
  EXPECT_NO_THROW(solver.finish());
}

TEST(CaseReader, DuplicateKeyIsAnError) {
  Section s = load("dt: 1\nhorizon: 3\ndt: 2\n");
  s.quantity("dt", Dimension::Time, 0);
  s.quantity("horizon", Dimension::Length, 0);
  EXPECT_EQ(error_of([&] { s.finish(); }), "case.yaml:3: key 'dt': duplicate key (first given on line 1)");
}

TEST(CaseReader, WrongYamlTypes) {
  Section s = load("E:\n  value: 3\nlist: [1, 2]\nname: [a]\nempty:\n");
  EXPECT_EQ(error_of([&] { s.quantity("E", Dimension::Pressure, 0); }),
            "case.yaml:2: key 'E': expected a pressure (accepted units: Pa, kPa, MPa, GPa), "
            "got a mapping");
  EXPECT_EQ(error_of([&] { s.quantity("list", Dimension::Dimensionless, 0); }),
            "case.yaml:3: key 'list': expected a number, got a sequence");
  EXPECT_EQ(error_of([&] { s.text("name", ""); }), "case.yaml:4: key 'name': expected text, got a sequence");
  EXPECT_EQ(error_of([&] { s.quantity("empty", Dimension::Length, 0); }),
            "case.yaml:5: key 'empty': has no value; expected a length "
            "(accepted units: m, mm, cm, km)");
  EXPECT_EQ(error_of([&] { s.child("list"); }),
            "case.yaml:3: key 'list': expected a mapping of indented 'key: value' lines, "
            "got a sequence");
}

TEST(CaseReader, IntegerIsStrict) {
  Section s = load("a: 2.5\nb: abc\nc: +12\nd: 0\ne: 1e3\n");
  EXPECT_EQ(error_of([&] { s.integer("a", 0, 0, 100); }), "case.yaml:1: key 'a': \"2.5\" is not a whole number");
  EXPECT_EQ(error_of([&] { s.integer("b", 0, 0, 100); }), "case.yaml:2: key 'b': \"abc\" is not a whole number");
  EXPECT_THROW(s.integer("e", 0, 0, 10000), InputError);
  EXPECT_EQ(s.integer("c", 0, 0, 100), 12);
  EXPECT_EQ(s.integer("missing", 7, 0, 100), 7);
  EXPECT_EQ(error_of([&] { s.integer("d", 0, 1, 64); }), "case.yaml:4: key 'd': must be in [1, 64] (got 0)");
}

TEST(CaseReader, FlagIsTrueOrFalseOnly) {
  Section s = load("a: true\nb: false\nc: yes\n");
  EXPECT_TRUE(s.flag("a", false));
  EXPECT_FALSE(s.flag("b", true));
  EXPECT_TRUE(s.flag("missing", true));
  EXPECT_EQ(error_of([&] { s.flag("c", false); }), "case.yaml:3: key 'c': expected true or false, got \"yes\"");
}

TEST(CaseReader, ChoiceListsAllowedAndSuggests) {
  Section s = load("integrator: implict\nname: Floe 1\n");
  EXPECT_EQ(error_of([&] {
              s.choice("integrator", "explicit", {"explicit", "implicit"});
            }),
            "case.yaml:1: key 'integrator': unknown value \"implict\"; accepted values: "
            "explicit, implicit (did you mean \"implicit\"?)");
  EXPECT_EQ(s.choice("scheme", "verlet", {"verlet", "euler"}), "verlet");
  EXPECT_EQ(s.text("name", ""), "Floe 1");
  EXPECT_EQ(s.text("missing", "dflt"), "dflt");
}

TEST(CaseReader, Vector3AndLists) {
  Section s = load(
      "position: [1 m, 20 cm, 0]\n"
      "short: [1, 2]\n"
      "bad:\n"
      "  - 1\n"
      "  - 2 kg\n"
      "  - 3\n"
      "depths: [1 m, 2 m, 300 cm, 4]\n");
  const auto p = s.vector3("position", Dimension::Length, std::array<double, 3>{0, 0, 0});
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1], 0.2);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_EQ(s.vector3("missing", Dimension::Length, std::array<double, 3>{4, 5, 6})[2], 6.0);
  EXPECT_EQ(error_of([&] { s.vector3("short", Dimension::Length, {}); }), "case.yaml:2: key 'short': expected 3 values, got 2");
  EXPECT_EQ(error_of([&] { s.vector3("bad", Dimension::Length, std::nullopt); }),
            "case.yaml:5: key 'bad[1]': \"2 kg\" has unit \"kg\", which is a mass; expected a "
            "length (accepted units: m, mm, cm, km)");
  EXPECT_EQ(s.quantity_list("depths", Dimension::Length), (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
  EXPECT_TRUE(s.quantity_list("missing_list", Dimension::Length).empty());
  EXPECT_THROW(s.vector3("absent", Dimension::Length, std::nullopt), InputError);
}

TEST(CaseReader, MissingChildReadsDefaults) {
  Section root = load("name: x\n");
  EXPECT_FALSE(root.has_child("solver"));
  Section solver = root.child("solver");
  EXPECT_EQ(solver.path(), "solver");
  EXPECT_EQ(solver.quantity("dt", Dimension::Time, 1e-4), 1e-4);
  EXPECT_EQ(solver.integer("threads", 4, 1, 64), 4);
  EXPECT_TRUE(solver.children("bodies").empty());
  EXPECT_NO_THROW(solver.finish());
  // A scalar where a section belongs is reported rather than ignored.
  EXPECT_THROW(root.has_child("name"), InputError);
}

TEST(CaseReader, ChildrenHaveIndexedPaths) {
  Section root = load(
      "bodies:\n"
      "  - name: a\n"
      "    size: 2 m\n"
      "  - name: b\n"
      "    size: -1 m\n"
      "    sise: 3\n");
  auto bodies = root.children("bodies");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[1].path(), "bodies[1]");
  EXPECT_EQ(bodies[0].quantity("size", Dimension::Length, 0, Range::positive()), 2.0);
  EXPECT_EQ(error_of([&] { bodies[1].quantity("size", Dimension::Length, 0, Range::positive()); }),
            "case.yaml:5: key 'bodies[1].size': must be > 0 (got -1 m)");
  bodies[1].text("name", "");
  EXPECT_EQ(error_of([&] { bodies[1].finish(); }),
            "case.yaml:6: key 'bodies[1].sise': unknown key 'sise' (did you mean 'size'?)");
  EXPECT_EQ(error_of([&] { bodies[1].quantity("mass", Dimension::Mass, std::nullopt); }),
            "case.yaml:4: key 'bodies[1].mass': required key is missing; expected a mass "
            "(accepted units: kg, t)");
}

TEST(CaseReader, ChildrenMustBeMappings) {
  Section root = load("bodies:\n  - name: a\n  - 3\nsolver: [1]\n");
  EXPECT_EQ(error_of([&] { root.children("bodies"); }),
            "case.yaml:3: key 'bodies[1]': expected a mapping of 'key: value' lines, got \"3\"");
  EXPECT_THROW(root.children("solver"), InputError);
}

TEST(CaseReader, ErrorHelperLocatesKey) {
  Section s = load("spacing: 5 mm\nhorizon: 3 mm\n");
  const InputError e = s.error("horizon", "must exceed spacing");
  EXPECT_STREQ(e.what(), "case.yaml:2: key 'horizon': must exceed spacing");
}

TEST(CaseReader, SyntaxErrorsAndBadRoots) {
  EXPECT_EQ(error_of([] { load("a: 1\nb: [1, 2\nc: 3\n"); }).rfind("case.yaml:", 0), 0u);
  try {
    load("a: 1\nb:\n  - x\n c: 2\n");
    FAIL() << "expected a syntax error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.message().rfind("YAML syntax error: ", 0), 0u) << e.message();
  }
  EXPECT_EQ(error_of([] { load(""); }), "case.yaml: the case file is empty");
  EXPECT_EQ(error_of([] { load("- 1\n- 2\n"); }),
            "case.yaml:1: the top level must be a mapping of 'key: value' lines, got a sequence");
  EXPECT_THROW(load("a: 1\n---\nb: 2\n"), InputError);
}

TEST(CaseReader, LoadFile) {
  EXPECT_EQ(error_of([] { Section::load_file("/nonexistent/dir/case.yaml"); }),
            "/nonexistent/dir/case.yaml: cannot open case file: No such file or directory");
  const auto path = periship::test::temp_path("periship_case_reader_test_", "case.yaml");
  {
    std::ofstream out(path);
    out << "# comment\nsolver:\n  dt: 2 ms\n  dtt: 1\n";
  }
  Section root = Section::load_file(path);
  Section solver = root.child("solver");
  EXPECT_EQ(solver.quantity("dt", Dimension::Time, 0), 2e-3);
  EXPECT_EQ(error_of([&] { solver.finish(); }), path.string() + ":4: key 'solver.dtt': unknown key 'dtt' (did you mean 'dt'?)");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace periship::scene
