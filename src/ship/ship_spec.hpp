#pragma once
// What a case says of the ship: hull, draft, motion mode, propulsion and resistance, degrees of
// freedom and mass properties (the `ship:` section of a case, scene/ship_keys.cpp).
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "ship/hull_mesh.hpp"
#include "ship/resistance.hpp"
#include "ship/ship_body.hpp"
#include "ship/ship_motion.hpp"

namespace periship::ship {

enum class HullKind { Container, ContainerBow, Wigley, File };

// The kind's name as a case spells it.
std::string_view to_string(HullKind);

struct HullSpec {
  HullKind kind = HullKind::Container;
  double length = 4.3671;                     // Lpp (container) or L (wigley), m; the paper's model by default
  double breadth = 0.0;                       // m; 0: Table 1's B/Lpp (container) or L/10 (wigley)
  double depth = 0.0;                         // keel to deck, m; 0: Table 1 ratio (container) or 1.5 T (wigley)
  double triangle_size = 0.0;                 // target edge length, m (default length / 100); not for files
  double bow_length = 0.0;                    // container_bow: segment length from the FP, m (>= the 0.4 Lpp entrance)
  std::filesystem::path path;                 // file: STL or OBJ, resolved against the case's folder
  double scale = 1.0;                         // file: coordinates multiplied by this
  std::shared_ptr<const HullMesh> file_mesh;  // file: loaded and validated when read
};

struct ShipSpec {
  HullSpec hull;
  double draft = 0.0;  // design draft T, m; 0: Table 1's T/Lpp (container), B*0.625 (wigley)
  MotionMode mode = MotionMode::PrescribedSpeed;
  double speed = 0.0;          // prescribed speed, or (thrust mode) the surge speed at t = 0, m/s
  double ramp_time = 0.0;      // s: smooth start of the prescribed speed, or of the thrust
  TimeCurve thrust;            // N (a constant is one point)
  ResistanceModel resistance;  // wetted area and length filled from the hull if not given
  bool wetted_area_given = false;
  double added_mass_surge = 0.0;     // coefficient a_x / m
  double added_mass_heave = 0.0;     // coefficient a_z / m
  double heave_damping_ratio = 0.0;  // fraction of critical heave damping
  Dofs dofs = Dofs::Surge;
  std::optional<std::array<double, 3>> gyration_radii;  // k_xx, k_yy, k_zz, m; absent: from the hull
  std::optional<double> kg;                             // height of the centre of mass above the keel, m; absent: hull solid
  double initial_heave = 0.0;                           // start this far above the design floating position, m
  double start_x = 0.0, start_y = 0.0;                  // world x, y of the hull frame's origin (midship, keel) at t = 0, m
  double water_level = 0.0;                             // z of the calm water: the scene's water.level when there is water
  double water_density = 1000.0;  // kg/m^3 (fresh water of a model tank); the scene's water.density if not given
  double gravity = 9.81;          // m/s^2
};

}  // namespace periship::ship
