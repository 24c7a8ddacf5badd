#include "coupling/hull_contact.hpp"

#include <algorithm>
#include <cmath>

namespace periship::coupling {

using ship::Vec3;

HullContact::HullContact(const ship::HullMesh& body_mesh, const HullContactOptions& o, double micromodulus, double spacing,
                         double density)
    : HullSearch(body_mesh, o.radius_factor * spacing),
      law_{o.stiffness_factor * micromodulus, o.friction, o.damping_ratio, kMaxOverlap},
      density_(density) {}

HullContactResult HullContact::add_forces(peri::Particles& p, const ship::Pose& pose, const Vec3& velocity,
                                          const Vec3& angular_velocity, const peri::PointRanges* ranges) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const Eigen::Matrix3d to_body = pose.rotation.transpose();
  const double radius = contact_radius();
  // A contact found: summed below in point order, whatever the thread count.
  struct Contact {
    std::int64_t i;
    Vec3 force;  // on the ice point, N
    double energy, penetration;
    double dissipation_power;  // W, <= 0
    Vec3 on_hull;              // the closest point on the hull, body frame
  };
  // The points in chunks handed out as threads come free: the ice near the hull is a few
  // floes, whose points a static half each would leave mostly to one thread. Contacts are kept
  // per chunk and summed in chunk order, so the result is the same for any thread count. The
  // chunks are the given ranges (ascending), or all points cut every kChunk.
  constexpr std::int64_t kChunk = 1024;
  const std::int64_t chunks = ranges ? static_cast<std::int64_t>(ranges->size()) : (n + kChunk - 1) / kChunk;
  std::vector<std::vector<Contact>> found(static_cast<std::size_t>(chunks));
  const bool first_call = start(p.size());
#pragma omp parallel
  {
    std::vector<std::int32_t> kept;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t chunk = 0; chunk < chunks; ++chunk) {
      // The broad phase drops, in one vectorised pass, the points the exact search would drop
      // at once (hull_broad_phase.hpp).
      const std::int64_t first = ranges ? (*ranges)[chunk].first : chunk * kChunk;
      const std::int64_t last = ranges ? (*ranges)[chunk].second : std::min(n, first + kChunk);
      auto& mine = found[static_cast<std::size_t>(chunk)];
      kept.clear();
      broad_phase().keep(p, first, last, pose, kept);
      for (const std::int32_t i : kept) {
        const Vec3 world(p.x[i], p.y[i], p.z[i]);
        Hit hit;
        if (!touches(static_cast<std::size_t>(i), to_body * (world - pose.translation), first_call, hit)) continue;
        const Vec3 normal = pose.rotation * hit.normal;
        const double volume = p.volume[i];
        const double overlap = forces::ContactLaw::overlap(hit.distance, radius);
        const Vec3 spring = law_.normal(overlap, volume) * normal;  // force density, N/m^3
        Vec3 f = spring;
        const Vec3 u = Vec3(p.vx[i], p.vy[i], p.vz[i]) - (velocity + angular_velocity.cross(world - pose.translation));
        const double un = u.dot(normal);
        if (law_.damping_ratio > 0.0) f -= law_.damping(density_, volume, radius) * un * normal;
        if (law_.friction > 0.0) {
          const Vec3 ut = u - un * normal;
          f -= law_.slip_factor(std::max(0.0, f.dot(normal)), ut.norm()) * ut;
        }
        p.fx[i] += f.x();
        p.fy[i] += f.y();
        p.fz[i] += f.z();
        // What the spring does not return: the dashpot and friction against the velocity
        // relative to the hull, the power the ice and ship lose together.
        const double lost = law_.damping_ratio > 0.0 || law_.friction > 0.0 ? volume * (f - spring).dot(u) : 0.0;
        mine.push_back({i, volume * f, law_.energy(volume, volume, radius, overlap), radius - hit.distance, lost, hit.point});
      }
    }
  }
  HullContactResult r;
  contacts_.clear();
  for (const auto& list : found)
    for (const Contact& c : list) {
      if (keep_contacts_) contacts_.push_back({c.on_hull, to_body * (-c.force), c.i, c.force});
      const Vec3 at(p.x[c.i], p.y[c.i], p.z[c.i]);
      r.on_ship.force -= c.force;
      r.on_ship.torque -= (at - pose.translation).cross(c.force);
      r.potential_energy += c.energy;
      r.dissipation_power += c.dissipation_power;
      r.max_penetration = std::max(r.max_penetration, c.penetration);
      ++r.points_in_contact;
    }
  return r;
}

}  // namespace periship::coupling
