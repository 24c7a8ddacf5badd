#pragma once
// Ship-ice contact (paper section 4.3, eqs 17-24): each ice point within r_sh of the hull
// (hull_search.hpp: signed distance s, negative inside, and direction n away from the hull)
// takes contact_law.hpp's force density, the hull a mirror point of the same volume V_i:
//   f = c_sh (1 - s / r_sh) V_i n        (N/m^3; c_sh = 5 c, r_sh = dx / 2 by default)
// with optional damping and friction against the velocity relative to the hull. The ship
// takes minus the sum of V_i f (eq 24), as a wrench about its centre of mass.
#include "coupling/hull_search.hpp"
#include "forces/contact_law.hpp"
#include "peri/particles.hpp"
#include "peri/point_ranges.hpp"
#include "ship/hydrostatics.hpp"

namespace periship::coupling {

struct HullContactOptions {
  double stiffness_factor = 5.0;  // c_sh / c (paper, after Madenci & Oterkus 2014)
  double radius_factor = 0.5;     // r_sh / dx
  double friction = 0.0;          // Coulomb mu along the hull (0 in the paper)
  double damping_ratio = 0.0;     // zeta of the normal contact spring (0: none)
};

struct HullContactResult {
  ship::Wrench on_ship;  // force on the hull and its torque about the centre of mass, world
  std::size_t points_in_contact = 0;
  double potential_energy = 0.0;  // J, sum of 1/2 c_sh V_i^2 r_sh (1 - s/r_sh)^2 (linear beyond kMaxOverlap)
  double max_penetration = 0.0;   // largest r_sh - s over the contacts, m
  // Power of the damping and friction, W (<= 0): sum of V_i (f - f_spring) . (v_i - v_hull).
  double dissipation_power = 0.0;
};

// One contact: as the hull feels it, for loads resolved over the hull's surface
// (hull_panels.hpp), and as the ice point feels it, for the snapshots of results.h5.
struct HullContactPoint {
  ship::Vec3 on_hull;                        // the closest point on the hull surface, body frame (the frame of the mesh given), m
  ship::Vec3 force;                          // the force this contact puts on the hull, body frame, N
  std::int64_t point = -1;                   // the ice point
  ship::Vec3 on_point = ship::Vec3::Zero();  // the force the hull puts on that point, world, N (V_i f)
};

// The search (and its per-point memory, for checkpoints) with the force law on top.
class HullContact : public HullSearch {
 public:
  // Largest overlap 1 - s/r_sh whose force grows with depth, one radius inside the surface: a
  // point driven deep in is pushed out gently. Regular contacts stay at overlap < 1 (s > 0).
  static constexpr double kMaxOverlap = 2.0;
  // body_mesh: the hull in the ship's body frame (origin at the centre of mass).
  // micromodulus: c of the ice; spacing: the ice lattice spacing dx; density: rho_i.
  HullContact(const ship::HullMesh& body_mesh, const HullContactOptions& options, double micromodulus, double spacing,
              double density);

  // Adds the contact force densities to p.fx/fy/fz for the hull at body pose `pose` moving at
  // `velocity` (centre of mass) and `angular_velocity` (world). Returns the reaction on the ship.
  // The sum runs over the contacts in point order, so it is the same for any thread count.
  // Only the points of `ranges`, ascending (null: all; sleeping and rigid floes are far from the
  // hull, so the coupling passes the deforming points').
  HullContactResult add_forces(peri::Particles& p, const ship::Pose& pose, const ship::Vec3& velocity,
                               const ship::Vec3& angular_velocity, const peri::PointRanges* ranges = nullptr);

  // Off by default. When on, each add_forces also lists its contacts, in the order it sums
  // them, for contacts(); the forces and the wrench it returns are the same either way.
  void keep_contacts(bool on) {
    keep_contacts_ = on;
    contacts_.clear();
  }
  const std::vector<HullContactPoint>& contacts() const { return contacts_; }

  double contact_radius() const { return radius(); }
  double stiffness() const { return law_.stiffness; }

 private:
  forces::ContactLaw law_;
  double density_;
  bool keep_contacts_ = false;
  std::vector<HullContactPoint> contacts_;  // the last add_forces' contacts, when kept
};

}  // namespace periship::coupling
