#include "scene/case_reader.hpp"

#include <gtest/gtest.h>

#include "scene/error_of.hpp"

#include <functional>
#include <string>

namespace periship::scene {
namespace {

const char* const kCase =
    "solver:\n"
    "  safety_factor: 0.8\n"
    "material:\n"
    "  E: 1 GPa\n"
    "bodies:\n"
    "  - spacing: 5 mm\n"
    "  - spacing: 6 mm\n";

Section load() { return Section::load_string(kCase, "case.yaml"); }

TEST(Override, ReplacesExistingValues) {
  Section root = load();
  root.apply_override("solver.safety_factor=0.5");
  root.apply_override("material.E=2 GPa");
  root.apply_override("bodies[1].spacing=4 mm");
  EXPECT_EQ(root.child("solver").quantity("safety_factor", Dimension::Dimensionless, 0), 0.5);
  EXPECT_EQ(root.child("material").quantity("E", Dimension::Pressure, std::nullopt), 2e9);
  auto bodies = root.children("bodies");
  EXPECT_EQ(bodies[0].quantity("spacing", Dimension::Length, 0), 0.005);
  EXPECT_EQ(bodies[1].quantity("spacing", Dimension::Length, 0), 0.004);
}

TEST(Override, CreatesKeysAndSections) {
  Section root = load();
  root.apply_override("solver.end_time=2 s");
  root.apply_override("ship.hull.draft = 1.5 m");  // spaces around '=' are fine
  root.apply_override("ship.position=[1, 2, 3 m]");
  Section solver = root.child("solver");
  EXPECT_EQ(solver.quantity("end_time", Dimension::Time, 0), 2.0);
  EXPECT_EQ(solver.quantity("safety_factor", Dimension::Dimensionless, 0), 0.8);
  EXPECT_NO_THROW(solver.finish());
  ASSERT_TRUE(root.has_child("ship"));
  Section ship = root.child("ship");
  EXPECT_EQ(ship.child("hull").quantity("draft", Dimension::Length, 0), 1.5);
  EXPECT_EQ(ship.vector3("position", Dimension::Length, {})[2], 3.0);
  // The last override of a key wins.
  root.apply_override("solver.end_time=3 s");
  EXPECT_EQ(root.child("solver").quantity("end_time", Dimension::Time, 0), 3.0);
}

TEST(Override, ValueErrorsNameTheAssignment) {
  Section root = load();
  root.apply_override("solver.safety_factor=-1");
  root.apply_override("bodies[0].spacing=4 mps");
  EXPECT_EQ(error_of([&] { root.child("solver").quantity("safety_factor", Dimension::Dimensionless, 0, Range::positive()); }),
            "--set solver.safety_factor=-1: key 'solver.safety_factor': must be > 0 (got -1)");
  EXPECT_EQ(error_of([&] { root.children("bodies")[0].quantity("spacing", Dimension::Length, 0); }),
            "--set bodies[0].spacing=4 mps: key 'bodies[0].spacing': unknown unit \"mps\"; "
            "accepted for a length: m, mm, cm, km");
  // Values still from the file keep their file line.
  EXPECT_EQ(error_of([&] { root.children("bodies")[1].quantity("spacing", Dimension::Time, 0); }),
            "case.yaml:7: key 'bodies[1].spacing': \"6 mm\" has unit \"mm\", which is a length; "
            "expected a time (accepted units: s, ms, us, min, h)");
}

TEST(Override, UnknownKeyFromOverrideNamesTheAssignment) {
  Section root = load();
  root.apply_override("solver.safty_factor=0.5");
  Section solver = root.child("solver");
  solver.quantity("safety_factor", Dimension::Dimensionless, 0);
  EXPECT_EQ(error_of([&] { solver.finish(); }),
            "--set solver.safty_factor=0.5: key 'solver.safty_factor': unknown key "
            "'safty_factor' (did you mean 'safety_factor'?)");
}

TEST(Override, MalformedAssignments) {
  Section root = load();
  const auto check = [&](const std::string& assignment, const std::string& expected) {
    try {
      root.apply_override(assignment);
      ADD_FAILURE() << "no error for " << assignment;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--set") << assignment;
      EXPECT_EQ(e.line(), 0) << assignment;
      EXPECT_EQ(std::string(e.what()), expected) << assignment;
    }
  };
  check("solver.safety_factor", "--set: expected KEY.PATH=VALUE, got \"solver.safety_factor\"");
  check("=3", "--set: expected KEY.PATH=VALUE, got \"=3\" (the key path is empty)");
  check("solver..dt=3", "--set: key 'solver..dt': malformed key path: empty key name in the path");
  check("bodies[x].spacing=3",
        "--set: key 'bodies[x].spacing': malformed key path: an index must be a whole number "
        "in brackets, such as [0]");
  check("solver.safety_factor.x=1",
        "--set: key 'solver.safety_factor.x': 'solver.safety_factor' is \"0.8\", not a mapping, "
        "so it has no key 'x'");
  check("bodies[5].spacing=1", "--set: key 'bodies[5].spacing': 'bodies' has 2 entries, so it has no entry [5]");
  check("bodies.spacing=1",
        "--set: key 'bodies.spacing': 'bodies' is a sequence; pick an entry with bodies[N], so "
        "it has no key 'spacing'");
  check("solver=3",
        "--set: key 'solver': 'solver' is a mapping; set its keys one at a time "
        "(solver.KEY=VALUE)");
  check("solver.dt=", "--set: key 'solver.dt': no value after '='");
  check("solver.dt=[1, 2",
        "--set: key 'solver.dt': value \"[1, 2\" is not valid YAML: "
        "end of sequence flow not found");
  // Nothing was changed by the failed attempts.
  EXPECT_EQ(root.child("solver").quantity("safety_factor", Dimension::Dimensionless, 0), 0.8);
}

TEST(Override, TildeRemovesAKey) {
  Section root = load();
  root.apply_override("solver.safety_factor=~");
  EXPECT_FALSE(root.child("solver").has("safety_factor"));
  root.apply_override("material.E=null");
  EXPECT_FALSE(root.child("material").has("E"));
  // Removing what is not there changes nothing and creates no section.
  root.apply_override("ship.thrust=~");
  EXPECT_FALSE(root.has_child("ship"));
  EXPECT_NE(error_of([&] { root.apply_override("bodies[0]=~"); }).find("cannot be removed"), std::string::npos);
}

TEST(Override, OnlyOnTheRoot) {
  Section root = load();
  Section solver = root.child("solver");
  EXPECT_THROW(solver.apply_override("dt=1"), std::logic_error);
}

}  // namespace
}  // namespace periship::scene
