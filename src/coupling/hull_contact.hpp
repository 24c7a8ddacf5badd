#pragma once
// Ship-ice contact: hull triangles against ice points (paper section 4.3, eqs 17-23).
//
// The paper's two-stage judgement (distance to the triangle's plane under the contact radius,
// eqs 17-18, then the projection inside the triangle, eqs 19-22) is the face case of the
// closest point on a triangle. Here every point takes its closest point on the whole hull
// (faces, edges and vertices, Ericson 2005, Real-Time Collision Detection 5.1.5), so a point
// sliding across an edge feels no jump and cannot slip between two triangles.
//
// With s the point's signed distance to the hull (negative inside) and n the direction away
// from the hull (from the closest point, or the face normal once inside), the force density on
// the ice point for s < r_sh is eq 23 made repulsive and dimensionally consistent, the hull
// acting as a mirror point of the same volume V_i:
//   f = c_sh (1 - s / r_sh) V_i n        (N/m^3; c_sh = 5 c, r_sh = dx / 2 by default)
// plus optional normal damping -2 zeta sqrt(rho k) u_n, k = c_sh V_i / r_sh, and Coulomb
// friction -mu |f_n| u_t / max(|u_t|, 1 mm/s) against the sliding velocity u_t relative to the
// hull. The ship takes minus the sum of V_i f (eq 24), as a wrench about its centre of mass.
#include <array>
#include <cstdint>
#include <vector>

#include "coupling/hull_broad_phase.hpp"
#include "peri/particles.hpp"
#include "ship/hull_mesh.hpp"
#include "ship/hydrostatics.hpp"

namespace periship::coupling {

struct HullContactOptions {
  double stiffness_factor = 5.0;  // c_sh / c (paper, after Madenci & Oterkus 2014)
  double radius_factor = 0.5;     // r_sh / dx
  double friction = 0.0;          // Coulomb mu along the hull (0 in the paper)
  double damping_ratio = 0.0;     // zeta of the normal contact spring (0: none)
};

// Which part of a triangle holds the closest point.
enum class TriangleFeature { Face, VertexA, VertexB, VertexC, EdgeAB, EdgeBC, EdgeCA };

// Closest point on triangle (a, b, c) to p (Ericson's Voronoi-region walk); the feature it lies
// on goes to *feature when given.
ship::Vec3 closest_point_on_triangle(const ship::Vec3& p, const ship::Vec3& a, const ship::Vec3& b, const ship::Vec3& c,
                                     TriangleFeature* feature = nullptr);

struct HullContactResult {
  ship::Wrench on_ship;            // force on the hull and its torque about the centre of mass, world
  std::size_t points_in_contact = 0;
  double potential_energy = 0.0;   // J, sum of 1/2 c_sh V_i^2 r_sh (1 - s/r_sh)^2 (linear beyond kMaxOverlap)
  double max_penetration = 0.0;    // largest r_sh - s over the contacts, m
};

class HullContact {
 public:
  // Largest overlap 1 - s/r_sh whose force grows with depth: one contact radius inside the
  // hull's surface. Regular contacts stay at overlap < 1 (s > 0).
  static constexpr double kMaxOverlap = 2.0;
  // body_mesh: the hull in the ship's body frame (origin at the centre of mass).
  // micromodulus: c of the ice; spacing: the ice lattice spacing dx; density: rho_i.
  HullContact(const ship::HullMesh& body_mesh, const HullContactOptions& options, double micromodulus, double spacing,
              double density);

  // Adds the contact force densities to p.fx/fy/fz for the hull at body pose `pose` moving at
  // `velocity` (centre of mass) and `angular_velocity` (world). Returns the reaction on the ship.
  // The sum runs over the contacts in point order, so it is the same for any thread count.
  // Only the points `which` visits (all by default; sleeping floes are far from the hull).
  HullContactResult add_forces(peri::Particles& p, const ship::Pose& pose, const ship::Vec3& velocity,
                               const ship::Vec3& angular_velocity, peri::PointFilter which = {});

  // The exact search for one point q in the body frame: its signed distance to the hull and
  // the direction away from it, taken from the nearest of the triangles binned in q's cell
  // (the first of least distance in cell order). False when q is outside the grid, its cell is
  // empty or it is farther than the contact radius outside. Public for the broad phase's test.
  struct Hit {
    double distance = 0.0;  // signed: negative inside the hull
    ship::Vec3 normal = ship::Vec3::Zero();
  };
  bool nearest(const ship::Vec3& q, Hit& hit) const;
  // The same answer for every q that is not deeper inside the hull than the contact radius,
  // faster: a triangle is tested only when q lies in its box grown by the radius and the skin,
  // as every triangle nearer than the radius must. A q deep inside is then missed (no triangle
  // that near), so add_forces gives the full search to a point this misses that was in contact
  // the step before: no point crosses the radius in one step (it moves ~1e-3 of it).
  bool nearest_within_radius(const ship::Vec3& q, Hit& hit) const;

  // The skin, in contact radii: triangles are binned, and their boxes grown, by the radius plus
  // the skin, so a search also tells how far (up to the skin) a point that does not touch is
  // from touching. A point then skips the search until it has moved that far relative to
  // the hull: on 5.1, a point two radii or more from the hull, passed by the bow at 3.6 m/s,
  // skips about 430 steps.
  static constexpr double kSkinRadii = 1.0;

  // Checkpoints: per ice point, whether it touched at the last call (empty before the first).
  // Restoring it makes the next call search as the uninterrupted run's would: the rooms
  // restart at 0, so every point is searched once, and skipping is exact.
  const std::vector<std::uint8_t>& touched() const { return was_in_contact_; }
  void restore_touched(std::vector<std::uint8_t> touched) {
    was_in_contact_ = std::move(touched);
    clearance_.assign(was_in_contact_.size(), Clearance{});
  }

  double contact_radius() const { return radius_; }
  double stiffness() const { return c_sh_; }
  std::size_t triangles_per_cell_max() const { return max_per_cell_; }
  const HullBroadPhase& broad_phase() const { return broad_; }

 private:
  // room (when given): a lower bound on how far q may move before it could touch, m (0 when
  // it touches; at most the skin).
  bool search(const ship::Vec3& q, Hit& hit, bool within_radius_only, double* room = nullptr) const;

  ship::HullMesh mesh_;
  std::vector<ship::Vec3> face_normal_;
  std::vector<ship::Vec3> vertex_normal_;                // angle-weighted pseudo-normals
  std::vector<std::array<ship::Vec3, 3>> edge_normal_;   // per triangle: edges ab, bc, ca
  HullContactOptions options_;
  double c_sh_, radius_, density_;
  double reach_;  // radius + skin: how far from a triangle it is binned and its box grown
  // Triangles binned in the body frame: a uniform grid over the hull's bounds grown by reach_;
  // a triangle sits in every cell its grown box touches.
  ship::Vec3 grid_min_ = ship::Vec3::Zero();
  double cell_ = 1.0;
  std::array<long, 3> dims_{1, 1, 1};
  std::vector<std::int64_t> cell_start_;
  std::vector<std::int32_t> cell_triangles_;
  // Per slot of cell_triangles_: that triangle's box grown by reach_ (and a rounding margin),
  // in slot order so that a cell's boxes are read in one stream.
  struct GrownBox {
    double lo[3], hi[3];
  };
  std::vector<GrownBox> slot_box_;
  std::size_t max_per_cell_ = 0;
  // Per ice point: 1 if it was in contact at the last call (when the search within the radius
  // misses it, it gets the full search, which also finds a point deep inside). Empty before
  // the first call: every point then gets the full search.
  std::vector<std::uint8_t> was_in_contact_;
  // Per ice point: where it was (body frame, from grid_min_) when last searched, and how far it
  // could then move without touching, less the rounding of these floats (room_margin_).
  // Points whose body-frame move since is shorter skip the search. Floats: 16 bytes a point.
  struct Clearance {
    float x = 0.0f, y = 0.0f, z = 0.0f, room = 0.0f;
  };
  std::vector<Clearance> clearance_;
  double room_margin_ = 0.0;
  HullBroadPhase broad_;
};

}  // namespace periship::coupling
