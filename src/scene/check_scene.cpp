// Cross-section consistency of a case (see check_scene.hpp). Each message says what is wrong,
// with the numbers, and what would be accepted.
#include "scene/check_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "scene/case_reader.hpp"

namespace periship::scene {
namespace {

// Four significant digits: enough to recognise a value, without the round-off of a difference
// (a channel 0.9 m wide is y_max - y_min = 0.8999999999999999).
std::string length_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g m", v);
  return buf;
}

// Top view (x_min, y_min, x_max, y_max) and height range (z_min, z_max) of an ice body as it
// will be built: a rubble field floats at its draft h rho_i / rho_w below the waterline.
struct Extent {
  double x0, y0, x1, y1, z0, z1;
};

Extent extent_of(const BodySpec& b, const Scene& sc) {
  switch (b.shape) {
    case Shape::Box: return {b.box.min[0], b.box.min[1], b.box.max[0], b.box.max[1], b.box.min[2], b.box.max[2]};
    case Shape::Cylinder: {
      const auto& c = b.cylinder;
      return {c.cx - c.radius, c.cy - c.radius, c.cx + c.radius, c.cy + c.radius, c.z_min, c.z_max};
    }
    case Shape::Polygon: {
      const auto [x0, y0, x1, y1] = peri::polygon_bounds(b.polygon.vertices);
      return {x0, y0, x1, y1, b.polygon.z_min, b.polygon.z_max};
    }
    case Shape::Rubble: {
      const forces::WaterSpec w = sc.water.value_or(forces::WaterSpec{});
      const auto& r = b.rubble;
      const double bottom = w.level - r.thickness * sc.material.density / w.density;
      return {r.channel.x_min, r.channel.y_min, r.channel.x_max, r.channel.y_max, bottom, bottom + r.thickness};
    }
  }
  return {};
}

// Hull frame: x from the aft end to the bow. Parametric hulls run from -L/2 to L/2 (the
// container bow from L/2 - bow_length); a file hull's own bounds.
struct HullEnds {
  double aft, bow;
};
HullEnds hull_ends(const ship::ShipSpec& sp) {
  if (sp.hull.kind == ship::HullKind::File && sp.hull.file_mesh) {
    const auto box = ship::bounds(*sp.hull.file_mesh);
    return {box[0].x(), box[1].x()};
  }
  const double bow = 0.5 * sp.hull.length;
  return {sp.hull.kind == ship::HullKind::ContainerBow ? bow - sp.hull.bow_length : -bow, bow};
}

void check_ice_floats(Section& root, const Scene& sc) {
  if (!sc.water || sc.bodies.empty() || !sc.water->gravity || !sc.water->buoyancy) return;
  if (sc.material.density >= sc.water->density)
    throw root.child("material")
        .error("density", "ice of " + format_quantity(sc.material.density, Dimension::Density) +
                              " is not lighter than the water (water.density " +
                              format_quantity(sc.water->density, Dimension::Density) +
                              "): with gravity and buoyancy it sinks without end (there is no sea bed); "
                              "accepted: a density below the water's");
}

void check_model_size(Section& root, const Scene& sc) {
  double total = 0.0;
  std::size_t largest = 0;
  for (std::size_t b = 0; b < sc.bodies.size(); ++b) {
    total += estimated_points(sc.bodies[b]);
    if (estimated_points(sc.bodies[b]) > estimated_points(sc.bodies[largest])) largest = b;
  }
  if (!(total <= kMaxPoints)) {  // also catches an overflow to inf
    auto bodies = root.children("bodies");
    char n[32], limit[32];
    std::snprintf(n, sizeof n, "%.3g", total);
    std::snprintf(limit, sizeof limit, "%.0e", kMaxPoints);
    throw bodies[largest].error("spacing",
                                std::string("the case would hold about ") + n + " lattice points (this body " +
                                    std::to_string(static_cast<long long>(std::min(estimated_points(sc.bodies[largest]), 9e18))) +
                                    "); periship builds at most " + limit +
                                    ": is the spacing in the right unit? Make it larger or the bodies smaller");
  }
}

// The ship against the ice of a coupled case: scales, the channel, where it starts.
void check_ship_and_ice(Section& root, const Scene& sc) {
  if (!sc.ship || sc.bodies.empty()) return;
  const ship::ShipSpec& sp = *sc.ship;
  Section ship = root.child("ship");
  auto bodies = root.children("bodies");
  const double level = sp.water_level, keel = level - sp.draft, deck = keel + sp.hull.depth;
  if (sc.water && ship.has("water_density") && sp.water_density != sc.water->density)
    throw ship.error("water_density", "the ship floats in water of " + format_quantity(sp.water_density, Dimension::Density) +
                                          " but the ice in water.density " +
                                          format_quantity(sc.water->density, Dimension::Density) +
                                          ": there is one water; leave ship.water_density out (it then takes water.density)");
  const double aft = hull_ends(sp).aft;
  const double half_beam = 0.5 * sp.hull.breadth;
  const double ship_y0 = sp.start_y - half_beam, ship_y1 = sp.start_y + half_beam;
  bool meets_some = false;
  for (std::size_t b = 0; b < sc.bodies.size(); ++b) {
    const BodySpec& body = sc.bodies[b];
    const Extent e = extent_of(body, sc);
    if (body.shape == Shape::Rubble) {
      if (e.y1 - e.y0 < sp.hull.breadth)
        throw bodies[b].child("channel").error(
            "width", "the channel (" + length_text(e.y1 - e.y0) + " wide) is narrower than the ship's beam (" +
                         length_text(sp.hull.breadth) + "); accepted: a width of at least the beam");
      const double stern = sp.start_x + aft;
      if (stern > e.x0 && stern < e.x1 && ship_y1 > e.y0 && ship_y0 < e.y1)
        throw ship.error("start_x", "the ship starts inside the rubble field of bodies[" + std::to_string(b) +
                                        "]: its aft end (x = " + length_text(stern) + ") lies within the channel (x from " +
                                        length_text(e.x0) + " to " + length_text(e.x1) +
                                        "), so floes would fill the hull; start it with the aft end before the channel "
                                        "(start_x <= " +
                                        length_text(e.x0 - aft) + ") or move the channel");
    }
    // Ice deeper than the keel or higher than the deck: a model-scale hull in full-scale ice.
    if (e.z0 < keel - 1e-9 * sp.draft)
      throw ship.error("draft", "the ice of bodies[" + std::to_string(b) + "] reaches " + length_text(level - e.z0) +
                                    " below the waterline, deeper than the ship's keel (draft " + length_text(sp.draft) +
                                    "): are the ship and the ice at the same scale? Accepted: ice no deeper than the draft");
    if (e.z1 > deck)
      throw ship.error("draft", "the ice of bodies[" + std::to_string(b) + "] stands " + length_text(e.z1 - level) +
                                    " above the waterline, higher than the ship's deck (" + length_text(deck - level) +
                                    " above it): the hull would not meet its top; are the ship and the ice at the same scale?");
    // The ship moves along +x (speed and thrust are >= 0); in surge alone it meets only the
    // ice in its lane and ahead of its aft end.
    meets_some = meets_some || (ship_y1 > e.y0 && ship_y0 < e.y1 && sp.start_x + aft < e.x1);
  }
  // Ice that moves (a current or driven regions) may still come to the ship.
  const bool ice_moves = (sc.water && (sc.water->current[0] != 0.0 || sc.water->current[1] != 0.0)) ||
                         std::any_of(sc.conditions.begin(), sc.conditions.end(),
                                     [](const ConditionSpec& c) { return c.kind != peri::ConditionKind::Fixed; });
  if (!meets_some && sp.dofs == ship::Dofs::Surge && !ice_moves)
    throw ship.error(ship.has("start_y") ? "start_y" : "start_x",
                     "the ship (y from " + length_text(ship_y0) + " to " + length_text(ship_y1) +
                         ", aft end at x = " + length_text(sp.start_x + aft) +
                         ", sailing towards +x) never meets any ice body: place it so that its "
                         "lane crosses the ice ahead of it");
  if (sp.kg && *sp.kg > sp.hull.depth)
    throw ship.error("kg", "the centre of mass (kg " + length_text(*sp.kg) + ") lies above the deck (hull depth " +
                               length_text(sp.hull.depth) + ")");
}

// A field that never ends (field/floe_recycler.hpp) follows a ship along +x that starts
// before it, and its channel must hold the hull, the distance behind it and a landing place
// ahead: a floe that leaves from behind the line lands a whole number of channel lengths on,
// wholly at least kRecycleAheadFloes mean floe sizes beyond the bow.
void check_recycling(Section& root, const Scene& sc) {
  auto bodies = root.children("bodies");
  bool one = false;
  for (std::size_t b = 0; b < sc.bodies.size(); ++b) {
    const BodySpec& body = sc.bodies[b];
    if (body.shape != Shape::Rubble || body.rubble.recycle_behind <= 0.0) continue;
    if (!sc.ship)
      throw bodies[b].error("recycle_behind",
                            "a field that never ends brings floes back ahead of a ship: the case needs a "
                            "ship: section, or leave recycle_behind out");
    if (one)
      throw bodies[b].error("recycle_behind",
                            "only one rubble field of a case can recycle its floes; leave "
                            "recycle_behind out of all but one");
    one = true;
    const ship::ShipSpec& sp = *sc.ship;
    const auto [aft, bow] = hull_ends(sp);
    const auto& r = body.rubble;
    // Ice the hull starts in is cut away as built (run/model.cpp), and its hole would come back
    // with the floes every period.
    if (sp.start_x + bow > r.channel.x_min)
      throw bodies[b].error("recycle_behind",
                            "a field that never ends needs the ship to start with its bow before the "
                            "channel (bow at x = " +
                                length_text(sp.start_x + bow) + ", channel from " + length_text(r.channel.x_min) +
                                "): the ice it would start in is cut away and the hole would come back "
                                "with every period; accepted: ship.start_x <= " +
                                length_text(r.channel.x_min - bow));
    const double length = r.channel.x_max - r.channel.x_min;
    const double floe = std::sqrt(r.mean_floe_area);
    const double least = (bow - aft) + r.recycle_behind + (kRecycleAheadFloes + 2.0) * floe;
    if (length < least)
      throw bodies[b].error("recycle_behind",
                            "the channel (" + length_text(length) + " long) cannot hold the hull (" + length_text(bow - aft) +
                                "), the " + length_text(r.recycle_behind) + " behind it and a landing place " +
                                std::to_string(static_cast<int>(kRecycleAheadFloes)) + " floe sizes ahead of the bow (" +
                                length_text(kRecycleAheadFloes * floe) +
                                ") with room for the floe itself; floes would wait and the ice ahead would run out; "
                                "accepted: a channel of at least " +
                                length_text(least) + ", or a shorter recycle_behind");
  }
}

// Keys of one section that need another section read first.
void check_sections(Section& root, const Scene& sc) {
  if (sc.bodies.empty() && !sc.ship) throw root.error("bodies", "a case needs at least one body (or a ship)");
  if (sc.analysis.kind == AnalysisKind::Resistance && (!sc.ship || sc.bodies.empty()))
    throw root.child("analysis")
        .error("kind", "a resistance analysis measures a ship among ice: the case needs a ship: section and an ice body");
  if (sc.output.load_filter > 0.0 && (!sc.ship || sc.bodies.empty()))
    throw root.child("output").error("load_filter", "only a ship among ice has an ice load to filter; leave load_filter out");
  const SolverSpec& sv = sc.solver;
  Section s = root.child("solver");
  // The step is known now when given, or for a ship alone (10 ms); otherwise once the model
  // is built (run/model_checks.cpp).
  const double dt = sv.time_step > 0.0 ? sv.time_step : sc.ship && sc.bodies.empty() ? 0.01 : 0.0;
  const auto time = [](double t) { return format_quantity(t, Dimension::Time); };
  if (sv.method == Method::Verlet && dt > 0.0 && sv.end_time > 0.0 && sv.end_time < dt)
    throw s.error("end_time", "end_time " + time(sv.end_time) + " is shorter than one time step (" + time(dt) +
                                  "); accepted: end_time >= the time step");
  if (sv.method == Method::Verlet && dt > 0.0 && sv.end_time / dt > static_cast<double>(std::int64_t{1} << 40))
    throw s.error("end_time", "end_time " + time(sv.end_time) + " is more than 2^40 time steps of " + time(dt) +
                                  "; accepted: at most 2^40 steps (is end_time in the right unit?)");
  if (sv.stop_after_drop > 0.0 && sc.analysis.kind != AnalysisKind::Compression && sc.analysis.kind != AnalysisKind::Bending)
    throw s.error("stop_after_drop",
                  "stop_after_drop watches the load of a compression or bending analysis; this case has analysis kind " +
                      std::string(to_string(sc.analysis.kind)) + ", so the run would never stop early");
  if (sc.water && sv.method != Method::Verlet)
    throw root.error("water", "the water's drag needs real dynamics: use solver.method verlet");
  if (sc.ship && !sc.bodies.empty() && sv.method != Method::Verlet)
    throw root.error("solver", "a ship among ice runs with solver.method verlet");
  if (sc.contact.ice_ice && sv.method != Method::Verlet)
    throw root.error("contact", "ice-ice contact runs with solver.method verlet; set contact.ice_ice: false for adr");
  if (sc.sleeping.enabled && !(sc.ship && !sc.bodies.empty()))
    throw root.child("sleeping").error("enabled", "sleeping floes wake by the hull: they need a case with a ship and ice");
}

}  // namespace

KeyOrigin origin_of(const Section& s, const std::string& key) {
  const InputError at = s.error(key, "");
  return {at.file(), at.line()};
}

double estimated_points(const BodySpec& b) {
  const double cell = b.spacing * b.spacing * b.spacing;
  switch (b.shape) {
    case Shape::Box: return (b.box.max[0] - b.box.min[0]) * (b.box.max[1] - b.box.min[1]) * (b.box.max[2] - b.box.min[2]) / cell;
    case Shape::Cylinder:
      return std::numbers::pi * b.cylinder.radius * b.cylinder.radius * (b.cylinder.z_max - b.cylinder.z_min) / cell;
    case Shape::Polygon: return peri::polygon_area(b.polygon.vertices) * (b.polygon.z_max - b.polygon.z_min) / cell;
    case Shape::Rubble: {
      const auto& r = b.rubble;
      return r.concentration * (r.channel.x_max - r.channel.x_min) * (r.channel.y_max - r.channel.y_min) * r.thickness / cell;
    }
  }
  return 0.0;
}

void check_consistency(Section& root, const Scene& sc) {
  check_sections(root, sc);
  check_model_size(root, sc);
  check_ice_floats(root, sc);
  check_ship_and_ice(root, sc);
  check_recycling(root, sc);
}

}  // namespace periship::scene
