#pragma once
// Which ice points touch the hull, and where: the triangles binned in a uniform grid in the
// body frame (a triangle in every cell its box grown by the reach touches), each point
// searching its cell's triangles, and a skin cache by which a point that does not touch skips
// its search until it has moved, relative to the hull, the room its last search found.
//
// The hull as the contact sees it: the closest point on a triangle (Ericson 2005, Real-Time
// Collision Detection 5.1.5: faces, edges and vertices, so a point sliding across an edge
// feels no jump; the paper's eqs 17-22 are the face case) and the feature's pseudo-normal n
// (Baerentzen & Aanaes 2005: face normal; sum of two on an edge; angle-weighted on a vertex),
// whose sign against p - c tells inside from outside even at a sharp stem.
#include <array>
#include <cstdint>
#include <vector>

#include "coupling/hull_broad_phase.hpp"
#include "ship/hull_mesh.hpp"

namespace periship::coupling {

// Which part of a triangle holds the closest point.
enum class TriangleFeature { Face, VertexA, VertexB, VertexC, EdgeAB, EdgeBC, EdgeCA };

// Closest point on triangle (a, b, c) to p (Ericson's Voronoi-region walk); the feature it lies
// on goes to *feature when given.
ship::Vec3 closest_point_on_triangle(const ship::Vec3& p, const ship::Vec3& a, const ship::Vec3& b, const ship::Vec3& c,
                                     TriangleFeature* feature = nullptr);

class HullSearch {
 public:
  // The skin, in contact radii: triangles are binned, and their boxes grown, by the radius plus
  // the skin, so a search also tells how far (up to the skin) a point that does not touch is
  // from touching. A point then skips the search until it has moved that far relative to the hull.
  static constexpr double kSkinRadii = 1.0;

  // body_mesh: the hull in the ship's body frame; radius: the contact radius r_sh.
  HullSearch(const ship::HullMesh& body_mesh, double radius);

  // The exact search for one point q in the body frame: its signed distance to the hull and
  // the direction away from it, taken from the nearest of the triangles binned in q's cell
  // (the first of least distance in cell order). False when q is outside the grid, its cell is
  // empty or it is farther than the contact radius outside.
  struct Hit {
    double distance = 0.0;  // signed: negative inside the hull
    ship::Vec3 normal = ship::Vec3::Zero();
    ship::Vec3 point = ship::Vec3::Zero();  // the closest point on the hull surface, body frame
  };
  bool nearest(const ship::Vec3& q, Hit& hit) const { return search(q, hit, false); }
  // The same answer for every q that is not deeper inside the hull than the contact radius,
  // faster: a triangle is tested only when q lies in its box grown by the radius and the skin,
  // as every triangle nearer than the radius must. A q deep inside is then missed (no triangle
  // that near), so `touches` gives the full search to a point this misses that was in contact
  // the step before: no point crosses the radius in one step (it moves ~1e-3 of it).
  bool nearest_within_radius(const ship::Vec3& q, Hit& hit) const { return search(q, hit, true); }

  // Sizes the per-point memory for n points; true on the first call (every point: full search).
  bool start(std::size_t n);
  // Whether ice point i, at q in the body frame, touches (hit: where): skipped while it has
  // moved less than its room since its last search, else searched and its room remembered.
  // Calls for distinct points may run at once.
  bool touches(std::size_t i, const ship::Vec3& q, bool first_call, Hit& hit);

  // Checkpoints: per ice point, whether it touched at the last call (empty before the first).
  // Restoring it makes the next call search as the uninterrupted run's would: the rooms
  // restart at 0, so every point is searched once, and skipping is exact.
  const std::vector<std::uint8_t>& touched() const { return was_in_contact_; }
  void restore_touched(std::vector<std::uint8_t> touched) {
    was_in_contact_ = std::move(touched);
    clearance_.assign(was_in_contact_.size(), Clearance{});
  }

  double radius() const { return radius_; }
  std::size_t triangles_per_cell_max() const { return max_per_cell_; }
  const HullBroadPhase& broad_phase() const { return broad_; }

 private:
  // room (when given): a lower bound on how far q may move before it could touch, m (0 when
  // it touches; at most the skin).
  bool search(const ship::Vec3& q, Hit& hit, bool within_radius_only, double* room = nullptr) const;
  const ship::Vec3& pseudo_normal(std::int32_t t, TriangleFeature feature) const;

  ship::HullMesh mesh_;  // body frame
  std::vector<ship::Vec3> face_normal_, vertex_normal_;
  std::vector<std::array<ship::Vec3, 3>> edge_normal_;  // per triangle: edges ab, bc, ca
  double radius_;
  double reach_;  // radius + skin: how far from a triangle it is binned and its box grown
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
  std::vector<std::uint8_t> was_in_contact_;  // per ice point: touched at the last call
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
