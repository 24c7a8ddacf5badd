#pragma once
// Scene ship section -> hull mesh, mass properties and the Ship that runs.
//   mass m = rho V(T), V the hull's displaced volume at the design draft T (level);
//   centre of mass at the centre of buoyancy's x (no trim), y = 0, and z = KG (scene) or the
//   centroid of the closed hull as a uniform solid;
//   inertia m k^2 from the scene's gyration radii, or the hull as a uniform solid of mass m
//   (principal axes taken as the ship's axes: the products of inertia are dropped);
//   ITTC wetted area S and length L: the hull's, at the design draft.
#include <cstddef>

#include "ship/ship_spec.hpp"
#include "ship/hydrostatics.hpp"
#include "ship/ship_motion.hpp"

namespace periship::ship {

struct ShipDerived {
  HullMesh hull;                       // hull frame, validated
  Hydrostatics design;                 // level at the design draft
  double mass = 0.0;                   // kg
  Vec3 centre_of_mass = Vec3::Zero();  // hull frame
  Vec3 inertia = Vec3::Zero();         // kg m^2
  double waterline_length = 0.0;       // m
  double block_coefficient = 0.0;      // V / (L B T) with the hull's L (Lpp) and B
  double heave_damping = 0.0;          // N s/m
  std::size_t triangles = 0;
};

ShipDerived derive_ship(const ShipSpec& spec);
ShipBodyConfig body_config(const ShipSpec& spec, const ShipDerived& d);
MotionConfig motion_config(const ShipSpec& spec, const ShipDerived& d);

}  // namespace periship::ship
