#include "run/run_ship.hpp"

#include <cmath>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include "ship/build_ship.hpp"

namespace periship::run {
namespace {

// Roll, pitch, yaw (x-y-z Tait-Bryan angles, R = Rz(yaw) Ry(pitch) Rx(roll)).
ship::Vec3 angles(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

class ShipRun final : public SteppedRun {
 public:
  ShipRun(const scene::Scene& sc, const Model& m, io::ResultsFile& out)
      : sc_(sc),
        spec_(*sc.ship),
        d_(*m.ship),
        out_(out),
        s_(ship::body_config(spec_, d_), ship::motion_config(spec_, d_)),
        z0_(s_.body().hull_pose().translation.z() - spec_.initial_heave) {  // the design floating position
    out_.define_history("ship", {"time_s", "x_m", "y_m", "heave_m", "roll_rad", "pitch_rad", "yaw_rad", "surge_speed_m_per_s",
                                 "heave_speed_m_per_s", "thrust_N", "resistance_N", "target_speed_m_per_s"});
    std::cerr << "periship: " << sc.name << ": ship only, " << d_.triangles << " hull triangles, mass " << d_.mass
              << " kg, dt = " << m.time_step << " s, " << step_count(sc, m.time_step) << " steps\n";
  }

  std::vector<std::string> history_tables() const override { return {"ship"}; }
  bool writes_snapshots() const override { return false; }  // no points; the pose is in the history
  void start() override { record(); }
  // Not checkpointed: run_case gives a ship-only run no checkpoint clock and refuses --resume.
  void save(peri::StateOut&) const override { throw std::logic_error("a ship-only run is not checkpointed"); }
  void restore(const peri::StateIn&) override { throw std::logic_error("a ship-only run is not checkpointed"); }
  double time() const override { return s_.time(); }
  void step(double dt) override { s_.step(dt); }
  bool records_last_step() const override { return true; }

  EnergyCheck record() override {
    const ship::Pose p = s_.body().hull_pose();
    const ship::Vec3 a = angles(p.rotation);
    const double t = s_.time();
    out_.append_history("ship", std::vector<double>{t, p.translation.x(), p.translation.y(), p.translation.z() - z0_, a.x(),
                                                    a.y(), a.z(), s_.surge_speed(), s_.body().linear_velocity().z(),
                                                    s_.last_thrust(), s_.last_resistance(), target(t)});
    return {};  // no ice: nothing for the energy guard
  }

  void summarise(io::Json& j, std::int64_t, double) override {
    const auto& motion = s_.motion();
    j["mode"] = std::string(scene::to_string(spec_.mode));
    j["dofs"] = std::string(scene::to_string(spec_.dofs));
    const double v = s_.surge_speed(), vt = target(s_.time());
    j["final_speed_m_per_s"] = v;
    j["target_speed_m_per_s"] = vt;  // thrust: where T = R(V) for the final thrust
    j["speed_rel_error"] = vt > 0 ? v / vt - 1.0 : 0.0;
    j["final_thrust_N"] = motion.mode == ship::MotionMode::Thrust ? s_.thrust_at(s_.time()) : 0.0;
    j["final_resistance_N"] = motion.resistance(v);
    j["distance_m"] = s_.travel();
    j["final_heave_m"] = s_.body().hull_pose().translation.z() - z0_;
    j["mass_kg"] = d_.mass;
    j["displacement_m3"] = d_.design.volume;
    j["wetted_area_m2"] = d_.design.wetted_area;
    j["waterplane_area_m2"] = d_.design.waterplane_area;
    j["block_coefficient"] = d_.block_coefficient;
    // Heave natural period 2 pi sqrt((m + a) / (rho g A_wp)).
    j["heave_natural_period_s"] = 2.0 * std::numbers::pi *
                                  std::sqrt(d_.mass * (1.0 + spec_.added_mass_heave) /
                                            (spec_.water_density * spec_.gravity * d_.design.waterplane_area));
    j["hull_triangles"] = d_.triangles;
    out_.set_attribute("case", sc_.name);
    std::cerr << "periship: final speed " << v << " m/s (target " << vt << ")\n";
  }

 private:
  // The speed the ship heads for: the prescribed one, or where thrust meets resistance.
  double target(double t) const {
    const auto& motion = s_.motion();
    return motion.mode == ship::MotionMode::Thrust ? motion.resistance.balance_speed(s_.thrust_at(t)) : s_.prescribed_speed(t);
  }

  const scene::Scene& sc_;
  const ship::ShipSpec& spec_;
  const ship::ShipDerived& d_;
  io::ResultsFile& out_;
  ship::Ship s_;
  double z0_;
};

}  // namespace

double ship_time_step(const scene::Scene& sc) { return sc.solver.time_step > 0 ? sc.solver.time_step : 0.01; }

bool is_ship_only(const scene::Scene& sc) { return sc.ship.has_value() && sc.bodies.empty(); }

Model ship_only_model(const scene::Scene& sc) {
  Model m;
  m.ship = ship::derive_ship(*sc.ship);
  m.time_step = ship_time_step(sc);
  return m;
}

std::unique_ptr<SteppedRun> ship_run(const scene::Scene& sc, Model& m, io::ResultsFile& out) {
  return std::make_unique<ShipRun>(sc, m, out);
}

}  // namespace periship::run
