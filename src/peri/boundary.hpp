#pragma once
// Boundary conditions on named regions of points: a closed set, so an enum and a switch over
// plain structs rather than a class hierarchy.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "peri/lattice.hpp"
#include "peri/particles.hpp"

namespace periship::peri {

enum class ConditionKind {
  Fixed,      // chosen components of displacement and velocity held at 0 (also supports)
  Velocity,   // chosen components move at a prescribed velocity (the paper's indenter)
  BodyForce,  // a body-force density added to every point of the region (eq 1, b)
};

struct BoundaryCondition {
  ConditionKind kind = ConditionKind::Fixed;
  std::string region;                // the region's name, for reports
  std::vector<std::int32_t> points;  // indices of the region's points
  std::array<bool, 3> components{true, true, true};
  Vec3 value{0, 0, 0};   // velocity (m/s) or force density (N/m^3)
  double ramp_time = 0;  // smooth half-cosine start over this time, s (0: a step)
};

// Points whose reference position lies in the box (faces included, with a tolerance of
// 1e-9 of the box size so lattice points on a face are not lost to round-off).
std::vector<std::int32_t> points_in_box(const Particles& p, const Box& box);

// Adds the body-force densities at time t to the force arrays.
void add_body_forces(Particles& p, const std::vector<BoundaryCondition>& bcs, double t);
// Sets the positions of constrained points at time t (reference + prescribed displacement).
void constrain_positions(Particles& p, const std::vector<BoundaryCondition>& bcs, double t);
// Sets the velocities of constrained points at time t.
void constrain_velocities(Particles& p, const std::vector<BoundaryCondition>& bcs, double t);
// Whether point components are constrained: flags[3*i + d] (for solvers that must skip them).
std::vector<std::uint8_t> constrained_components(std::size_t n, const std::vector<BoundaryCondition>& bcs);

// Power (W) the boundary conditions put into the body at time t: -R_c . v_c(t) for each
// velocity condition (R_c its reaction from `reactions`, the prescribed components only) plus
// sum V_i b(t) . v_i over each body-force region. The ledger's boundary work (peri/ledger.hpp).
double boundary_power(const Particles& p, const std::vector<BoundaryCondition>& bcs, const std::vector<Vec3>& reactions,
                      double t);
// Kinetic energy (J) of the prescribed velocity components of velocity conditions: the work the
// constraint does is the power above plus the change of this (it also accelerates the region).
double constrained_kinetic_energy(const Particles& p, const std::vector<BoundaryCondition>& bcs, double density);

// Force (N) on the points of a region from the force arrays: sum V_i f_i. Called right after
// the bond forces, it is the reaction the rest of the body exerts on the region.
Vec3 region_force(const Particles& p, const std::vector<std::int32_t>& points);

}  // namespace periship::peri
