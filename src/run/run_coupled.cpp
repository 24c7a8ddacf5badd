#include "run/run_coupled.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "numerics/time_series.hpp"
#include "run/load_statistics.hpp"
#include "run/memory_report.hpp"
#include "run/model_checks.hpp"
#include "run/resistance_window.hpp"
#include "coupling/hull_floe_contacts.hpp"
#include "coupling/hull_panels.hpp"
#include "coupling/ship_ice_coupling.hpp"
#include "peri/material.hpp"
#include "peri/measures.hpp"
#include "peri/stable_time_step.hpp"
#include "scene/check_scene.hpp"
#include "ship/build_ship.hpp"

namespace periship::run {
namespace {

using V3 = ship::Vec3;

// The speed the load filters span one horizon at: the case's ship speed (prescribed, or the
// start of a thrust run), else the run's mean speed.
double filter_speed(const ship::ShipSpec& s, double mean_speed) { return s.speed > 0.0 ? s.speed : mean_speed; }

// The load filters' width: output.load_filter, else one horizon at filter_speed.
double filter_width(const scene::Scene& sc, double mean_speed) {
  if (sc.output.load_filter > 0.0) return sc.output.load_filter;
  return load_filter_width(sc.family.horizon_factor * finest_spacing(sc), filter_speed(*sc.ship, mean_speed));
}

// The hull panels, their load filtered over filter_width (no filter without output.load_filter
// or the case's speed: the mean speed is known only at the end).
coupling::HullPanelOptions panel_options(const scene::Scene& sc, const Model& m) {
  coupling::HullPanelOptions o;
  if (m.time_step > 0.0) o.filter_steps = std::lround(filter_width(sc, 0.0) / m.time_step);
  return o;
}

// Columns of /history/ice_load (defined in CoupledRun's constructor) the statistics read back.
constexpr std::size_t kLoadTime = 0, kLoadForceX = 1, kLoadForce = 4;

io::Json vec_json(const V3& v, double total) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}, {"total", total}}; }
V3 vec(const peri::Ledger::Vec& a) { return {a[0], a[1], a[2]}; }
io::Json vec_array(const V3& v) { return io::Json::array({v.x(), v.y(), v.z()}); }

// Ice-load figures summed over every step (eq 24): peak of |each component| and of the
// magnitude, and sums for the means; the rest comes from /history/ice_load at the end.
struct LoadRecord {
  double max_penetration = 0.0;  // over the run, m (r_sh - s of the deepest hull contact)
  V3 peak = V3::Zero(), sum = V3::Zero();
  double peak_total = 0.0, sum_total = 0.0;
  void add(const V3& f) {
    const double t = f.norm();
    peak = peak.cwiseMax(f.cwiseAbs());
    peak_total = std::max(peak_total, t);
    sum += f;
    sum_total += t;
  }
};

io::Json sleeping_summary(const approx::SleepOptions& o, const approx::SleepingFloes* s, double energy_dropped) {
  io::Json j = {{"enabled", s != nullptr}, {"mean_awake_fraction", s ? s->mean_awake_fraction() : 1.0}};
  if (!s) return j;
  j["activation_distance_m"] = o.activation_distance;
  j["check_every_steps"] = o.check_every;
  j["least_awake_fraction"] = s->least_awake_fraction();
  j["final_awake_fraction"] = s->awake_fraction();
  j["sleeping_pieces_at_end"] = s->sleeping_pieces();
  j["sleeps"] = s->sleeps();
  j["wakes"] = s->wakes();
  j["mean_near_hull_fraction"] = s->mean_near_hull_fraction();
  j["rigid_touching"] = o.rigid_touching;
  if (o.rigid_touching) {
    j["rigid_below"] = o.rigid_below;
    j["mean_deforming_fraction"] = s->mean_deforming_fraction();
    j["final_deforming_fraction"] = s->deforming_fraction();
    j["rigid_pieces_at_end"] = s->rigid_pieces();
    j["rigid_turns"] = s->rigid_turns();
  }
  j["energy_dropped_J"] = energy_dropped;
  return j;
}

// The sleeping floes when the case asks for them. The hull wakes them within its footprint at
// the ice's heights, in the body frame of the ship as it starts (upright), with 2 m of room for
// heave and pitch.
std::optional<approx::SleepingFloes> sleeping_floes(const scene::Scene& sc, Model& m, ship::Ship& vessel) {
  std::optional<approx::SleepingFloes> s;
  if (!sc.sleeping.enabled) return s;
  const auto [z_low, z_high] = std::minmax_element(m.solid.points.z.begin(), m.solid.points.z.end());
  const double centre_z = vessel.body().pose().translation.z(), room = 2.0;
  const double distance = sc.sleeping.activation_distance;
  s.emplace(sc.sleeping, m.solid, m.conditions,
            ship::HullFootprint(vessel.body().body_mesh(), *z_low - centre_z - room, *z_high - centre_z + room, distance,
                                std::max(0.25 * distance, 0.5 * finest_spacing(sc))),
            m.water ? &*m.water : nullptr);
  return s;
}

// The rubble field that never ends, if the case has one (check_scene.cpp allows one).
const RubbleRecord* recycling_field(const Model& m) {
  for (const RubbleRecord& rec : m.rubble)
    if (rec.spec.recycle_behind > 0.0) return &rec;
  return nullptr;
}

// Its recycler: its floes, one channel length a move, kept clear by the field's own gap.
std::optional<field::FloeRecycler> floe_recycler(const Model& m) {
  std::optional<field::FloeRecycler> r;
  if (const RubbleRecord* rec = recycling_field(m))
    r.emplace(m.solid, rec->first_body, rec->field.sites.size(), rec->spec.channel.x_max - rec->spec.channel.x_min,
              rec->spec.contact_radius);
  return r;
}

// Where the recycler's lines are: the hull's ends in its body frame, the case's distance
// behind, and kRecycleAheadFloes mean floe sizes ahead of the bow.
coupling::EndlessField endless_field(const scene::Scene& sc, const Model& m, const ship::HullMesh& body_mesh,
                                     std::optional<field::FloeRecycler>& recycler) {
  coupling::EndlessField e;
  const RubbleRecord* rec = recycling_field(m);
  if (!recycler || !rec) return e;
  e.recycler = &*recycler;
  const auto box = ship::bounds(body_mesh);
  e.hull_aft = box[0].x();
  e.hull_bow = box[1].x();
  e.behind = rec->spec.recycle_behind;
  e.ahead = scene::kRecycleAheadFloes * std::sqrt(rec->spec.mean_floe_area);
  if (sc.sleeping.enabled) e.check_every = sc.sleeping.check_every;
  return e;
}

// The ship and the ice, one coupled substep per step (coupling/ship_ice_coupling.hpp).
class CoupledRun final : public SteppedRun {
 public:
  CoupledRun(const scene::Scene& sc, Model& m, io::ResultsFile& out)
      : sc_(sc),
        m_(m),
        out_(out),
        spec_(*sc.ship),
        derived_(*m.ship),
        vessel_(ship::body_config(spec_, derived_), ship::motion_config(spec_, derived_)),
        hull_(hull_contact_for(sc, m, vessel_.body().body_mesh())),
        panels_(vessel_.body().body_mesh(), panel_options(sc, m)),
        floes_(static_cast<std::size_t>(m.bodies)),
        sleeping_(sleeping_floes(sc, m, vessel_)),
        recycler_(floe_recycler(m)),
        coupled_(m.solid, m.conditions, vessel_, hull_, m.ice_contact ? &*m.ice_contact : nullptr, m.water ? &*m.water : nullptr,
                 sleeping_ ? &*sleeping_ : nullptr, endless_field(sc, m, vessel_.body().body_mesh(), recycler_)),
        measure_resistance_(sc.analysis.kind == scene::AnalysisKind::Resistance),
        window_(sc.analysis.from_x, sc.analysis.to_x) {
    hull_.keep_contacts(true);  // for the panels; the force pass is the same either way
    out_.define_history("ice_load", {"time_s", "force_x_N", "force_y_N", "force_z_N", "force_N", "contact_points",
                                     "floes_in_contact"});  // kLoad*
    // The run's own columns, then its stages' (contact and water energies, the water's force,
    // the awake fraction: peri::Stage::columns). The ice's momentum and the hull's impulse on it
    // so far, with the water's force, give its impulse balance (trapezoid sums over every step).
    std::vector<std::string> columns{"time_s", "ship_x_m", "ship_speed_m_per_s", "thrust_N", "resistance_N"};
    columns.insert(columns.end(),
                   {"torque_x_N_m", "torque_y_N_m", "torque_z_N_m", "max_penetration_m", "ice_kinetic_J", "elastic_J",
                    "ship_kinetic_J", "energy_residual_J", "momentum_error_kg_m_per_s", "broken_bond_fraction"});
    columns.insert(columns.end(), {"ice_mean_velocity_x_m_per_s", "ice_momentum_x_kg_m_per_s", "ice_momentum_y_kg_m_per_s",
                                   "ice_momentum_z_kg_m_per_s", "ice_contact_impulse_x_N_s", "ice_contact_impulse_y_N_s",
                                   "ice_contact_impulse_z_N_s"});
    for (std::string& c : coupled_.stages().column_names()) columns.push_back(std::move(c));
    out_.define_history("coupled", columns);
    for (const double v : m.solid.points.volume) ice_mass_ += m.solid.material.density * v;
    std::cerr << "periship: coupled: ship " << derived_.triangles << " triangles, mass " << derived_.mass << " kg, "
              << hull_.triangles_per_cell_max() << " triangles per contact cell at most, dt = " << m.time_step << " s, "
              << step_count(sc, m.time_step) << " steps\n";
  }

  std::vector<std::string> history_tables() const override { return {"ice_load", "coupled"}; }

  void start() override {
    coupled_.start();
    record_load();
    record_state();
  }

  void save(peri::StateOut& out) const override {
    coupled_.stages().save(out);
    out.put("ice_load.peak", std::span<const double>(load_.peak.data(), 3));
    out.put("ice_load.sum", std::span<const double>(load_.sum.data(), 3));
    out.put("ice_load.peak_total", load_.peak_total);
    out.put("ice_load.sum_total", load_.sum_total);
    out.put("ice_load.max_penetration", load_.max_penetration);
    out.put("hull_panels.peaks", std::span<const double>(panels_.state()));
    out.put("hull_floe_contacts.state", std::span<const double>(floes_.state()));
    out.put("resistance_window.state", std::span<const double>(window_.state()));
  }

  void restore(const peri::StateIn& in) override {
    coupled_.stages().restore(in);
    load_.peak = V3(in.doubles("ice_load.peak", 3).data());
    load_.sum = V3(in.doubles("ice_load.sum", 3).data());
    load_.peak_total = in.scalar("ice_load.peak_total");
    load_.sum_total = in.scalar("ice_load.sum_total");
    load_.max_penetration = in.scalar("ice_load.max_penetration");
    panels_.restore(in.doubles("hull_panels.peaks"));
    floes_.restore(in.doubles("hull_floe_contacts.state"));
    window_.restore(in.doubles("resistance_window.state"));
  }

  double time() const override { return coupled_.time(); }
  void step(double dt) override { coupled_.substep(dt); }
  void after_step(double) override {
    for (const std::int32_t b : coupled_.recycled_bodies()) floes_.recycled(b);  // new floes for the counts
    record_load();
  }
  bool records_last_step() const override { return true; }

  EnergyCheck record() override {
    record_state();
    const auto& l = coupled_.ledger();
    return {l.residual(), l.work_magnitude, l.initial_energy};
  }

  // The pose the last contact pass used (the step's Bullet pose; kicks change only velocities).
  std::optional<ShipAtSnapshot> ship_at_snapshot() const override {
    const ship::ShipBody& body = vessel_.body();
    return ShipAtSnapshot{&body.body_mesh(), body.config().centre_of_mass, body.pose(), hull_.contacts()};
  }

  void set_profile(peri::StageProfile* profile) override { coupled_.set_profile(profile); }
  std::string stage_list() const override { return coupled_.stages().describe(); }

  // All bonds every step, or the awake points' bonds when floes sleep.
  double bond_updates(std::int64_t steps) const override {
    return sleeping_ ? sleeping_->bond_updates() : static_cast<double>(m_.solid.bonds.size()) * static_cast<double>(steps);
  }

  void summarise(io::Json& summary, std::int64_t steps, double wall) override;

 private:
  double ship_x() const { return vessel_.body().hull_pose().translation.x(); }

  void record_load() {
    const auto& r = coupled_.contact();
    const V3 f = r.on_ship.force;
    load_.add(f);
    if (measure_resistance_)
      window_.add(coupled_.time(), ship_x(), vessel_.surge_speed(), f.x(), vessel_.last_thrust(), vessel_.last_resistance());
    load_.max_penetration = std::max(load_.max_penetration, r.max_penetration);
    panels_.add_step(coupled_.time(), hull_.contacts());
    floes_.add_step(hull_.contacts(), m_.solid.points.body);
    out_.append_history(
        "ice_load", std::vector<double>{coupled_.time(), f.x(), f.y(), f.z(), f.norm(), static_cast<double>(r.points_in_contact),
                                        static_cast<double>(floes_.in_contact())});
  }

  void record_state() {
    coupled_.update_energies();
    const auto& l = coupled_.ledger();
    const auto& r = coupled_.contact();
    const peri::Solid& ice = m_.solid;
    const V3 ice_momentum = vec(l.ice_momentum), ice_impulse = vec(l.ice_contact_impulse);
    const V3 drift = ice_momentum + vec(l.recycled_momentum) + vec(l.ship_momentum) - vec(l.initial_momentum) - ice_impulse -
                     vec(l.ship_contact_impulse);
    const V3 torque = r.on_ship.torque;
    std::vector<double> row{coupled_.time(), ship_x(), vessel_.surge_speed(), vessel_.last_thrust(), vessel_.last_resistance()};
    row.insert(row.end(), {torque.x(), torque.y(), torque.z(), r.max_penetration, l.ice_kinetic, l.elastic, l.ship_kinetic,
                           l.residual(), drift.norm(), peri::broken_bond_fraction(ice.bonds, ice.initial_bonds)});
    row.insert(row.end(), {ice_momentum.x() / ice_mass_, ice_momentum.x(), ice_momentum.y(), ice_momentum.z(), ice_impulse.x(),
                           ice_impulse.y(), ice_impulse.z()});
    coupled_.stages().record(row);
    out_.append_history("coupled", row);
  }

  const scene::Scene& sc_;
  Model& m_;
  io::ResultsFile& out_;
  const ship::ShipSpec& spec_;
  const ship::ShipDerived& derived_;  // build_model
  ship::Ship vessel_;
  coupling::HullContact hull_;
  coupling::HullPanels panels_;       // the load on hull panels of 0.5-10 m^2 (pressure-area)
  coupling::HullFloeContacts floes_;  // the floes that touch the hull, and their impacts
  std::optional<approx::SleepingFloes> sleeping_;
  std::optional<field::FloeRecycler> recycler_;
  coupling::ShipIceCoupling coupled_;
  LoadRecord load_;
  bool measure_resistance_;
  ResistanceWindow window_;
  double ice_mass_ = 0.0;
};

void CoupledRun::summarise(io::Json& summary, std::int64_t steps, double wall) {
  coupled_.update_energies();
  const auto& l = coupled_.ledger();
  const peri::Solid& ice = m_.solid;
  summary["stable_time_step_s"] = m_.stable_time_step;  // set_coupled_time_step
  summary["bond_updates"] = bond_updates(steps);
  summary["points_steps_per_s"] = wall > 0 ? static_cast<double>(ice.points.size()) * static_cast<double>(steps) / wall : 0.0;
  // The load's history (a row every step), read back once: a resumed run gets the same figures.
  const LoadSeries series{out_.history_column("ice_load", kLoadTime), out_.history_column("ice_load", kLoadForceX),
                          out_.history_column("ice_load", kLoadForce)};
  const double n = static_cast<double>(series.force.size());
  summary["ice_force_peak_N"] = vec_json(load_.peak, load_.peak_total);
  summary["ice_force_mean_N"] = vec_json(load_.sum / n, load_.sum_total / n);
  const double threshold = sc_.contact.load_threshold > 0.0 ? sc_.contact.load_threshold : 0.5 * load_.peak_total;
  summary["ice_load_threshold_N"] = threshold;
  summary["ice_load_events"] = numerics::upcrossings(series.force, threshold);
  // The load's statistics: the whole run and the part after the ship's ramp; the filter spans
  // output.load_filter or one horizon at the ship's speed (run/load_statistics.hpp).
  const double t_end = coupled_.time();
  const double speed = t_end > 0.0 ? std::abs(ship_x() - spec_.start_x) / t_end : 0.0;
  const double width = filter_width(sc_, speed);
  const char* basis = sc_.output.load_filter > 0.0
                          ? "centred moving average of |F| over output.load_filter, whole windows only"
                          : "centred moving average of |F| over horizon / ship speed, whole windows only";
  summary["ice_load_statistics"] = {{"mean_ship_speed_m_per_s", speed},
                                    {"filter_speed_m_per_s", filter_speed(spec_, speed)},
                                    {"whole_run", to_json(load_statistics(series, 0.0, t_end, width), basis)},
                                    {"after_ramp", to_json(load_statistics(series, spec_.ramp_time, t_end, width), basis)}};
  // The pressure-area curve: per nominal panel area A the largest force on any panel over the
  // run, its nominal pressure F / A, the largest pressure over a panel's own hull area, and the
  // published local design curve at A for comparison (coupling/hull_panels.hpp).
  for (const coupling::PanelPeak& p : panels_.peaks())
    summary["hull_pressure_area"].push_back(
        {{"area_m2", p.nominal_area},
         {"peak_force_N", p.force},
         {"peak_force_time_s", p.force_time},
         {"nominal_pressure_Pa", p.nominal_pressure()},
         {"peak_panel_pressure_Pa", p.pressure},
         {"filtered_peak_force_N", p.filtered_force},
         {"filtered_peak_time_s", p.filtered_time},
         {"filtered_nominal_pressure_Pa", p.filtered_nominal_pressure()},
         {"filter_width_s", static_cast<double>(panels_.block_steps() * panels_.window_blocks()) * m_.time_step},
         {"masterson_frederking_Pa", coupling::masterson_frederking_pressure(p.nominal_area)}});
  // How often the hull meets ice (coupling/hull_floe_contacts.hpp). A floe's contacts closer
  // together than the load filter's width are one event in the filtered load: one impact.
  const long gap = std::max(1L, std::lround(width / m_.time_step));
  const long impacts = floes_.impacts(gap);
  summary["hull_floe_contacts"] = {{"floes_struck", floes_.floes_struck()},
                                   {"impacts", impacts},
                                   {"impacts_per_s", t_end > 0.0 ? static_cast<double>(impacts) / t_end : 0.0},
                                   {"mean_floes_in_contact", floes_.mean_in_contact()},
                                   {"gap_s", static_cast<double>(gap) * m_.time_step},
                                   {"basis",
                                    "a floe's impact: its first hull contact after gap_s without one; gap_s is the "
                                    "load filter's width"}};
  // Stability figures (the hard cases): the deepest hull contact over the run and now,
  // against the contact radius (a point past r_sh has crossed the hull's surface).
  summary["hull_contact_radius_m"] = hull_.contact_radius();
  summary["points_cut_by_hull"] = m_.points_cut_by_hull;
  summary["max_penetration_m"] = load_.max_penetration;
  summary["final_max_penetration_m"] = coupled_.contact().max_penetration;
  if (m_.ice_contact) summary["ice_contact_list_builds"] = m_.ice_contact->rebuilds();
  summary["sleeping"] = sleeping_summary(sc_.sleeping, sleeping_ ? &*sleeping_ : nullptr, l.sleep_loss);
  if (recycler_)
    summary["recycling"] = {
        {"period_m", recycler_->period()}, {"floes", recycler_->floes()},  {"floes_recycled", recycler_->recycled()},
        {"waits", recycler_->waits()},     {"energy_taken_J", l.recycled}, {"momentum_taken_kg_m_per_s", l.recycled_momentum}};
  memory_summary(summary, m_);
  summary["ship"] = {{"mode", std::string(scene::to_string(spec_.mode))},
                     {"mass_kg", derived_.mass},
                     {"final_x_m", ship_x()},
                     {"final_speed_m_per_s", vessel_.surge_speed()}};
  if (measure_resistance_)
    summary["resistance"] = window_.summary(vessel_.motion().resistance, derived_.mass + vessel_.body().config().added_mass_surge,
                                            spec_.mode == ship::MotionMode::Thrust);
  summary["ledger"] = {
      {"ice_contact_impulse_N_s", l.ice_contact_impulse},
      {"ship_contact_impulse_N_s", l.ship_contact_impulse},
      {"contact_impulse_sum_N_s", vec_array(vec(l.ice_contact_impulse) + vec(l.ship_contact_impulse))},
      {"initial_momentum_kg_m_per_s", l.initial_momentum},
      {"momentum_kg_m_per_s", vec_array(vec(l.ice_momentum) + vec(l.ship_momentum))},
      {"recycled_momentum_kg_m_per_s", l.recycled_momentum},
      {"kinetic_J", l.ice_kinetic},
      {"elastic_J", l.elastic},
      {"contact_J", l.ice_contact + l.hull_contact},
      {"water_potential_J", l.water_potential},
      {"ship_kinetic_J", l.ship_kinetic},
      {"propulsion_work_J", l.propulsion_work},
      {"driven_hull_work_J", l.driven_work},
      {"drag_work_J", l.drag_work},
      {"contact_dissipation_J", l.contact_dissipation},
      {"work_magnitude_J", l.work_magnitude},
      {"fracture_J", l.fracture},
      {"sleep_loss_J", l.sleep_loss},
      {"recycled_J", l.recycled},
      {"initial_energy_J", l.initial_energy},
      {"energy_residual_J", l.residual()},
      {"energy_residual_relative", std::abs(l.residual()) / std::max({std::abs(l.work_in()), l.initial_energy, 1e-300})},
      {"residual_note",
       "E + fracture + sleep loss + recycled - E0 - work in (contact friction and damping booked in it): the integration error"}};
}

}  // namespace

bool is_coupled(const scene::Scene& sc) { return sc.ship.has_value() && !sc.bodies.empty(); }

coupling::HullContact hull_contact_for(const scene::Scene& sc, const Model& m, const ship::HullMesh& body_mesh) {
  const double finest = finest_spacing(sc);  // c of the finest body: the stiffest contact
  const double c = peri::micromodulus(m.solid.material, sc.family.horizon_factor * finest);
  return coupling::HullContact(body_mesh, sc.contact.hull, c, finest, m.solid.material.density);
}

void set_coupled_time_step(const scene::Scene& sc, Model& m) {
  const ship::ShipDerived& derived = *m.ship;  // build_model
  ship::HullMesh body_mesh = derived.hull;
  for (auto& v : body_mesh.vertices) v -= derived.centre_of_mass;
  const coupling::HullContact hull = hull_contact_for(sc, m, body_mesh);
  const auto& p = m.solid.points;
  // The stable step with every contact spring a point may hold: ice-ice and one hull contact.
  m.stable_time_step = peri::stable_time_step(p, m.solid.bonds, m.solid.material.density, [&](std::size_t i) {
    const double hull_spring = hull.stiffness() * p.volume[i] / hull.contact_radius();
    return hull_spring + (m.ice_contact ? m.ice_contact->stiffness_budget(p, i) : 0.0);
  });
  m.time_step = sc.solver.time_step > 0.0 ? sc.solver.time_step : sc.solver.safety_factor * m.stable_time_step;
  check_run_length(sc, m.time_step);  // the contact springs make the step shorter
}

std::unique_ptr<SteppedRun> coupled_run(const scene::Scene& sc, Model& m, io::ResultsFile& out) {
  return std::make_unique<CoupledRun>(sc, m, out);
}

}  // namespace periship::run
