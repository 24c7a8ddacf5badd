#pragma once
// The water acting on ice points: gravity, buoyancy (paper eqs 14-16) and drag, which the
// paper leaves out. All are force densities (N/m^3) added to the points' force arrays.
//
// Drag, per point and per face of its lattice cell that is exposed (no intact bond to the
// face neighbour) and wet, with u the point's velocity relative to the current:
//  - form drag, quadratic: each exposed wet face with normal n along axis a takes
//      F_a = -1/4 rho_w C_d A_face |u_a| u_a,
//    the standard 1/2 rho_w C_d A |u| u split equally between the leading and trailing faces
//    (a point does not know which of its faces leads, and a floe's rising face is dry);
//    per axis, so a floe moving along x is held by its x-facing faces only.
//  - skin drag, linear, on the wet lower face: F_t = -rho_w k_s A_face u_t (horizontal u_t).
// Defaults: C_d = 1.0, about Hoerner's 1.05 for a cube face-on (Hoerner 1965, Fluid-Dynamic
// Drag, ch. 3); k_s = 5.5e-3 m/s, the ice-ocean drag coefficient 5.5e-3 (McPhee 1980; Hibler
// 1979) of the quadratic law rho_w C_w |u| u linearised at 1 m/s, the ship-speed scale.
// Added mass is not modelled.
#include <array>
#include <cstdint>
#include <vector>

#include "peri/bonds.hpp"
#include "peri/lattice.hpp"
#include "peri/particles.hpp"

namespace periship::forces {

using peri::Vec3;  // the ice side's one vector type (docs/design.md, Habits)

struct WaterSpec {
  bool gravity = true;   // -rho_i g on every point (eq 14)
  bool buoyancy = true;  // +rho_w g l_w / Delta (eqs 15-16)
  bool drag = true;
  double level = 0.0;                  // z of the waterline plane, m
  double density = 1025.0;             // rho_w, kg/m^3
  double gravity_accel = 9.81;         // g, m/s^2 (acts along -z)
  Vec3 current{0.0, 0.0, 0.0};         // water velocity, m/s
  double form_drag_coefficient = 1.0;  // C_d
  double skin_drag_velocity = 5.5e-3;  // k_s, m/s
};

// Immersed length l_w of a point of size `delta` centred at height z (eq 16): 0 above the
// waterline, delta below it, linear in between.
inline double immersed_length(double z, double delta, double level) {
  const double l = level - (z - 0.5 * delta);
  return l < 0.0 ? 0.0 : (l > delta ? delta : l);
}

class WaterForces {
 public:
  // Finds each point's face neighbours (for drag) among its bonds. ice_density is rho_i.
  WaterForces(const peri::Particles& p, const peri::Bonds& b, const WaterSpec& spec, double ice_density);

  // Adds the switched-on effects to p.fx/fy/fz of the points `which` visits (all by default).
  // Drag reads which face bonds are intact.
  void add_forces(peri::Particles& p, const peri::Bonds& b, peri::PointFilter which = {}) const;

  // Potential of gravity and buoyancy, J (the energy of the conservative part):
  // sum V (rho_i g z + rho_w g / Delta * Lambda(z)), Lambda(z) = integral_z^inf l_w dz'.
  double potential_energy(const peri::Particles& p) const;
  // Net water force on all points, N (sum of V times the force density added).
  Vec3 net_force(const peri::Particles& p, const peri::Bonds& b) const;

  bool any() const { return spec_.gravity || spec_.buoyancy || spec_.drag; }
  // Power of the drag forces on the ice at the last add_forces, W (<= 0 in still water).
  double last_drag_power() const { return last_drag_power_; }
  // Checkpoints: the drag power of the last evaluation enters the next step's trapezoid rule.
  void restore_last_drag_power(double power) const { last_drag_power_ = power; }
  // Net force (sum of V times the force density) the last add_forces added, N: gravity,
  // buoyancy and drag on the points it visited, for the ice's impulse balance.
  const Vec3& last_net_force() const { return last_net_force_; }

  static constexpr std::uint16_t kNoFace = 0xFFFF;

 private:
  // Filtered: `which` has a per-point flag to test (some floes asleep).
  template <bool Gravity, bool Buoyancy, bool Drag, bool Uniform, bool Filtered>
  void add(peri::Particles& p, const peri::Bonds& b, peri::PointFilter which) const;
  static constexpr std::int64_t kBlock = 256;  // points per block of the drag-power sum

  WaterSpec spec_;
  double ice_density_;
  // Per point, for faces -x, +x, -y, +y, -z, +z: the bond to the face neighbour as an offset
  // into the point's family, or kNoFace. Built only when drag is on.
  std::vector<std::array<std::uint16_t, 6>> face_bond_;
  // Per point: which faces are exposed (bit f for face f), and the bonds' break count it was
  // read at. Reading six stiffnesses per point per step was most of the water's memory
  // traffic; the mask is read again only for a point whose bonds broke since.
  mutable std::vector<std::uint8_t> exposed_;
  mutable std::vector<std::uint32_t> exposed_at_;
  std::uint8_t exposed_faces(const peri::Bonds& b, std::size_t i) const;
  // Re-reads the mask of points lo..hi-1 whose bonds broke since it was read.
  void refresh_exposed(const peri::Bonds& b, std::size_t lo, std::size_t hi) const;
  mutable double last_drag_power_ = 0.0;
  mutable Vec3 last_net_force_{0.0, 0.0, 0.0};
  // When every point has the same spacing and volume (read at construction; points are fixed
  // in size), those two, else 0; and the point count they were read for.
  double uniform_spacing_ = 0.0, uniform_volume_ = 0.0;
  std::size_t uniform_points_ = 0;
};

}  // namespace periship::forces
