// The keys of the `ship:` section (hull, draft, motion, thrust, resistance, degrees of freedom,
// mass properties). A hull file is loaded and validated as it is read, so a broken mesh is an
// input error (exit 2) that names the key, and the mesh file's own line or triangle.
#include "scene/case_keys.hpp"
#include "ship/mesh_io_obj.hpp"
#include "ship/mesh_io_stl.hpp"
#include "ship/mesh_validation.hpp"
#include "ship/parametric_hull.hpp"

namespace periship::scene {
namespace {

using D = Dimension;

// Hull lengths a case may give: a 1 cm tank model to a 1 km ship (the largest ships are under
// 460 m). Outside them the hull is almost surely in the wrong unit.
constexpr double kMinHullLength = 0.01, kMaxHullLength = 1000.0;

const Names<ship::HullKind> kHulls{{"container", ship::HullKind::Container},
                                   {"container_bow", ship::HullKind::ContainerBow},
                                   {"wigley", ship::HullKind::Wigley},
                                   {"file", ship::HullKind::File}};
const Names<ship::ResistanceKind> kResistances{{"ittc1957", ship::ResistanceKind::Ittc1957},
                                               {"table", ship::ResistanceKind::Table},
                                               {"quadratic", ship::ResistanceKind::Quadratic}};
const Names<ship::MotionMode> kModes{{"prescribed_speed", ship::MotionMode::PrescribedSpeed},
                                     {"thrust", ship::MotionMode::Thrust}};
const Names<ship::Dofs> kDofs{
    {"surge", ship::Dofs::Surge}, {"surge_sway_yaw", ship::Dofs::SurgeSwayYaw}, {"all", ship::Dofs::All}};

std::shared_ptr<const ship::HullMesh> load_hull_file(Section& h, const std::filesystem::path& path, double scale) {
  const std::string ext = lower(path.extension().string());
  if (ext != ".stl" && ext != ".obj")
    throw h.error("path", "a hull file must be .stl or .obj, not '" + path.filename().string() + "'");
  if (!std::filesystem::is_regular_file(path)) throw h.error("path", "no hull file '" + path.string() + "'");
  try {
    auto mesh = std::make_shared<ship::HullMesh>(ext == ".stl" ? ship::read_stl(path) : ship::read_obj(path));
    ship::validate_mesh(*mesh, path.filename().string());
    ship::scale_mesh(*mesh, scale);
    ship::put_keel_at_zero(*mesh);
    return mesh;
  } catch (const ship::MeshError& e) {
    throw h.error("path", std::string("bad hull mesh: ") + e.what());
  }
}

void hull_keys(KeyVisitor& io, ship::HullSpec& hull, const std::filesystem::path& case_dir) {
  io.choice({"kind",
             "the paper's container ship at Table 1's proportions (the lines are periship's own: CB 0.65, a 30° raked stem, "
             "a transom; depth 19 m at 230 m assumed); its bow forward of `bow_length`, closed by a flat cut; a Wigley hull; "
             "or a mesh file"},
            hull.kind, ship::HullKind::Container, kHulls);
  Section* h = io.reading();
  io.when(hull.kind == ship::HullKind::File, "kind: file", [&] {
    std::string p = hull.path.empty() ? "" : std::filesystem::absolute(hull.path).string();
    io.text({"path", "the mesh, `.stl` (ASCII or binary) or `.obj`, relative to the case file's folder", "required"}, p, "");
    if (h && p.empty()) throw h->error("path", "a hull of kind file needs path: FILE.stl or FILE.obj");
    io.quantity({"scale", "coordinates multiplied by it; the hull must then be 1 cm to 1 km long"}, hull.scale, D::Dimensionless,
                1.0, Range::positive());
    if (!h) return;
    hull.path = std::filesystem::path(p).is_absolute() ? std::filesystem::path(p) : case_dir / p;
    hull.file_mesh = load_hull_file(*h, hull.path, hull.scale);
    const auto box = ship::bounds(*hull.file_mesh);
    hull.length = box[1].x() - box[0].x();
    hull.breadth = box[1].y() - box[0].y();
    hull.depth = box[1].z() - box[0].z();
    if (!(hull.length >= kMinHullLength && hull.length <= kMaxHullLength))
      throw h->error("scale", "the hull is " + format_quantity(hull.length, D::Length) + " long after scale " +
                                  std::to_string(hull.scale) +
                                  "; accepted: 1 cm to 1 km (a file in millimetres needs scale: 0.001)");
  });
  io.when(hull.kind != ship::HullKind::File, "kind: container, container_bow or wigley", [&] {
    io.quantity({"length", "Lpp (container) or L (Wigley)", "4.3671 m (the paper's model)"}, hull.length, D::Length, 4.3671,
                Range::between(kMinHullLength, kMaxHullLength));
    const bool wigley = hull.kind == ship::HullKind::Wigley;
    io.quantity({"breadth", "B", "container L x 32.2/230; Wigley L/10"}, hull.breadth, D::Length,
                wigley ? 0.1 * hull.length : hull.length * 32.2 / 230.0, Range::positive());
    io.quantity({"depth", "keel to deck", "container L x 19/230; Wigley 1.5 T"}, hull.depth, D::Length, 0.0,
                Range::non_negative());
    io.when(hull.kind == ship::HullKind::ContainerBow, "kind: container_bow", [&] {
      // The cut must lie aft of the entrance, where the stations are vertical planes.
      const double entrance = ship::ContainerHullParams{}.entrance_fraction * hull.length;
      io.quantity({"bow_length", "the segment's length from the forward perpendicular", "the 0.4 L entrance",
                   "from the 0.4 L entrance to L"},
                  hull.bow_length, D::Length, entrance, Range::between(entrance, hull.length));
    });
    io.quantity({"triangle_size", "target edge length of the mesh; at most 2,000 triangles along the hull", "L/100"},
                hull.triangle_size, D::Length, hull.length / 100.0, Range::positive());
    if (h && hull.length / hull.triangle_size > 2000)
      throw h->error("triangle_size", "more than 2000 triangles along the hull; make triangle_size larger");
  });
}

void thrust_keys(KeyVisitor& io, ship::TimeCurve& thrust) {
  const Key one{"thrust", "a constant thrust; give this or `thrust_curve`"};
  const Key curve{"thrust_curve", "thrust against time, linear between points"};
  const bool constant = io.given(one, thrust.times.size() == 1), table = io.given(curve, thrust.times.size() > 1);
  Section* s = io.reading();
  if (s && constant == table)
    throw s->error(constant ? "thrust_curve" : "thrust",
                   "thrust mode needs one of thrust (a force) or thrust_curve (time and force lists)");
  if (constant) {
    double f = thrust.values.empty() ? 0.0 : thrust.values.front();
    io.quantity(one, f, D::Force, kRequired, Range::non_negative());
    thrust = {{0.0}, {f}};
  }
  if (table)
    io.section(curve, [&] {
      io.list({"time", "times ≥ 0, not decreasing (a repeated time makes a step)"}, thrust.times, D::Time);
      io.list({"force", "thrusts ≥ 0, as many as times"}, thrust.values, D::Force);
      Section* c = io.reading();
      if (!c) return;
      if (thrust.times.empty() || thrust.times.size() != thrust.values.size())
        throw c->error("time", "thrust_curve needs time and force lists of equal length >= 1");
      for (std::size_t i = 0; i < thrust.times.size(); ++i) {
        if (thrust.times[i] < 0 || (i && thrust.times[i] < thrust.times[i - 1]))
          throw c->error("time", "times must be >= 0 and not decrease (a repeated time makes a step)");
        if (thrust.values[i] < 0) throw c->error("force", "thrust must be >= 0");
      }
    });
}

void resistance_keys(KeyVisitor& io, ship::ShipSpec& sp) {
  auto& m = sp.resistance;
  using K = ship::ResistanceKind;
  io.choice({"kind", "the open-water resistance R(V) a free ship feels"}, m.kind, K::Ittc1957, kResistances);
  Section* r = io.reading();
  io.when(m.kind == K::Ittc1957, "kind: ittc1957", [&] {
    io.quantity({"form_factor", "k in R = ½ ρ S V² (1 + k) C_F, C_F = 0.075 / (log₁₀ Re − 2)²"}, m.form_factor, D::Dimensionless,
                0.0, Range::between(0.0, 2.0));
    // m^2/s has no unit of its own in case files: a bare SI number.
    io.quantity({"kinematic_viscosity", "ν in m²/s, a bare number (fresh water at 15 °C by default)"}, m.kinematic_viscosity,
                D::Dimensionless, 1.1386e-6, Range::positive());
    const Key area{"wetted_area", "S", "the hull's at the design draft"};
    sp.wetted_area_given = io.given(area, sp.wetted_area_given);
    if (sp.wetted_area_given) io.quantity(area, m.wetted_area, D::Area, 0.0, Range::positive());
  });
  io.when(m.kind == K::Table, "kind: table", [&] {
    io.list({"speed", "R(V), linear between points: speeds positive and increasing", "required"}, m.speeds, D::Velocity);
    io.list({"force", "the resistance at each speed: ≥ 0, not decreasing, the last positive", "required"}, m.forces, D::Force);
    if (!r) return;
    if (m.speeds.empty() || m.speeds.size() != m.forces.size())
      throw r->error("speed", "a resistance table needs speed and force lists of equal length >= 1");
    for (std::size_t i = 0; i < m.speeds.size(); ++i) {
      if (!(m.speeds[i] > (i ? m.speeds[i - 1] : 0.0))) throw r->error("speed", "speeds must be positive and increasing");
      if (!(m.forces[i] >= (i ? m.forces[i - 1] : 0.0)))
        throw r->error("force", "resistance must be >= 0 and not decrease with speed");
    }
    if (!(m.forces.back() > 0)) throw r->error("force", "the resistance at the last speed must be positive");
  });
  io.when(m.kind == K::Quadratic, "kind: quadratic", [&] {
    io.quantity({"speed", "R = force x (V / speed)²"}, m.reference_speed, D::Velocity, kRequired, Range::positive());
    io.quantity({"force", "the resistance at that speed"}, m.reference_force, D::Force, kRequired, Range::positive());
  });
  io.derived();
}

void ship_keys(KeyVisitor& io, ship::ShipSpec& sp, const std::filesystem::path& case_dir) {
  Section* s = io.reading();
  auto& h = sp.hull;
  io.section({"hull", "the hull's shape; a hull file is checked when it is read, and its keel put at z = 0"},
             [&] { hull_keys(io, h, case_dir); });
  const bool file = h.kind == ship::HullKind::File;
  const double default_draft = h.kind == ship::HullKind::Wigley ? 0.0625 * h.length : file ? 0.0 : h.length * 10.8 / 230.0;
  io.quantity({"draft", "design draft T, below the depth: the mass is ρ_w times the volume below it",
               "container L x 10.8/230; Wigley 0.0625 L; required for `file`"},
              sp.draft, D::Length, file ? kRequired : std::optional<double>(default_draft), Range::positive());
  if (s && h.depth == 0.0)  // Table 1 has no depth: 19 m at 230 m is assumed; a Wigley hull 1.5 T
    h.depth = h.kind == ship::HullKind::Wigley ? 1.5 * sp.draft : h.length * 19.0 / 230.0;
  if (s && !(sp.draft < h.depth))
    throw s->error("draft", "the draft must be below the deck (hull depth " + format_quantity(h.depth, D::Length) + ")");
  io.choice({"mode",
             "a kinematic body placed exactly on X(t) (the ice cannot slow it), or a dynamic one pushed by a thrust against its "
             "resistance"},
            sp.mode, ship::MotionMode::PrescribedSpeed, kModes);
  io.quantity({"ramp_time", "a half-cosine start of the prescribed speed, or of the thrust"}, sp.ramp_time, D::Time, 0.0,
              Range::non_negative());
  const bool prescribed = sp.mode == ship::MotionMode::PrescribedSpeed;
  io.quantity({"speed", "the prescribed speed, or in thrust mode the surge speed at t = 0",
               "required for `prescribed_speed`; 0 in `thrust`"},
              sp.speed, D::Velocity, prescribed ? kRequired : std::optional<double>(0.0), Range::non_negative());
  io.when(!prescribed, "mode: thrust", [&] { thrust_keys(io, sp.thrust); });
  io.section({"resistance", "the open-water resistance of a free ship"}, [&] { resistance_keys(io, sp); });
  io.quantity({"added_mass_surge", "added mass in surge, a fraction of the mass"}, sp.added_mass_surge, D::Dimensionless, 0.0,
              Range::between(0.0, 10.0));
  io.quantity({"added_mass_heave", "added mass in heave, a fraction of the mass"}, sp.added_mass_heave, D::Dimensionless, 0.0,
              Range::between(0.0, 10.0));
  io.quantity({"heave_damping_ratio", "linear heave damping, a fraction of critical; needs `dofs: all`"}, sp.heave_damping_ratio,
              D::Dimensionless, 0.0, Range::between(0.0, 10.0));
  io.choice({"dofs",
             "the free degrees of freedom; `all` adds heave, roll and pitch from the hull clipped at the waterline every step. "
             "A prescribed-speed ship takes `surge` only"},
            sp.dofs, ship::Dofs::Surge, kDofs);
  if (s && prescribed && sp.dofs != ship::Dofs::Surge)
    throw s->error("dofs",
                   "a prescribed-speed ship is moved kinematically in surge and held otherwise: use dofs: surge, "
                   "or mode: thrust for free sway, yaw, heave, roll and pitch");
  const Key radii{"gyration_radii", "k_xx, k_yy, k_zz, each > 0", "the hull as a uniform solid"};
  if (io.given(radii, sp.gyration_radii.has_value())) {
    Vec3 k = sp.gyration_radii.value_or(Vec3{0, 0, 0});
    io.vector3(radii, k, D::Length, Vec3{0, 0, 0});
    for (const double v : k)
      if (s && !(v > 0)) throw s->error("gyration_radii", "gyration radii must be positive lengths [k_xx, k_yy, k_zz]");
    sp.gyration_radii = k;
  }
  const Key kg{"kg", "height of the centre of mass above the keel, at most the depth", "the hull solid's centroid"};
  if (io.given(kg, sp.kg.has_value())) {
    double v = sp.kg.value_or(0.0);
    io.quantity(kg, v, D::Length, 0.0, Range::positive());
    sp.kg = v;
  }
  io.quantity({"start_x", "world x of the hull frame's origin (midship, keel) at t = 0"}, sp.start_x, D::Length, 0.0);
  io.quantity({"start_y", "world y of the hull frame's origin at t = 0"}, sp.start_y, D::Length, 0.0);
  io.quantity({"initial_heave", "start this far above the floating position; needs `dofs: all`"}, sp.initial_heave, D::Length,
              0.0);
  for (const auto& [key, v] : {std::pair{"initial_heave", sp.initial_heave}, {"heave_damping_ratio", sp.heave_damping_ratio}})
    if (s && v != 0.0 && sp.dofs != ship::Dofs::All) throw s->error(key, "heave is held unless dofs: all");
  // Absent (0): set once the case is read (read_scene.cpp).
  io.quantity({"water_density", "among ice with water, equal to `water.density`", "`water.density`, or 1000 kg/m³ without water"},
              sp.water_density, D::Density, 0.0, Range::positive());
  io.quantity({"gravity", "g"}, sp.gravity, D::Acceleration, 9.81, Range::positive());
  io.derived();
}

}  // namespace

void visit_ship(KeyVisitor& io, Scene& sc) {
  const Key key{"ship",
                "a ship: with no `bodies`, in calm open water; with ice bodies, a coupled run. The hull frame's origin is at "
                "midship on the keel, x towards the bow; the ship sails along +x, floating at its draft below `water.level`",
                "no section: no ship"};
  if (!io.given(key, sc.ship.has_value())) return;
  if (!sc.ship) sc.ship.emplace();
  io.section(key, [&] { ship_keys(io, *sc.ship, sc.file.parent_path()); });
}

std::string_view to_string(ship::MotionMode m) { return name_of(kModes, m); }
std::string_view to_string(ship::Dofs d) { return name_of(kDofs, d); }

}  // namespace periship::scene
