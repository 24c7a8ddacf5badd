// The keys of a case file outside `ship:` (ship_keys.cpp), each with its unit, default, range,
// help and field; checks of a key against others of its section follow the keys they need.
#include "scene/case_keys.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/check_scene.hpp"

namespace periship::scene {
namespace {

using D = Dimension;
constexpr std::int64_t kMaxSteps = std::int64_t{1} << 40;

const Names<Shape> kShapes{
    {"box", Shape::Box}, {"cylinder", Shape::Cylinder}, {"polygon", Shape::Polygon}, {"rubble", Shape::Rubble}};
const Names<Failure> kFailures{{"both", Failure::Both}, {"compression_only", Failure::CompressionOnly}, {"none", Failure::None}};
const Names<Method> kMethods{{"verlet", Method::Verlet}, {"adr", Method::Adr}};
const Names<AnalysisKind> kAnalyses{{"none", AnalysisKind::None},
                                    {"compression", AnalysisKind::Compression},
                                    {"bending", AnalysisKind::Bending},
                                    {"bar_tension", AnalysisKind::BarTension},
                                    {"cantilever", AnalysisKind::Cantilever},
                                    {"resistance", AnalysisKind::Resistance}};
const Names<peri::ConditionKind> kConditions{{"fixed", peri::ConditionKind::Fixed},
                                             {"velocity", peri::ConditionKind::Velocity},
                                             {"body_force", peri::ConditionKind::BodyForce}};
const Names<field::SeedPattern> kPatterns{{"random", field::SeedPattern::Random}, {"lloyd", field::SeedPattern::Lloyd}};
const Names<int> kAxes{{"x", 0}, {"y", 1}, {"z", 2}};

void material(KeyVisitor& io, Scene& sc) {
  auto& m = sc.material;
  io.quantity({"youngs_modulus", "E; bond-based PD fixes Poisson's ratio at 1/4, and the micromodulus is c = 18 K / (π δ⁴)"},
              m.youngs_modulus, D::Pressure, 1.8e9, Range::positive());
  io.quantity({"density", "ice density ρ_i"}, m.density, D::Density, 900.0, Range::positive());
  io.quantity({"critical_stretch_tension",
               "s0t: a bond breaks for ever when its stretch exceeds it (the paper's s0b, calibrated in bending)"},
              m.law.s0_tension, D::Dimensionless, 0.000625, Range::positive());
  io.quantity({"critical_stretch_compression", "s0c: a bond breaks when its stretch falls below −s0c"}, m.law.s0_compression,
              D::Dimensionless, 0.003133, Range::positive());
  io.choice(
      {"failure",
       "which limits break bonds: `compression_only` (the paper's compression test) never breaks in tension; `none` is elastic"},
      sc.failure, Failure::Both, kFailures);
}

void discretisation(KeyVisitor& io, Scene& sc) {
  io.quantity({"horizon_factor", "m: the horizon is δ = m Δx (the calibration is at 3.015)"}, sc.family.horizon_factor,
              D::Dimensionless, 3.015, Range::between(1.0, 6.0));
  io.flag({"partial_volume", "neighbours near the horizon's edge count with the fraction of their cell inside it"},
          sc.family.partial_volume, true);
  io.flag(
      {"surface_correction", "the energy-method correction of bonds near free surfaces (and of the lattice sum in the interior)"},
      sc.stiffness.surface_correction, true);
}

void box_keys(KeyVisitor& io, peri::Box& b, const char* what) {
  io.vector3({"min", "a corner of the box"}, b.min, D::Length, std::nullopt);
  io.vector3({"max", "the opposite corner: above `min` in every coordinate"}, b.max, D::Length, std::nullopt);
  if (Section* s = io.reading())
    for (int d = 0; d < 3; ++d)
      if (!(b.max[d] > b.min[d])) throw s->error("max", std::string(what) + ": max must exceed min in every coordinate");
}

// A rubble field (paper section 4.1); see field/rubble_field.hpp for the meaning of each key.
void rubble(KeyVisitor& io, field::RubbleSpec& r, double spacing) {
  Section* s = io.reading();
  r.spacing = spacing;
  auto& ch = r.channel;
  io.section({"channel", "the channel the floes fill, along x"}, [&] {
    double length = ch.x_max - ch.x_min, width = ch.y_max - ch.y_min;
    io.quantity({"x_min", "the channel's corner, x"}, ch.x_min, D::Length, 0.0);
    io.quantity({"y_min", "the channel's corner, y"}, ch.y_min, D::Length, 0.0);
    io.quantity({"length", "its extent along x; at least two spacings"}, length, D::Length, kRequired, Range::positive());
    io.quantity({"width", "its extent along y; at least two spacings"}, width, D::Length, kRequired, Range::positive());
    ch.x_max = ch.x_min + length;
    ch.y_max = ch.y_min + width;
    if (Section* c = io.reading(); c && std::min(width, length) < 2.0 * spacing)
      throw c->error(width < length ? "width" : "length", "the channel is " +
                                                              format_quantity(std::min(width, length), D::Length) +
                                                              " across, less than two lattice spacings (" +
                                                              format_quantity(2.0 * spacing, D::Length) + "): it holds no floe");
  });
  const double width = ch.y_max - ch.y_min, length = ch.x_max - ch.x_min;
  io.quantity({"thickness", "ice thickness h; a whole number of spacings (Δx = h, h/2, h/3, ...)"}, r.thickness, D::Length,
              kRequired, Range::positive());
  if (s && spacing > r.thickness * (1.0 + 1e-9))
    throw s->error("spacing", "the spacing " + format_quantity(spacing, D::Length) + " is larger than the ice thickness " +
                                  format_quantity(r.thickness, D::Length) +
                                  ": the floes would be thinner than one point; accepted: a spacing of at most the thickness "
                                  "that divides it (h, h/2, h/3, ...)");
  const double layers = r.thickness / spacing;
  if (s && (std::abs(layers - std::round(layers)) > 1e-6 || std::round(layers) < 1))
    throw s->error("thickness", "the thickness must be a whole number of spacings (" + std::to_string(layers) +
                                    " now); change thickness or spacing");
  io.quantity({"concentration", "C: the share of the channel the floes' lattice columns cover (met exactly on the lattice)"},
              r.concentration, D::Dimensionless, kRequired, {0.0, 1.0, false, true});
  io.quantity({"mean_floe_area", "A: the number of floes is round(C L W / A); at least 4 Δx², at most C x length x width"},
              r.mean_floe_area, D::Area, kRequired, Range::positive());
  const double column = spacing * spacing;  // the top-view area of one point
  // The generator (field/rubble_field.cpp) needs 4 columns a floe; said here with the numbers.
  if (s && r.mean_floe_area < 4.0 * column * (1.0 - 1e-9))
    throw s->error("mean_floe_area", "a mean floe of " + format_quantity(r.mean_floe_area, D::Area) +
                                         " holds fewer than 4 lattice columns (" +
                                         "one point covers spacing^2 = " + format_quantity(column, D::Area) +
                                         "); accepted: at least 4 spacing^2 = " + format_quantity(4.0 * column, D::Area) +
                                         ", or refine the spacing");
  if (s && r.concentration * width * length < r.mean_floe_area * (1.0 - 1e-9))
    throw s->error("mean_floe_area",
                   "the ice area C x length x width = " + format_quantity(r.concentration * width * length, D::Area) +
                       " is smaller than one mean floe; enlarge the channel or make the floes smaller");
  io.quantity({"min_floe_area",
               "no floe smaller than this (0 or from Δx² to 0.9 A): small floes are removed and the field drawn "
               "again until the mean is within 2 % of A"},
              r.min_floe_area, D::Area, 0.0, Range::non_negative());
  if (s && r.min_floe_area > 0.0 && r.min_floe_area < column * (1.0 - 1e-9))
    throw s->error("min_floe_area", "a minimum floe of " + format_quantity(r.min_floe_area, D::Area) +
                                        " is smaller than one point's area (spacing^2 = " + format_quantity(column, D::Area) +
                                        "), so it removes nothing; accepted: 0 (no minimum) or at least spacing^2");
  if (s && r.min_floe_area > 0.9 * r.mean_floe_area)
    throw s->error("min_floe_area", "the minimum floe area must stay below 0.9 of mean_floe_area (at most " +
                                        format_quantity(0.9 * r.mean_floe_area, D::Area) + "), or the mean cannot be met");
  io.choice({"pattern", "seeds uniform in the channel, or moved to their cells' centroids (a more regular field)"}, r.pattern,
            field::SeedPattern::Random, kPatterns);
  io.integer({"lloyd_iterations", "for `pattern: lloyd`"}, r.lloyd_iterations, 5, 0, 1000);
  io.integer({"seed", "the same seed gives the same field, bitwise"}, r.seed, 1, 0, std::numeric_limits<std::int64_t>::max());
  // Absent (0): set with the contact keys.
  io.quantity({"contact_radius", "lattice columns of two floes closer than this are left empty, so floes start apart",
               "`contact.ice_distance_factor` x Δx"},
              r.contact_radius, D::Length, 0.0, Range::positive());
  io.quantity({"recycle_behind",
               "a field that never ends: a floe wholly this far aft of the hull comes back in ahead of it, whole and at "
               "rest, one channel length farther on (it waits while its place is not clear); needs a ship; 0: off"},
              r.recycle_behind, D::Length, 0.0, Range::non_negative());
}

void body(KeyVisitor& io, BodySpec& b) {
  Section* s = io.reading();
  io.text({"name", "for messages and the rubble summary", "empty"}, b.name, "");
  io.choice({"shape", "a box, a cylinder along z, a prism extruded along z, or a field of Voronoi floes in a channel"}, b.shape,
            Shape::Box, kShapes);
  // At least 1 um: below it the ice is no longer a continuum, and with lengths within
  // kMaxCaseLength two points stay distinct after round-off.
  io.quantity({"spacing", "Δx: the cubic lattice's spacing; points sit at the centres of the lattice cells"}, b.spacing,
              D::Length, kRequired, Range::between(1e-6, kMaxCaseLength));
  io.when(b.shape == Shape::Box, "shape: box", [&] {
    box_keys(io, b.box, "box");
    for (int d = 0; d < 3; ++d)
      if (s && b.box.max[d] - b.box.min[d] < b.spacing * (1 - 1e-9))
        throw s->error("spacing", "the box is thinner than one lattice spacing; make spacing smaller");
  });
  io.when(b.shape == Shape::Cylinder, "shape: cylinder", [&] {
    auto& c = b.cylinder;
    Vec3 centre{c.cx, c.cy, c.z_min};
    double length = c.z_max - c.z_min;
    io.vector3({"centre", "x, y of the axis and z of the bottom face"}, centre, D::Length, std::nullopt);
    io.quantity({"radius", "the diameter at least one spacing"}, c.radius, D::Length, kRequired, Range::positive());
    io.quantity({"length", "along z, at least one spacing"}, length, D::Length, kRequired, Range::positive());
    c.cx = centre[0], c.cy = centre[1], c.z_min = centre[2], c.z_max = centre[2] + length;
    if (s && c.z_max - c.z_min < b.spacing * (1 - 1e-9))
      throw s->error("spacing", "the cylinder is shorter than one lattice spacing; make spacing smaller or length larger");
    if (s && 2.0 * c.radius < b.spacing * (1 - 1e-9))
      throw s->error("spacing",
                     "the cylinder's diameter is smaller than one lattice spacing; make spacing smaller or radius larger");
  });
  io.when(b.shape == Shape::Polygon, "shape: polygon", [&] {
    auto& p = b.polygon;
    std::vector<double> xs, ys;
    for (const auto& v : p.vertices) xs.push_back(v[0]), ys.push_back(v[1]);
    io.list({"vertices_x", "the polygon's corners, x; at least 3, and it must enclose at least one point's area (Δx²)"}, xs,
            D::Length);
    io.list({"vertices_y", "the polygon's corners, y; as many as vertices_x"}, ys, D::Length);
    if (s && (xs.size() < 3 || xs.size() != ys.size()))
      throw s->error("vertices_x", "a polygon needs vertices_x and vertices_y of equal length >= 3");
    if (s) {
      p.vertices.clear();
      for (std::size_t i = 0; i < xs.size(); ++i) p.vertices.push_back({xs[i], ys[i]});
    }
    io.quantity({"z_min", "the prism's lower face"}, p.z_min, D::Length, kRequired);
    io.quantity({"z_max", "its upper face, above z_min by at least one spacing"}, p.z_max, D::Length, kRequired);
    if (!s) return;
    if (!(p.z_max > p.z_min)) throw s->error("z_max", "z_max must exceed z_min");
    if (p.z_max - p.z_min < b.spacing * (1 - 1e-9))
      throw s->error("spacing", "the polygon's thickness z_max - z_min is less than one lattice spacing; make spacing smaller");
    if (const double area = peri::polygon_area(p.vertices); !(area >= b.spacing * b.spacing))
      throw s->error("vertices_x",
                     "the polygon encloses " + format_quantity(area, D::Area) +
                         ", less than one point's area (spacing^2); are the vertices collinear or in the wrong unit?");
  });
  io.when(b.shape == Shape::Rubble, "shape: rubble", [&] { rubble(io, b.rubble, b.spacing); });
  if (s)
    for (const char* key : {"spacing", "shape", "channel", "thickness", "concentration", "mean_floe_area", "min_floe_area",
                            "contact_radius", "recycle_behind"})
      b.key_origins[key] = origin_of(*s, key);
  io.derived();
}

void water(KeyVisitor& io, forces::WaterSpec& w) {
  io.flag({"gravity", "gravity on the ice; an effect that is off is not computed at all"}, w.gravity, true);
  io.flag({"buoyancy", "buoyancy by each point's immersed length (the paper's eqs 14-16)"}, w.buoyancy, true);
  io.flag({"drag", "drag relative to the current on the exposed wet faces of each point's lattice cell"}, w.drag, true);
  io.quantity({"level", "the waterline plane z = level"}, w.level, D::Length, 0.0);
  io.quantity({"density", "ρ_w"}, w.density, D::Density, 1025.0, Range::positive());
  io.quantity({"gravity_acceleration", "g, along −z"}, w.gravity_accel, D::Acceleration, 9.81, Range::positive());
  io.vector3({"current", "the water's velocity; the drag acts on the velocity relative to it"}, w.current, D::Velocity,
             Vec3{0, 0, 0});
  io.quantity({"form_drag_coefficient", "C_d of the form drag ½ ρ_w C_d A |u| u per axis"}, w.form_drag_coefficient,
              D::Dimensionless, 1.0, Range::non_negative());
  io.quantity({"skin_drag_velocity", "k_s of the linear skin drag ρ_w k_s A u on the wet lower face"}, w.skin_drag_velocity,
              D::Velocity, 5.5e-3, Range::non_negative());
}

void contact(KeyVisitor& io, Scene& sc) {
  auto& ct = sc.contact;
  const bool many = sc.bodies.size() > 1 ||
                    std::any_of(sc.bodies.begin(), sc.bodies.end(), [](const BodySpec& b) { return b.shape == Shape::Rubble; });
  io.flag({"ice_ice",
           "short-range repulsion between points that share no intact bond (two floes, or the pieces of one); needs "
           "`solver.method: verlet`",
           "`true` with more than one body or a rubble field, else `false`"},
          ct.ice_ice, many);
  io.quantity({"ice_distance_factor", "contact distance d = factor x the pair's mean spacing"}, ct.ice.distance_factor,
              D::Dimensionless, 0.9, {0.0, 2.0, false, true});
  io.quantity({"ice_stiffness_factor", "c_sh = factor x c (the paper's eq 23)"}, ct.ice.stiffness_factor, D::Dimensionless, 5.0,
              Range::positive());
  const double room = 1.0 - sc.material.law.s0_compression - ct.ice.distance_factor;
  io.quantity({"ice_skin_factor",
               "the pair list is rebuilt when a point has moved half the skin (skin = factor x Δx); below "
               "1 − s0c − `ice_distance_factor`, or a pair whose bond breaks could be missed",
               "min(0.09, 0.95 (1 − s0c − `ice_distance_factor`))"},
              ct.ice.skin_factor, D::Dimensionless, std::min(0.09, 0.95 * room), Range::positive());
  io.quantity({"ice_friction", "Coulomb friction coefficient between ice points"}, ct.ice.friction, D::Dimensionless, 0.0,
              Range::non_negative());
  io.quantity({"hull_stiffness_factor", "ship-ice contact stiffness c_sh = factor x c"}, ct.hull.stiffness_factor,
              D::Dimensionless, 5.0, Range::positive());
  io.quantity({"hull_radius_factor", "ship-ice contact radius r_sh = factor x Δx (of the finest body)"}, ct.hull.radius_factor,
              D::Dimensionless, 0.5, Range::positive());
  io.quantity({"hull_friction", "Coulomb friction on the hull (the paper has none)"}, ct.hull.friction, D::Dimensionless, 0.0,
              Range::non_negative());
  io.quantity({"hull_damping_ratio", "normal damping of the hull contact, a fraction of critical"}, ct.hull.damping_ratio,
              D::Dimensionless, 0.0, Range::non_negative());
  io.quantity({"load_threshold", "`ice_load_events` in `summary.json` counts the up-crossings of the ice load through it",
               "0: half the peak"},
              ct.load_threshold, D::Force, 0.0, Range::non_negative());
  Section* s = io.reading();
  if (!s) return;
  if (ct.ice_ice && ct.ice.skin_factor > room)
    throw s->error("ice_skin_factor", "the skin must stay below 1 - s0c - ice_distance_factor = " + std::to_string(room) +
                                          ", or a pair whose bond breaks could touch before the contact list is rebuilt");
  for (auto& b : sc.bodies)
    if (b.shape == Shape::Rubble && b.rubble.contact_radius == 0.0) b.rubble.contact_radius = ct.ice.distance_factor * b.spacing;
}

void region(KeyVisitor& io, RegionSpec& r, const std::vector<RegionSpec>& regions) {
  io.text({"name", "unique; conditions and the analysis name it", "required"}, r.name, "");
  Section* s = io.reading();
  if (s && r.name.empty()) throw s->error("name", "a region needs a name");
  for (const auto& other : regions)
    if (s && &other != &r && other.name == r.name) throw s->error("name", "two regions are named '" + r.name + "'");
  box_keys(io, r.box, "region");
  if (s) r.origin = origin_of(*s, "min");
}

std::string letters(const std::array<bool, 3>& on) {
  std::string s;
  for (int d = 0; d < 3; ++d)
    if (on[d]) s += static_cast<char>('x' + d);
  return s;
}

void condition(KeyVisitor& io, ConditionSpec& c, const std::vector<RegionSpec>& regions) {
  Section* s = io.reading();
  io.text({"region", "the name of the region whose points it acts on", "required"}, c.region, "");
  if (s) {
    c.origin = origin_of(*s, "region");
    if (std::none_of(regions.begin(), regions.end(), [&](const RegionSpec& r) { return r.name == c.region; })) {
      std::string names;
      for (const auto& r : regions) names += (names.empty() ? "" : ", ") + r.name;
      throw s->error("region", "no region named '" + c.region + "' (regions: " + names + ")");
    }
  }
  io.choice({"kind", "held in place; moved at a prescribed velocity (the paper's indenter); or loaded by a body force"}, c.kind,
            peri::ConditionKind::Fixed, kConditions);
  std::string axes = letters(c.components);
  io.text({"components", "letters of `xyz`: the axes the condition acts on; `z` alone makes the rollers of three-point bending"},
          axes, "xyz");
  if (s) {
    c.components = {false, false, false};
    for (const char ch : axes) {
      if (ch < 'x' || ch > 'z') throw s->error("components", "use letters of 'xyz', e.g. z or xy");
      c.components[ch - 'x'] = true;
    }
  }
  io.quantity({"ramp_time",
               "a smooth half-cosine start of the velocity or force over this time (0: a step); positions follow the "
               "ramp's integral exactly"},
              c.ramp_time, D::Time, 0.0, Range::non_negative());
  io.when(c.kind == peri::ConditionKind::Velocity, "kind: velocity", [&] {
    io.vector3({"velocity", "the prescribed velocity"}, c.velocity, D::Velocity, std::nullopt);
  });
  io.when(c.kind == peri::ConditionKind::BodyForce, "kind: body_force", [&] {
    io.vector3({"force", "a total force spread over the region's volume"}, c.force, D::Force, Vec3{0, 0, 0});
    io.vector3({"force_density", "added to `force` / volume"}, c.force_density, D::ForceDensity, Vec3{0, 0, 0});
  });
}

void solver(KeyVisitor& io, Scene& sc) {
  auto& sv = sc.solver;
  io.choice({"method",
             "explicit dynamics, or a static solution by adaptive dynamic relaxation (no water, no ice-ice contact, no "
             "ship with ice; bonds do not break)"},
            sv.method, Method::Verlet, kMethods);
  io.quantity(
      {"safety_factor", "the time step is this times the stable step (which budgets the contact springs a point can hold)"},
      sv.safety_factor, D::Dimensionless, 0.6, {0.0, 1.0, false, true});
  io.quantity({"energy_growth_limit", "the run guard's energy check (exit 3); 0 turns it off"}, sv.energy_growth_limit,
              D::Dimensionless, 0.5, Range::non_negative());
  io.quantity({"time_step", "a fixed time step instead; a ship alone steps at 10 ms unless it is given", "0: automatic"},
              sv.time_step, D::Time, 0.0, Range::non_negative());
  io.quantity({"end_time", "simulated time; at least one time step and at most 2⁴⁰ steps"}, sv.end_time, D::Time, 0.0,
              Range::non_negative());
  io.integer({"steps", "the number of steps instead; a Verlet run needs `end_time` or `steps`, not both"}, sv.max_steps, 0, 0,
             kMaxSteps);
  io.quantity({"stop_after_drop",
               "end a `compression` or `bending` run once bonds have broken and the load has fallen below this "
               "fraction of its peak",
               "0: never"},
              sv.stop_after_drop, D::Dimensionless, 0.0, Range::between(0.0, 1.0));
  io.integer({"adr_max_iterations", "ADR: the most iterations"}, sv.adr_max_iterations, 200000, 1, kMaxSteps);
  io.quantity({"adr_tolerance", "ADR: the residual to reach, relative"}, sv.adr_tolerance, D::Dimensionless, 1e-6,
              Range::positive());
  Section* s = io.reading();
  if (!s) return;
  if (sv.method == Method::Verlet && sv.end_time == 0.0 && sv.max_steps == 0)
    throw s->error("end_time", "a verlet run needs end_time or steps");
  // Both given: steps would win silently, and the run would not end when the user thinks.
  if (sv.end_time > 0.0 && sv.max_steps > 0)
    throw s->error("steps", "give end_time or steps, not both (end_time " + format_quantity(sv.end_time, D::Time) + ", steps " +
                                std::to_string(sv.max_steps) + ")");
  for (const char* key : {"end_time", "steps", "time_step"}) sc.key_origins[std::string("solver.") + key] = origin_of(*s, key);
}

// An approximation, so off unless the case asks: `sleeping:` with keys, or `enabled: true`.
void sleeping(KeyVisitor& io, approx::SleepOptions& o) {
  io.flag({"enabled", "`false` switches the approximation off and keeps its keys", "`true` when the section is there"}, o.enabled,
          true);
  io.quantity({"activation_distance", "from the hull's footprint at the ice's height"}, o.activation_distance, D::Length, 2.0,
              Range::positive());
  io.integer({"check_every", "steps between decisions; a sleeping piece takes one rigid step of this many time steps at each"},
             o.check_every, 50, 1, 1000000);
  io.integer({"quiet_checks", "decisions in a row untouched and far before a piece sleeps"}, o.quiet_checks, 3, 1, 1000000);
  io.integer({"min_points", "smaller pieces stay awake"}, o.min_points, 8, 4, kMaxSteps);
  io.flag({"rigid_touching",
           "`true`: a piece far from the hull that touches other ice moves as a rigid floe while its loads stay below "
           "`rigid_below`, instead of staying in peridynamics"},
          o.rigid_touching, false);
  io.quantity(
      {"rigid_below",
       "fraction of the critical stretch: a piece turns rigid while its bonds stay below it, and back to peridynamics once "
       "a point's force density would stretch its bonds to it"},
      o.rigid_below, D::Dimensionless, 0.5, {0.0, 1.0, false, true});
}

void output(KeyVisitor& io, Scene& sc) {
  auto& o = sc.output;
  io.integer({"history_every", "steps between history rows (the coupled run's `/history/ice_load` has a row every step)"},
             o.history_every, 10, 1, kMaxSteps);
  io.integer({"snapshots",
              "point snapshots over the run, the first at step 0 and the last at the end included, the rest at the "
              "steps nearest to even spacing (so 1 gives 2); 0: none. An ADR run writes one, at the end"},
             o.snapshots, 5, 0, 100000);
  io.quantity({"checkpoint_interval", "wall-clock time between checkpoints; 0: none. Verlet and coupled runs only"},
              o.checkpoint_interval, D::Time, 300.0, Range::non_negative());
  // Part of the run's identity, as checkpoint_interval is: --resume takes the same options.
  // Written only when set, so that the checkpoints of runs that did not set it still resume.
  const Key every{"checkpoint_every",
                  "a checkpoint at every multiple of this many steps; with `checkpoint_interval` also set, "
                  "either one triggers. Refused for an ADR run and a ship alone",
                  "0: none"};
  if (io.given(every, o.checkpoint_every > 0)) io.integer(every, o.checkpoint_every, 0, 0, kMaxSteps);
  if (Section* s = io.reading(); s && o.checkpoint_every > 0 && sc.solver.method == Method::Adr)
    throw s->error("checkpoint_every", "an ADR relaxation is short and is not checkpointed; leave checkpoint_every out");
  // Written only when set, as checkpoint_every is, so the resolved cases of runs without it stay as they were.
  const Key filter{"load_filter",
                   "width of the centred moving average over the ice load (its filtered peak and exceedances in "
                   "`summary.json`) and over each hull panel's force, and the gap after which a floe that touches the "
                   "hull again is a new impact; one width for runs of different spacings compares them alike. "
                   "Coupled runs only",
                   "the time the ship takes to sail one horizon"};
  if (io.given(filter, o.load_filter > 0.0)) io.quantity(filter, o.load_filter, D::Time, std::nullopt, Range::positive());
}

void analysis(KeyVisitor& io, Scene& sc) {
  auto& an = sc.analysis;
  using K = AnalysisKind;
  io.choice({"kind", "what the run measures"}, an.kind, K::None, kAnalyses);
  const K k = an.kind;
  const bool region = k == K::Compression || k == K::Bending, line = k == K::BarTension || k == K::Cantilever;
  Section* s = io.reading();
  io.when(region, "kind: compression or bending", [&] {
    io.text({"region", "the loaded region: it must carry a fixed or velocity condition", "required"}, an.region, "");
    if (!s) return;
    if (std::none_of(sc.regions.begin(), sc.regions.end(), [&](const RegionSpec& r) { return r.name == an.region; }))
      throw s->error("region", "no region named '" + an.region + "'");
    // The load is the reaction of a held or driven region; a free region measures nothing.
    if (std::none_of(sc.conditions.begin(), sc.conditions.end(),
                     [&](const ConditionSpec& c) { return c.region == an.region && c.kind != peri::ConditionKind::BodyForce; }))
      throw s->error("region", "region '" + an.region +
                                   "' carries no fixed or velocity condition, so it has no reaction to measure; "
                                   "name the loaded region (the indenter or the support)");
  });
  io.when(region || line, "kind: compression, bending, bar_tension or cantilever", [&] {
    io.choice({"axis", "the load axis"}, an.axis, 2, kAxes);
  });
  io.when(k == K::Compression || line, "kind: compression, bar_tension or cantilever", [&] {
    io.quantity({"area",
                 "compression: the loaded cross-section (strength F_max / area, the paper's eq 10); bar_tension: the "
                 "cross-section; cantilever: accepted and not used",
                 "required; 0 for cantilever"},
                an.area, D::Area, k == K::Compression ? kRequired : std::optional<double>(0.0),
                k == K::Compression ? Range::positive() : Range::non_negative());
    if (s && k == K::BarTension && an.area <= 0.0) throw s->error("area", "bar_tension needs the cross-section area");
  });
  io.when(k == K::Compression, "kind: compression", [&] {
    io.quantity({"gauge_length", "specimen length for the strain"}, an.gauge_length, D::Length, kRequired, Range::positive());
  });
  io.when(k == K::Bending, "kind: bending", [&] {
    io.quantity({"span", "L of the bending strength 3 F L / (2 b h²) (eq 11)"}, an.span, D::Length, kRequired, Range::positive());
  });
  io.when(k == K::Bending || k == K::Cantilever, "kind: bending or cantilever", [&] {
    io.quantity({"width", "b: the beam's width"}, an.width, D::Length, kRequired, Range::positive());
    io.quantity({"height", "h: the beam's height"}, an.height, D::Length, kRequired, Range::positive());
  });
  io.when(line, "kind: bar_tension or cantilever", [&] {
    io.quantity({"force", "the applied end load"}, an.force, D::Force, kRequired);
    io.vector3({"line_start", "the centre line from the held end ..."}, an.line_start, D::Length, std::nullopt);
    io.vector3({"line_end", "... to the loaded end; the checks average the points nearest to it at each position"}, an.line_end,
               D::Length, std::nullopt);
    io.quantity({"exclude_ends", "length left out at each end; it must leave part of the line"}, an.exclude_ends, D::Length, 0.0,
                Range::non_negative());
    if (!s) return;
    const double length = std::hypot(an.line_end[0] - an.line_start[0], an.line_end[1] - an.line_start[1],
                                     an.line_end[2] - an.line_start[2]);
    if (!(length > 0.0)) throw s->error("line_end", "line_end must differ from line_start (the centre line has no length)");
    if (!(2.0 * an.exclude_ends < length))
      throw s->error("exclude_ends", "leaving out " + format_quantity(an.exclude_ends, D::Length) + " at each end of a " +
                                         format_quantity(length, D::Length) +
                                         " centre line leaves nothing to compare; "
                                         "accepted: exclude_ends < half the line");
  });
  io.when(k == K::Cantilever, "kind: cantilever", [&] {
    io.choice({"deflection_axis", "direction of the load and the deflection"}, an.deflection_axis, 2, kAxes);
  });
  io.when(k == K::Resistance, "kind: resistance (a ship among ice)", [&] {
    io.quantity(
        {"from_x", "the measuring window: the steps whose end finds the hull frame's origin at world x in [from_x, to_x)"},
        an.from_x, D::Length, kRequired);
    io.quantity({"to_x", "its end, beyond from_x"}, an.to_x, D::Length, kRequired);
    if (s && !(an.to_x > an.from_x)) throw s->error("to_x", "the measuring window needs to_x > from_x");
  });
}

}  // namespace

void visit_case(KeyVisitor& io, Scene& sc) {
  io.text({"name", "the `case` field of `summary.json`"}, sc.name, "case");
  const Key description{"description", "free text, ignored", "empty"};
  if (std::string text; io.given(description, false)) io.text(description, text, "");
  io.section({"material", "the ice"}, [&] { material(io, sc); });
  io.section({"discretisation", "the lattice and the horizon"}, [&] { discretisation(io, sc); });
  io.sections<BodySpec>({"bodies",
                         "bodies of lattice points (a `rubble` entry is a field of floes, one body each); bonds never join "
                         "two bodies, and bodies must not overlap",
                         "a case needs at least one body or a ship"},
                        sc.bodies, [&](BodySpec& b) { body(io, b); });
  const Key water_key{"water", "gravity, buoyancy and drag on every ice point; needs `solver.method: verlet`",
                      "no section: no water"};
  if (io.given(water_key, sc.water.has_value())) {
    if (!sc.water) sc.water.emplace();
    io.section(water_key, [&] { water(io, *sc.water); });
  }
  io.section({"contact", "ice-ice and ship-ice contact"}, [&] { contact(io, sc); });
  io.sections<RegionSpec>({"regions", "named boxes of points; every region must hold at least one point"}, sc.regions,
                          [&](RegionSpec& r) { region(io, r, sc.regions); });
  io.sections<ConditionSpec>({"conditions",
                              "what acts on a region's points; no point may have its motion prescribed on one axis by "
                              "two conditions (`fixed` and `velocity` count)"},
                             sc.conditions, [&](ConditionSpec& c) { condition(io, c, sc.regions); });
  io.section({"solver", "the time integration"}, [&] { solver(io, sc); });
  const Key sleeping_key{"sleeping", "rigid sleeping floes away from the hull, an approximation; needs a ship and ice",
                         "no section: off"};
  if (io.given(sleeping_key, sc.sleeping.enabled)) io.section(sleeping_key, [&] { sleeping(io, sc.sleeping); });
  io.section({"output", "what is written, and how often"}, [&] { output(io, sc); });
  io.section({"analysis", "what the run measures: figures in `summary.json`"}, [&] { analysis(io, sc); });
  visit_ship(io, sc);
  io.derived();
}

std::string_view to_string(AnalysisKind k) { return name_of(kAnalyses, k); }

}  // namespace periship::scene
