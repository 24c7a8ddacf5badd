#include "ship/mesh_loft.hpp"

#include <cassert>

#include "ship/mesh_weld.hpp"

namespace periship::ship {
namespace {

// Full loop of a station: the half section, then the mirrored points back down to the keel.
std::vector<Vec3> full_loop(const HalfSection& h) {
  std::vector<Vec3> loop(h.begin(), h.end());
  for (std::size_t k = h.size() - 2; k >= 1; --k) loop.emplace_back(h[k].x(), -h[k].y(), h[k].z());
  return loop;
}

void add(HullMesh& m, int a, int b, int c) {
  if (a != b && b != c && a != c) m.triangles.push_back({a, b, c});
}

void cap(HullMesh& m, VertexWelder& weld, const std::vector<int>& ids, bool reverse) {
  std::vector<int> ring;  // distinct consecutive vertices of the loop
  for (const int id : ids)
    if (ring.empty() || ring.back() != id) ring.push_back(id);
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  // A station on the centreline (a stem) is a line or a point: nothing to close.
  bool on_centreline = true;
  for (const int id : ring) on_centreline = on_centreline && m.vertices[id].y() == 0.0;
  if (ring.size() < 3 || on_centreline) return;
  Vec3 c = Vec3::Zero();
  for (const int id : ring) c += m.vertices[id];
  const int centre = weld.index(c / static_cast<double>(ring.size()));
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const int a = ring[k], b = ring[(k + 1) % ring.size()];
    reverse ? add(m, centre, b, a) : add(m, centre, a, b);
  }
}

}  // namespace

HullMesh loft(const std::vector<HalfSection>& stations) {
  assert(stations.size() >= 2);
  HullMesh m;
  VertexWelder weld(m);
  std::vector<std::vector<int>> ids;
  for (const auto& s : stations) {
    std::vector<int> row;
    for (const Vec3& p : full_loop(s)) row.push_back(weld.index(p));
    ids.push_back(row);
  }
  const std::size_t n = ids.front().size();
  for (std::size_t i = 0; i + 1 < ids.size(); ++i)
    for (std::size_t k = 0; k < n; ++k) {
      const int a = ids[i][k], b = ids[i][(k + 1) % n], c = ids[i + 1][(k + 1) % n], d = ids[i + 1][k];
      add(m, a, b, c);
      add(m, a, c, d);
    }
  cap(m, weld, ids.front(), true);
  cap(m, weld, ids.back(), false);
  if (signed_volume(m) < 0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

}  // namespace periship::ship
