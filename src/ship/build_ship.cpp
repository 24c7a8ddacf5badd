#include "ship/build_ship.hpp"

#include <algorithm>
#include <cmath>

#include "ship/mesh_validation.hpp"
#include "ship/parametric_hull.hpp"
#include "ship/wigley_hull.hpp"

namespace periship::ship {
namespace {

// x extent of the hull below z = level (vertices below and edge crossings).
double waterline_length(const HullMesh& m, double level) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const Vec3& a = m.vertices[t[e]];
      const Vec3& b = m.vertices[t[(e + 1) % 3]];
      if (a.z() <= level) {
        lo = std::min(lo, a.x());
        hi = std::max(hi, a.x());
      }
      if ((a.z() < level) != (b.z() < level)) {
        const double x = a.x() + (b.x() - a.x()) * (level - a.z()) / (b.z() - a.z());
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  return hi > lo ? hi - lo : 0.0;
}

}  // namespace

std::string_view to_string(HullKind k) {
  switch (k) {
    case HullKind::Container: return "container";
    case HullKind::ContainerBow: return "container_bow";
    case HullKind::Wigley: return "wigley";
    case HullKind::File: return "file";
  }
  return "?";
}

ShipDerived derive_ship(const ShipSpec& s) {
  ShipDerived d;
  const HullSpec& h = s.hull;
  if (h.kind == HullKind::Wigley) {
    d.hull = wigley_hull({h.length, h.breadth, s.draft, h.depth, h.triangle_size});
  } else if (h.kind == HullKind::File) {
    d.hull = *h.file_mesh;
  } else {
    ContainerHullParams p = ContainerHullParams::table1(h.length, h.triangle_size);
    p.breadth = h.breadth;
    p.depth = h.depth;
    if (h.kind == HullKind::ContainerBow) p.bow_length = h.bow_length;
    d.hull = container_hull(p);
  }
  validate_mesh(d.hull, std::string(to_string(s.hull.kind)) + " hull");
  d.triangles = d.hull.triangles.size();
  Pose level;
  level.translation = Vec3(0, 0, -s.draft);  // keel at -T: the design waterline at z = 0
  d.design = hydrostatics(d.hull, level);
  d.design.centre_of_buoyancy.z() += s.draft;  // back to the hull frame (above the keel)
  d.mass = s.water_density * d.design.volume;
  const SolidProperties solid = solid_properties(d.hull);
  d.centre_of_mass = Vec3(d.design.centre_of_buoyancy.x(), 0.0, s.kg ? *s.kg : solid.centroid.z());
  if (s.gyration_radii) {
    for (int a = 0; a < 3; ++a) d.inertia[a] = d.mass * (*s.gyration_radii)[a] * (*s.gyration_radii)[a];
  } else {
    // Uniform solid of mass m, moved from its centroid to the centre of mass (parallel axes).
    const Vec3 r = d.centre_of_mass - solid.centroid;
    const Eigen::Matrix3d I = solid.inertia * (d.mass / solid.volume) +
                              d.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    d.inertia = I.diagonal();
  }
  d.waterline_length = waterline_length(d.hull, s.draft);
  const auto box = bounds(d.hull);
  const double lpp = s.hull.kind == HullKind::File ? d.waterline_length : s.hull.length;
  d.block_coefficient = d.design.volume / (lpp * (box[1].y() - box[0].y()) * s.draft);
  const double k = s.water_density * s.gravity * d.design.waterplane_area;
  d.heave_damping = 2.0 * s.heave_damping_ratio * std::sqrt(k * d.mass * (1.0 + s.added_mass_heave));
  return d;
}

ShipBodyConfig body_config(const ShipSpec& s, const ShipDerived& d) {
  return {.hull = d.hull,
          .mass = d.mass,
          .centre_of_mass = d.centre_of_mass,
          .inertia = d.inertia,
          .hull_origin = Vec3(s.start_x, s.start_y, s.water_level - s.draft + s.initial_heave),
          .dofs = s.dofs,
          .kinematic = s.mode == MotionMode::PrescribedSpeed,
          .hydrostatics = s.dofs == Dofs::All,
          .water_density = s.water_density,
          .gravity = s.gravity,
          .water_level = s.water_level,
          .added_mass_surge = s.added_mass_surge * d.mass,
          .added_mass_heave = s.added_mass_heave * d.mass,
          .heave_damping = d.heave_damping,
          .initial_surge_speed = s.mode == MotionMode::Thrust ? s.speed : 0.0};
}

MotionConfig motion_config(const ShipSpec& s, const ShipDerived& d) {
  MotionConfig m{s.mode, s.speed, s.ramp_time, s.thrust, s.resistance};
  m.resistance.water_density = s.water_density;
  if (!s.wetted_area_given) m.resistance.wetted_area = d.design.wetted_area;
  m.resistance.length = d.waterline_length;
  return m;
}

}  // namespace periship::ship
