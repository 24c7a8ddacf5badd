#include "coupling/hull_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace periship::coupling {

using ship::Vec3;

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, TriangleFeature* feature) {
  // Ericson 2005, section 5.1.5: find the Voronoi region of p (vertex, edge or face).
  auto found = [&](TriangleFeature f, const Vec3& q) {
    if (feature) *feature = f;
    return q;
  };
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return found(TriangleFeature::VertexA, a);
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return found(TriangleFeature::VertexB, b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return found(TriangleFeature::EdgeAB, a + (d1 / (d1 - d3)) * ab);
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return found(TriangleFeature::VertexC, c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return found(TriangleFeature::EdgeCA, a + (d2 / (d2 - d6)) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return found(TriangleFeature::EdgeBC, b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b));
  // Inside the face: the paper's case, u >= 0, v >= 0, u + v <= 1 (eqs 19-22).
  const double denom = 1.0 / (va + vb + vc);
  return found(TriangleFeature::Face, a + ab * (vb * denom) + ac * (vc * denom));
}

HullSearch::HullSearch(const ship::HullMesh& body_mesh, double radius)
    : mesh_(body_mesh), radius_(radius), reach_(radius * (1.0 + kSkinRadii)) {
  const ship::HullMesh& mesh = mesh_;
  const std::size_t nt = mesh.triangles.size();
  vertex_normal_.assign(mesh.vertices.size(), Vec3::Zero());
  std::map<std::pair<int, int>, Vec3> edge_sum;
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3 n = mesh.area_vector(t).normalized();
    face_normal_.push_back(n);
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = mesh.vertices[tri[k]];
      const Vec3 e1 = (mesh.vertices[tri[(k + 1) % 3]] - v).normalized(), e2 = (mesh.vertices[tri[(k + 2) % 3]] - v).normalized();
      vertex_normal_[tri[k]] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * n;
      const int i = tri[k], j = tri[(k + 1) % 3];
      // try_emplace with an explicit zero: Eigen leaves a default-constructed vector unset.
      edge_sum.try_emplace({std::min(i, j), std::max(i, j)}, Vec3::Zero()).first->second += n;
    }
  }
  auto edge_normal = [&](int i, int j) { return edge_sum.at({std::min(i, j), std::max(i, j)}); };
  for (const auto& tri : mesh.triangles)
    edge_normal_.push_back({edge_normal(tri[0], tri[1]), edge_normal(tri[1], tri[2]), edge_normal(tri[2], tri[0])});
  auto [lo, hi] = ship::bounds(mesh);
  lo.array() -= reach_;
  hi.array() += reach_;
  // Cells about one mean edge long (at least two contact radii), at most ~2 million of them.
  cell_ = std::max(2.0 * radius_, ship::mean_edge_length(mesh));
  const Vec3 size = hi - lo;
  while ((std::ceil(size.x() / cell_) * std::ceil(size.y() / cell_) * std::ceil(size.z() / cell_)) > 2e6) cell_ *= 1.25;
  for (int d = 0; d < 3; ++d) dims_[d] = std::max(1L, static_cast<long>(std::ceil(size[d] / cell_)));
  grid_min_ = lo;
  const std::size_t cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  std::vector<std::vector<std::int32_t>> bins(cells);
  auto coord = [&](double v, int d) {
    return std::clamp(static_cast<long>(std::floor((v - grid_min_[d]) / cell_)), 0L, dims_[d] - 1);
  };
  // Each triangle's bounding box, for its bins here and its grown box per slot below.
  std::vector<Vec3> box_lo(nt), box_hi(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    box_lo[t] = box_hi[t] = mesh.vertices[mesh.triangles[t][0]];
    for (const int v : mesh.triangles[t]) {
      box_lo[t] = box_lo[t].cwiseMin(mesh.vertices[v]);
      box_hi[t] = box_hi[t].cwiseMax(mesh.vertices[v]);
    }
    const Vec3 tlo = box_lo[t] - Vec3::Constant(reach_), thi = box_hi[t] + Vec3::Constant(reach_);
    for (long k = coord(tlo.z(), 2); k <= coord(thi.z(), 2); ++k)
      for (long j = coord(tlo.y(), 1); j <= coord(thi.y(), 1); ++j)
        for (long i = coord(tlo.x(), 0); i <= coord(thi.x(), 0); ++i)
          bins[static_cast<std::size_t>((k * dims_[1] + j) * dims_[0] + i)].push_back(static_cast<std::int32_t>(t));
  }
  cell_start_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) {
    cell_start_[c + 1] = cell_start_[c] + static_cast<std::int64_t>(bins[c].size());
    max_per_cell_ = std::max(max_per_cell_, bins[c].size());
  }
  cell_triangles_.reserve(static_cast<std::size_t>(cell_start_.back()));
  for (const auto& b : bins) cell_triangles_.insert(cell_triangles_.end(), b.begin(), b.end());
  // The closest point on a triangle is computed with rounding; a margin far above it and far
  // below the radius keeps every triangle nearer than reach_ inside its grown box.
  const double rounding = 1e-9 * (1.0 + (hi - lo).norm());
  const double margin = reach_ + rounding;
  // A clearance's floats (coordinates within the grid, |q| <= its diagonal) are off by at most
  // 2^-24 of the diagonal each; with the distances' rounding, that is what the room loses.
  room_margin_ = 2.0 * std::sqrt(3.0) * (hi - lo).norm() * std::ldexp(1.0, -24) + 2.0 * rounding;
  slot_box_.reserve(cell_triangles_.size());
  for (const std::int32_t t : cell_triangles_) {
    const Vec3 &tlo = box_lo[t], &thi = box_hi[t];
    slot_box_.push_back(
        {{tlo.x() - margin, tlo.y() - margin, tlo.z() - margin}, {thi.x() + margin, thi.y() + margin, thi.z() + margin}});
  }
  broad_ = HullBroadPhase(grid_min_, cell_, dims_, cell_start_);
}

const Vec3& HullSearch::pseudo_normal(std::int32_t t, TriangleFeature feature) const {
  const auto& tri = mesh_.triangles[t];
  switch (feature) {
    case TriangleFeature::Face: break;
    case TriangleFeature::VertexA: return vertex_normal_[tri[0]];
    case TriangleFeature::VertexB: return vertex_normal_[tri[1]];
    case TriangleFeature::VertexC: return vertex_normal_[tri[2]];
    case TriangleFeature::EdgeAB: return edge_normal_[t][0];
    case TriangleFeature::EdgeBC: return edge_normal_[t][1];
    case TriangleFeature::EdgeCA: return edge_normal_[t][2];
  }
  return face_normal_[t];
}

bool HullSearch::search(const Vec3& q, Hit& hit, bool within_radius_only, double* room) const {
  const double skin = reach_ - radius_;
  if (room) *room = skin;  // outside the grid or in an empty cell: no triangle within reach_
  long idx[3];
  for (int d = 0; d < 3; ++d) {
    const double u = (q[d] - grid_min_[d]) / cell_;
    // Outside the grown hull box, or not a number (the broad phase keeps NaN points for this
    // search to drop; written so that a NaN fails, rather than cast to a cell index).
    if (!(u >= 0.0 && u < static_cast<double>(dims_[d]))) return false;
    idx[d] = static_cast<long>(u);
  }
  const std::size_t cell = static_cast<std::size_t>((idx[2] * dims_[1] + idx[1]) * dims_[0] + idx[0]);
  struct {
    double d2 = std::numeric_limits<double>::infinity();
    Vec3 point = Vec3::Zero();
    std::int32_t t = -1;
    TriangleFeature feature = TriangleFeature::Face;
  } best;  // the nearest so far
  for (std::int64_t s = cell_start_[cell]; s < cell_start_[cell + 1]; ++s) {
    if (within_radius_only) {
      const GrownBox& b = slot_box_[static_cast<std::size_t>(s)];
      if (q.x() < b.lo[0] || q.x() > b.hi[0] || q.y() < b.lo[1] || q.y() > b.hi[1] || q.z() < b.lo[2] || q.z() > b.hi[2])
        continue;
    }
    const std::int32_t t = cell_triangles_[s];
    TriangleFeature feature;
    const auto& tri = mesh_.triangles[t];
    const Vec3 c = closest_point_on_triangle(q, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]], &feature);
    const double d2 = (q - c).squaredNorm();
    if (d2 < best.d2) best = {d2, c, t, feature};
  }
  if (best.t < 0) return false;
  // Every triangle within reach_ of q is binned in its cell and, in the within-radius search,
  // passes the box test: so none is nearer than min(best, reach_). The room lost to the
  // distance's rounding is in room_margin_.
  if (room) *room = std::max(0.0, std::min(std::sqrt(best.d2), reach_) - radius_);
  // Beyond the radius, a subset's nearest triangle need not be the hull's, and its normal could
  // call an outside point inside: only contacts within the radius are answered.
  if (within_radius_only && best.d2 >= radius_ * radius_) return false;
  const Vec3& pseudo = pseudo_normal(best.t, best.feature);
  const Vec3 away = q - best.point;
  const double r = std::sqrt(best.d2);
  const bool inside = away.dot(pseudo) < 0.0;
  hit.distance = inside ? -r : r;
  hit.normal = (inside || r < 1e-12 * cell_) ? Vec3(pseudo.normalized()) : Vec3(away / r);
  hit.point = best.point;
  if (inside && room) *room = 0.0;
  return hit.distance < radius_;
}

bool HullSearch::start(std::size_t n) {
  if (was_in_contact_.size() == n) return false;
  was_in_contact_.assign(n, 0);
  clearance_.assign(n, Clearance{});  // room 0: every point is searched once
  return true;
}

bool HullSearch::touches(std::size_t i, const Vec3& q, bool first_call, Hit& hit) {
  Clearance& seen = clearance_[i];
  const Vec3 from_grid = q - grid_min_;
  if (!was_in_contact_[i] && seen.room > 0.0f) {
    // Moved less than its room relative to the hull since its last search: no triangle
    // can be within the radius, so that search would say "not touching".
    const Vec3 moved = from_grid - Vec3(seen.x, seen.y, seen.z);
    const double room = static_cast<double>(seen.room);
    if (moved.squaredNorm() < room * room) return false;
  }
  double room = 0.0;
  // The search within the radius first, even for a point that touched the step before: it
  // tests a few triangles, not the cell's every one, and when it finds a contact that is
  // the full search's answer (see nearest_within_radius). Only a point it misses that
  // touched before (now deep inside, or just let go) needs the full search.
  bool touching = search(q, hit, /*within_radius_only=*/!first_call, &room);
  if (!touching && !first_call && was_in_contact_[i]) touching = search(q, hit, false, &room);
  was_in_contact_[i] = touching;
  room = touching ? 0.0 : room - room_margin_;
  seen = {static_cast<float>(from_grid.x()), static_cast<float>(from_grid.y()), static_cast<float>(from_grid.z()),
          room > 0.0 ? static_cast<float>(room) : 0.0f};
  return touching;
}

}  // namespace periship::coupling
