#include "app/run_ship.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>

#include "app/resolved_case.hpp"
#include "app/ship_resolved.hpp"
#include "io/json_writer.hpp"
#include "io/results_file.hpp"
#include "ship/build_ship.hpp"
#include "ship/mesh_validation.hpp"

namespace periship::app {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kColumns{
    "time_s", "x_m", "y_m", "heave_m", "roll_rad", "pitch_rad", "yaw_rad", "surge_speed_m_per_s",
    "heave_speed_m_per_s", "thrust_N", "resistance_N", "target_speed_m_per_s"};

// Roll, pitch, yaw (x-y-z Tait-Bryan angles, R = Rz(yaw) Ry(pitch) Rx(roll)).
ship::Vec3 angles(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace

bool is_ship_only(const scene::Scene& sc) { return sc.ship.has_value() && sc.bodies.empty(); }

int run_ship(const scene::Scene& sc, const RunOptions& o) {
  if (sc.solver.method != scene::Method::Verlet) {
    std::cerr << "periship: " << sc.file.string() << ": key 'solver.method': a ship-only run steps in time; use verlet (the default)\n";
    return 2;
  }
  try {
    const scene::ShipSpec& spec = *sc.ship;
    const ship::ShipDerived d = ship::derive_ship(spec);
    ship::Ship s(ship::body_config(spec, d), ship::motion_config(spec, d));
    const double dt = ship_time_step(sc);
    const std::int64_t steps = sc.solver.max_steps > 0 ? sc.solver.max_steps
                                                       : static_cast<std::int64_t>(std::ceil(sc.solver.end_time / dt - 1e-9));
    fs::create_directories(o.out_dir);
    if (o.overwrite)
      for (const char* f : {"results.h5", "results.xdmf", "summary.json", "case.resolved.yaml"}) fs::remove(o.out_dir / f);
    io::write_text_file_atomically(o.out_dir / "case.resolved.yaml", resolved_case_yaml(sc, nullptr));
    std::cerr << "periship: " << sc.name << ": ship only, " << d.triangles << " hull triangles, mass " << d.mass << " kg, dt = "
              << dt << " s, " << steps << " steps\n";
    const auto& motion = s.motion();
    auto target = [&](double t) {
      return motion.mode == ship::MotionMode::Thrust ? motion.resistance.balance_speed(s.thrust_at(t)) : s.prescribed_speed(t);
    };
    const double z0 = s.body().hull_pose().translation.z() - spec.initial_heave;  // design floating position
    io::ResultsFile out(o.out_dir / "results.h5");
    out.define_history("ship", kColumns);
    auto record = [&] {
      const ship::Pose p = s.body().hull_pose();
      const ship::Vec3 a = angles(p.rotation);
      const double t = s.time();
      const std::vector<double> row{t, p.translation.x(), p.translation.y(), p.translation.z() - z0, a.x(), a.y(), a.z(),
                                    s.surge_speed(), s.body().linear_velocity().z(), s.last_thrust(), s.last_resistance(), target(t)};
      out.append_history("ship", row);
    };
    const auto start = std::chrono::steady_clock::now();
    record();
    for (std::int64_t k = 1; k <= steps; ++k) {
      s.step(dt);
      if (k % sc.output.history_every == 0 || k == steps) record();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.set_attribute("case", sc.name);
    out.close();

    io::Json j = io::Json::object();
    j["case"] = sc.name;
    j["points"] = 0;
    j["bonds"] = 0;
    j["steps"] = steps;
    j["sim_time_s"] = s.time();
    j["time_step_s"] = dt;
    j["wall_time_s"] = wall;
    j["bond_updates_per_s"] = 0.0;
    j["mode"] = std::string(scene::to_string(spec.mode));
    j["dofs"] = std::string(scene::to_string(spec.dofs));
    const double v = s.surge_speed(), vt = target(s.time());
    j["final_speed_m_per_s"] = v;
    j["target_speed_m_per_s"] = vt;  // thrust: where T = R(V) for the final thrust
    j["speed_rel_error"] = vt > 0 ? v / vt - 1.0 : 0.0;
    j["final_thrust_N"] = motion.mode == ship::MotionMode::Thrust ? s.thrust_at(s.time()) : 0.0;
    j["final_resistance_N"] = motion.resistance(v);
    j["distance_m"] = s.travel();
    j["final_heave_m"] = s.body().hull_pose().translation.z() - z0;
    j["mass_kg"] = d.mass;
    j["displacement_m3"] = d.design.volume;
    j["wetted_area_m2"] = d.design.wetted_area;
    j["waterplane_area_m2"] = d.design.waterplane_area;
    j["block_coefficient"] = d.block_coefficient;
    // Heave natural period 2 pi sqrt((m + a) / (rho g A_wp)).
    j["heave_natural_period_s"] = 2.0 * std::numbers::pi *
                                  std::sqrt(d.mass * (1.0 + spec.added_mass_heave) / (spec.water_density * spec.gravity * d.design.waterplane_area));
    j["hull_triangles"] = d.triangles;
    io::write_text_file_atomically(o.out_dir / "summary.json", j.dump(2) + "\n");
    std::cerr << "periship: final speed " << v << " m/s (target " << vt << "); results in " << o.out_dir.string() << "\n";
    return 0;
  } catch (const ship::MeshError& e) {  // from derive_ship, before anything is written
    std::cerr << "periship: " << sc.file.string() << ": key 'ship.hull': bad hull mesh: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "periship: run failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace periship::app
