#include "app/run_coupled.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "app/cpu_clock.hpp"
#include "app/memory_report.hpp"
#include "app/profile_report.hpp"
#include "app/model_checks.hpp"
#include "app/progress.hpp"
#include "app/resistance_window.hpp"
#include "app/run_guard.hpp"
#include "app/snapshot.hpp"
#include "coupling/ship_ice_coupling.hpp"
#include "peri/material.hpp"
#include "peri/measures.hpp"
#include "peri/stable_time_step.hpp"
#include "ship/build_ship.hpp"

namespace periship::app {
namespace {

using V3 = ship::Vec3;

io::Json vec_json(const V3& v, double total) {
  io::Json j = io::Json::object();
  j["x"] = v.x();
  j["y"] = v.y();
  j["z"] = v.z();
  j["total"] = total;
  return j;
}
io::Json vec_array(const V3& v) {
  io::Json j = io::Json::array();
  for (int d = 0; d < 3; ++d) j.push_back(v[d]);
  return j;
}

// Ice-load statistics over every step (eq 24): peak of |each component| and of the magnitude,
// means, and load events (up-crossings of a threshold).
struct LoadRecord {
  std::vector<double> total;
  double max_penetration = 0.0;  // over the run, m (r_sh - s of the deepest hull contact)
  V3 peak = V3::Zero(), sum = V3::Zero();
  double peak_total = 0.0, sum_total = 0.0;
  void add(const V3& f) {
    const double t = f.norm();
    total.push_back(t);
    peak = peak.cwiseMax(f.cwiseAbs());
    peak_total = std::max(peak_total, t);
    sum += f;
    sum_total += t;
  }
  std::size_t events_above(double threshold) const {
    std::size_t n = 0;
    for (std::size_t k = 1; k < total.size(); ++k) n += total[k - 1] <= threshold && total[k] > threshold;
    return n;
  }
};

io::Json sleeping_summary(const coupling::SleepOptions& o, const coupling::SleepingFloes* s, double energy_dropped) {
  io::Json j = io::Json::object();
  j["enabled"] = s != nullptr;
  j["mean_awake_fraction"] = s ? s->mean_awake_fraction() : 1.0;
  if (!s) return j;
  j["activation_distance_m"] = o.activation_distance;
  j["check_every_steps"] = o.check_every;
  j["least_awake_fraction"] = s->least_awake_fraction();
  j["final_awake_fraction"] = s->awake_fraction();
  j["sleeping_pieces_at_end"] = s->sleeping_pieces();
  j["sleeps"] = s->sleeps();
  j["wakes"] = s->wakes();
  j["energy_dropped_J"] = energy_dropped;
  return j;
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

namespace {
// Where the hull wakes sleeping floes: its footprint at the ice's heights, in the body frame
// of the ship as it starts (upright), with 2 m of room for heave and pitch.
coupling::HullFootprint sleeping_footprint(const scene::Scene& sc, const peri::Solid& ice, ship::Ship& vessel) {
  const auto [z_low, z_high] = std::minmax_element(ice.points.z.begin(), ice.points.z.end());
  const double centre_z = vessel.body().pose().translation.z(), room = 2.0;
  const double distance = sc.sleeping.activation_distance;
  return coupling::HullFootprint(vessel.body().body_mesh(), *z_low - centre_z - room, *z_high - centre_z + room, distance,
                                 std::max(0.25 * distance, 0.5 * finest_spacing(sc)));
}
}  // namespace

void run_coupled(const scene::Scene& sc, Model& m, io::ResultsFile& out, io::Json& summary, const RunOptions& o,
                 Continuation& cont) {
  const bool progress_on = o.progress;
  peri::StageProfile profile;
  const scene::ShipSpec& spec = *sc.ship;
  const ship::ShipDerived& derived = *m.ship;  // build_model
  ship::Ship vessel(ship::body_config(spec, derived), ship::motion_config(spec, derived));
  peri::Solid& ice = m.solid;
  coupling::HullContact hull = hull_contact_for(sc, m, vessel.body().body_mesh());
  const double dt = m.time_step, stable = m.stable_time_step;  // set_coupled_time_step
  std::optional<coupling::SleepingFloes> sleeping;
  if (sc.sleeping.enabled) sleeping.emplace(sc.sleeping, ice, m.conditions, sleeping_footprint(sc, ice, vessel), m.water ? &*m.water : nullptr);
  coupling::ShipIceCoupling coupled(ice, m.conditions, vessel, hull, m.ice_contact ? &*m.ice_contact : nullptr,
                                    m.water ? &*m.water : nullptr, sleeping ? &*sleeping : nullptr);

  const std::int64_t steps = sc.solver.max_steps > 0 ? sc.solver.max_steps
                                                     : static_cast<std::int64_t>(std::ceil(sc.solver.end_time / dt - 1e-9));
  out.define_history("ice_load", {"time_s", "force_x_N", "force_y_N", "force_z_N", "force_N", "contact_points"});
  out.define_history("coupled", {"time_s", "ship_x_m", "ship_speed_m_per_s", "thrust_N", "resistance_N", "torque_x_N_m",
                                 "torque_y_N_m", "torque_z_N_m", "max_penetration_m", "ice_kinetic_J", "elastic_J",
                                 "contact_J", "water_potential_J", "ship_kinetic_J", "energy_residual_J",
                                 "momentum_error_kg_m_per_s", "broken_bond_fraction", "ice_mean_velocity_x_m_per_s",
                                 "awake_fraction",
                                 // The ice's impulse balance: its momentum, the hull's impulse on it so far,
                                 // and the water's force now (sum it by the trapezoid rule over every step).
                                 "ice_momentum_x_kg_m_per_s", "ice_momentum_y_kg_m_per_s", "ice_momentum_z_kg_m_per_s",
                                 "ice_contact_impulse_x_N_s", "ice_contact_impulse_y_N_s", "ice_contact_impulse_z_N_s",
                                 "water_force_x_N", "water_force_y_N", "water_force_z_N"});
  auto snapshot = [&](std::int64_t step) { write_snapshot(out, ice, coupled.time(), step); };
  LoadRecord load;
  const bool measure_resistance = sc.analysis.kind == scene::AnalysisKind::Resistance;
  ResistanceWindow window(sc.analysis.from_x, sc.analysis.to_x);
  auto record_load = [&] {
    const auto& r = coupled.contact();
    const V3 f = r.on_ship.force;
    load.add(f);
    if (measure_resistance)
      window.add(coupled.time(), vessel.body().hull_pose().translation.x(), vessel.surge_speed(), f.x(), vessel.last_thrust(),
                 vessel.last_resistance());
    load.max_penetration = std::max(load.max_penetration, r.max_penetration);
    out.append_history("ice_load", std::vector<double>{coupled.time(), f.x(), f.y(), f.z(), f.norm(),
                                                       static_cast<double>(r.points_in_contact)});
  };
  double ice_mass = 0.0;
  for (const double v : ice.points.volume) ice_mass += ice.material.density * v;
  auto record_state = [&] {
    coupled.update_energies();
    const auto& l = coupled.ledger();
    const auto& r = coupled.contact();
    const V3 drift = l.ice_momentum + l.ship_momentum - l.initial_momentum - l.ice_contact_impulse - l.ship_contact_impulse;
    out.append_history("coupled", std::vector<double>{
        coupled.time(), vessel.body().hull_pose().translation.x(), vessel.surge_speed(), vessel.last_thrust(),
        vessel.last_resistance(), r.on_ship.torque.x(), r.on_ship.torque.y(), r.on_ship.torque.z(), r.max_penetration,
        l.ice_kinetic, l.elastic, l.ice_contact + l.hull_contact, l.water_potential, l.ship_kinetic, l.residual(),
        drift.norm(), peri::broken_bond_fraction(ice.bonds, ice.initial_bonds), l.ice_momentum.x() / ice_mass,
        sleeping ? sleeping->awake_fraction() : 1.0, l.ice_momentum.x(), l.ice_momentum.y(), l.ice_momentum.z(),
        l.ice_contact_impulse.x(), l.ice_contact_impulse.y(), l.ice_contact_impulse.z(), coupled.water_force().x(),
        coupled.water_force().y(), coupled.water_force().z()});
  };
  std::cerr << "periship: coupled: ship " << derived.triangles << " triangles, mass " << derived.mass << " kg, "
            << hull.triangles_per_cell_max() << " triangles per contact cell at most, dt = " << dt << " s, " << steps
            << " steps\n";
  std::int64_t step = 0;
  RunGuard guard(sc);
  auto save_checkpoint = [&] {
    out.flush();  // results.h5 must hold at least what the checkpoint says it does
    io::StateWriter w(cont.checkpoint);
    save_position(w, cont.resolved_case, position_of(out, step, {"ice_load", "coupled"}));
    save_model(w, m);
    save_coupled(w, coupled, vessel.body());
    if (sleeping) save_sleeping(w, *sleeping);
    w.put("load_total", std::span<const double>(load.total));
    const std::vector<double> stats{load.peak.x(), load.peak.y(), load.peak.z(), load.sum.x(), load.sum.y(), load.sum.z(),
                                    load.peak_total, load.sum_total, load.max_penetration};
    w.put("load_stats", std::span<const double>(stats));
    w.put("guard_max_speed", guard.max_speed_seen());
    const std::vector<double> window_state = window.state();
    w.put("resistance_window", std::span<const double>(window_state));
    w.commit();
  };
  if (cont.from) {
    const io::StateReader& r = *cont.from;
    restore_model(r, m);
    restore_coupled(r, coupled, vessel.body());
    if (sleeping) restore_sleeping(r, *sleeping, ice);
    load.total = r.doubles("load_total");
    const auto s = r.doubles("load_stats", 9);
    load.max_penetration = s[8];
    load.peak = V3(s[0], s[1], s[2]);
    load.sum = V3(s[3], s[4], s[5]);
    load.peak_total = s[6];
    load.sum_total = s[7];
    window.restore(r.doubles("resistance_window"));
    out.truncate(cont.at.history_rows, cont.at.snapshots);
    step = cont.at.step;
  } else {
    coupled.start();
    if (sc.output.snapshots > 0) snapshot(0);
    record_load();
    record_state();
  }
  Progress progress(progress_on);
  if (o.profile) coupled.set_profile(&profile);  // the steps only, not the start-up
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  guard.check(ice, coupled.time(), step, out);  // the last good state to fall back on
  if (cont.from)  // after that check, which the uninterrupted run may not have made:
    guard.restore_max_speed(cont.from->scalar("guard_max_speed"));
  CheckpointClock clock(cont, steps);
  while (step < steps) {
    coupled.substep(dt);
    ++step;
    peri::ScopedStage timed(o.profile ? &profile : nullptr, "guard and output");
    record_load();
    if (step % sc.output.history_every == 0 || step == steps) {
      record_state();
      const auto& l = coupled.ledger();
      guard.check_energy(l.residual(), l.work_magnitude, l.initial_energy, ice, coupled.time(), step, out);
      guard.check(ice, coupled.time(), step, out);
    }
    if (interior_snapshot_at(step, steps, sc.output.snapshots)) snapshot(step);
    clock.end_of_step(step, save_checkpoint);  // after everything this step writes
    progress.update(static_cast<long>(step), static_cast<long>(steps), coupled.time());
  }
  progress.done();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = process_cpu_seconds() - cpu_start;
  if (sc.output.snapshots > 0) snapshot(step);

  coupled.update_energies();
  const auto& l = coupled.ledger();
  summary["case"] = sc.name;
  summary["points"] = ice.points.size();
  summary["bonds"] = ice.bonds.size() / 2;
  summary["directed_bonds"] = ice.bonds.size();
  summary["steps"] = step;
  summary["sim_time_s"] = coupled.time();
  summary["time_step_s"] = dt;
  summary["stable_time_step_s"] = stable;
  summary["wall_time_s"] = wall;
  summary["cpu_time_s"] = cpu;  // of the steps, every thread (cpu_clock.hpp)
  summary["threads"] = omp_get_max_threads();
  // Bond updates made: all bonds every step, or the awake points' bonds when floes sleep.
  const double bond_updates = sleeping ? sleeping->bond_updates() : static_cast<double>(ice.bonds.size()) * static_cast<double>(step);
  summary["bond_updates"] = bond_updates;
  summary["bond_updates_per_s"] = wall > 0 ? bond_updates / wall : 0.0;
  summary["points_steps_per_s"] = wall > 0 ? static_cast<double>(ice.points.size()) * static_cast<double>(step) / wall : 0.0;
  summary["damage_fraction"] = peri::broken_bond_fraction(ice.bonds, ice.initial_bonds);
  const double n = static_cast<double>(load.total.size());
  summary["ice_force_peak_N"] = vec_json(load.peak, load.peak_total);
  summary["ice_force_mean_N"] = vec_json(load.sum / n, load.sum_total / n);
  const double threshold = sc.contact.load_threshold > 0.0 ? sc.contact.load_threshold : 0.5 * load.peak_total;
  summary["ice_load_threshold_N"] = threshold;
  summary["ice_load_events"] = load.events_above(threshold);
  // Stability figures (the hard cases): the deepest hull contact over the run and now,
  // against the contact radius (a point past r_sh has crossed the hull's surface), and the
  // fastest point any guard check saw.
  summary["hull_contact_radius_m"] = hull.contact_radius();
  summary["points_cut_by_hull"] = m.points_cut_by_hull;
  summary["max_penetration_m"] = load.max_penetration;
  summary["final_max_penetration_m"] = coupled.contact().max_penetration;
  summary["max_point_speed_m_per_s"] = guard.max_speed_seen();
  if (m.ice_contact) summary["ice_contact_list_builds"] = m.ice_contact->rebuilds();
  summary["sleeping"] = sleeping_summary(sc.sleeping, sleeping ? &*sleeping : nullptr, l.sleep_loss);
  memory_summary(summary, m);
  if (o.profile) report_profile(profile, step - (cont.from ? cont.at.step : 0), wall, summary);
  io::Json ship_json = io::Json::object();
  ship_json["mode"] = std::string(scene::to_string(spec.mode));
  ship_json["mass_kg"] = derived.mass;
  ship_json["final_x_m"] = vessel.body().hull_pose().translation.x();
  ship_json["final_speed_m_per_s"] = vessel.surge_speed();
  summary["ship"] = ship_json;
  if (measure_resistance)
    summary["resistance"] = window.summary(vessel.motion().resistance, derived.mass + vessel.body().config().added_mass_surge,
                                           spec.mode == ship::MotionMode::Thrust);
  io::Json ledger = io::Json::object();
  ledger["ice_contact_impulse_N_s"] = vec_array(l.ice_contact_impulse);
  ledger["ship_contact_impulse_N_s"] = vec_array(l.ship_contact_impulse);
  ledger["contact_impulse_sum_N_s"] = vec_array(l.ice_contact_impulse + l.ship_contact_impulse);
  ledger["initial_momentum_kg_m_per_s"] = vec_array(l.initial_momentum);
  ledger["momentum_kg_m_per_s"] = vec_array(l.ice_momentum + l.ship_momentum);
  ledger["kinetic_J"] = l.ice_kinetic;
  ledger["elastic_J"] = l.elastic;
  ledger["contact_J"] = l.ice_contact + l.hull_contact;
  ledger["water_potential_J"] = l.water_potential;
  ledger["ship_kinetic_J"] = l.ship_kinetic;
  ledger["propulsion_work_J"] = l.propulsion_work;
  ledger["driven_hull_work_J"] = l.driven_work;
  ledger["drag_work_J"] = l.drag_work;
  ledger["work_magnitude_J"] = l.work_magnitude;
  ledger["fracture_J"] = l.fracture;
  ledger["sleep_loss_J"] = l.sleep_loss;
  ledger["initial_energy_J"] = l.initial_energy;
  ledger["energy_residual_J"] = l.residual();
  ledger["energy_residual_relative"] = std::abs(l.residual()) / std::max({std::abs(l.work_in()), l.initial_energy, 1e-300});
  ledger["residual_note"] = "E + fracture - E0 - work in: integration error and the energy lost to contact damping and friction";
  summary["ledger"] = ledger;
}

}  // namespace periship::app
