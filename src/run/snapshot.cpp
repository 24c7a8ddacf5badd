#include "run/snapshot.hpp"

#include "peri/measures.hpp"

namespace periship::run {
namespace {

// The mesh's vertices, each through `place`, as x, y, z triples.
template <class Place>
std::vector<double> vertex_triples(const ship::HullMesh& mesh, Place place) {
  std::vector<double> triples;
  triples.reserve(3 * mesh.vertices.size());
  for (const ship::Vec3& v : mesh.vertices) {
    const ship::Vec3 w = place(v);
    triples.insert(triples.end(), {w.x(), w.y(), w.z()});
  }
  return triples;
}

void write_hull_mesh(io::ResultsFile& out, const ShipAtSnapshot& ship) {
  const ship::HullMesh& mesh = *ship.body_mesh;
  const std::vector<double> vertices = vertex_triples(mesh, [](const ship::Vec3& v) { return v; });
  std::vector<std::int64_t> triangles;
  triangles.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.insert(triangles.end(), {t[0], t[1], t[2]});
  const ship::Vec3& c = ship.centre_of_mass;
  out.write_hull_mesh(vertices, triangles, {c.x(), c.y(), c.z()});
}

}  // namespace

void write_snapshot(io::ResultsFile& out, const peri::Solid& solid, const PointMotion& at, const ShipAtSnapshot* ship, double t,
                    std::int64_t step) {
  const auto& p = solid.points;
  const std::size_t n = p.size();
  std::vector<double> ux(n), uy(n), uz(n);
  for (std::size_t i = 0; i < n; ++i) {
    ux[i] = at.x[i] - p.x0[i];
    uy[i] = at.y[i] - p.y0[i];
    uz[i] = at.z[i] - p.z0[i];
  }
  const std::vector<double> damage = peri::damage(p, solid.bonds, solid.family);
  const io::SnapshotFields fields{at.x, at.y, at.z, ux, uy, uz, damage, at.vx, at.vy, at.vz};
  if (!ship) {
    out.write_snapshot(t, step, fields);
    return;
  }
  if (!out.has_hull_mesh()) write_hull_mesh(out, *ship);
  const ship::Pose& pose = ship->pose;
  const std::vector<double> vertices = vertex_triples(*ship->body_mesh, [&pose](const ship::Vec3& v) { return pose.apply(v); });
  std::vector<double> fx(n, 0.0), fy(n, 0.0), fz(n, 0.0);
  for (const coupling::HullContactPoint& c : ship->contacts) {  // one contact per point and pass
    const auto i = static_cast<std::size_t>(c.point);
    fx[i] = c.on_point.x();
    fy[i] = c.on_point.y();
    fz[i] = c.on_point.z();
  }
  io::SnapshotHull hull{.vertices = vertices, .fx = fx, .fy = fy, .fz = fz};
  for (int r = 0; r < 3; ++r) {
    hull.translation[r] = pose.translation[r];
    for (int c = 0; c < 3; ++c) hull.rotation[3 * r + c] = pose.rotation(r, c);
  }
  out.write_snapshot(t, step, fields, &hull);
}

}  // namespace periship::run
