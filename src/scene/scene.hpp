#pragma once
// A validated case: plain structs with defaults, filled from a case file by read_scene().
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coupling/hull_contact.hpp"
#include "forces/ice_contact.hpp"
#include "approx/sleeping_floes.hpp"
#include "forces/water.hpp"
#include "peri/boundary.hpp"
#include "peri/lattice.hpp"
#include "peri/material.hpp"
#include "field/rubble_field.hpp"
#include "ship/ship_spec.hpp"

namespace periship::scene {

using peri::Vec3;

enum class Shape { Box, Cylinder, Polygon, Rubble };
enum class Failure { Both, CompressionOnly, None };
enum class Method { Verlet, Adr };
enum class AnalysisKind { None, Compression, Bending, BarTension, Cantilever, Resistance };

// Where a key was written: file (or "--set ...") and line, so that an error found only when
// the model is built (points exist) can still name it.
struct KeyOrigin {
  std::string file;
  int line = 0;
};

struct BodySpec {
  std::string name;
  Shape shape = Shape::Box;
  peri::Box box{};
  peri::Cylinder cylinder{};
  peri::ExtrudedPolygon polygon{};
  field::RubbleSpec rubble{};  // floes, one body each; the lower face is set at build from the water (draft)
  double spacing = 0.0;        // lattice spacing dx, m
  // Where the keys checked only when the body is built were written, for those errors.
  std::map<std::string, KeyOrigin> key_origins;
};

struct RegionSpec {
  std::string name;
  peri::Box box{};
  KeyOrigin origin;  // of its `min` (the box)
};

struct ConditionSpec {
  std::string region;
  peri::ConditionKind kind = peri::ConditionKind::Fixed;
  std::array<bool, 3> components{true, true, true};
  Vec3 velocity{0, 0, 0};       // m/s (kind velocity)
  Vec3 force{0, 0, 0};          // total force over the region, N (kind body_force)
  Vec3 force_density{0, 0, 0};  // N/m^3 (kind body_force; added to force / region volume)
  double ramp_time = 0.0;       // s
  KeyOrigin origin;             // of its `region`
};

struct ContactSpec {
  bool ice_ice = false;  // between points without an intact bond; by default on for more than one body
  forces::ContactOptions ice;
  coupling::HullContactOptions hull;  // ship-ice contact, when the case has a ship and ice
  double load_threshold = 0.0;        // N: ice-load events are up-crossings of this (0: half the peak)
};

struct SolverSpec {
  Method method = Method::Verlet;
  double safety_factor = 0.6;        // times the Silling-Askari stable step; 0.8 biases the ice load (docs/accuracy-cost.md)
  double energy_growth_limit = 0.5;  // the run guard's energy check (0: off)
  double time_step = 0.0;            // s; 0: automatic
  double end_time = 0.0;             // s (verlet)
  std::int64_t max_steps = 0;        // 0: from end_time
  double stop_after_drop = 0.0;      // stop once the load has fallen below this fraction of its peak (0: never)
  std::int64_t adr_max_iterations = 200000;
  double adr_tolerance = 1e-6;
};

struct OutputSpec {
  std::int64_t history_every = 10;     // steps between history rows
  std::int64_t snapshots = 5;          // snapshots over the run (first and last included)
  double checkpoint_interval = 300.0;  // wall-clock s between checkpoints (DIR/checkpoint.h5); 0: none
  // Steps between checkpoints, 0: none; unlike the wall clock, the same steps on every machine.
  std::int64_t checkpoint_every = 0;
  double load_filter = 0.0;  // s; 0: the time the hull takes to sail one horizon (run/load_statistics.hpp)
};

struct AnalysisSpec {
  AnalysisKind kind = AnalysisKind::None;
  std::string region;                            // the loaded region whose reaction is the load
  int axis = 2;                                  // load axis (0 x, 1 y, 2 z)
  double area = 0.0;                             // compression: loaded cross-section a^2, m^2
  double gauge_length = 0.0;                     // compression: specimen length for the strain, m
  double span = 0.0, width = 0.0, height = 0.0;  // bending (eq 11), cantilever length = span
  double force = 0.0;                            // bar/cantilever: applied end load, N
  Vec3 line_start{0, 0, 0};                      // bar/cantilever: centre line from the fixed end ...
  Vec3 line_end{0, 0, 0};                        // ... to the loaded end
  double exclude_ends = 0.0;                     // bar/cantilever: length left out at each end, m
  int deflection_axis = 2;                       // cantilever: direction of the load and deflection
  double from_x = 0.0, to_x = 0.0;               // resistance: the measuring window (run/resistance_window.hpp), m
};

struct Scene {
  std::filesystem::path file;
  std::string name;
  peri::Material material;
  Failure failure = Failure::Both;
  peri::FamilyOptions family;
  peri::StiffnessOptions stiffness;
  std::vector<BodySpec> bodies;
  std::optional<forces::WaterSpec> water;  // absent: no water
  ContactSpec contact;
  std::vector<RegionSpec> regions;
  std::vector<ConditionSpec> conditions;
  SolverSpec solver;
  OutputSpec output;
  AnalysisSpec analysis;
  std::optional<ship::ShipSpec> ship;  // the `ship:` section (ship_keys.cpp)
  approx::SleepOptions sleeping;       // the `sleeping:` section; off unless asked for
  // Origins of the keys checked only once the model is built, by dotted path
  // ("solver.end_time", "solver.steps", "solver.time_step").
  std::map<std::string, KeyOrigin> key_origins;
};

// Reads and validates a case file, with command-line overrides ("key.path=value") applied
// first. Throws scene::InputError naming the file, line and key.
Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides);
Scene read_scene_string(const std::string& yaml, const std::string& pseudo_file, const std::vector<std::string>& overrides);

// The names a case gives these choices (case_keys.cpp, ship_keys.cpp).
std::string_view to_string(AnalysisKind);
std::string_view to_string(ship::MotionMode);
std::string_view to_string(ship::Dofs);

}  // namespace periship::scene
