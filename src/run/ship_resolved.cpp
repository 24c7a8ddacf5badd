#include "run/ship_resolved.hpp"

#include <yaml-cpp/yaml.h>

namespace periship::run {
namespace {

void vec(YAML::Emitter& e, const char* key, const ship::Vec3& v) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

}  // namespace

double ship_time_step(const scene::Scene& sc) { return sc.solver.time_step > 0 ? sc.solver.time_step : 0.01; }

ShipDerivedYaml::ShipDerivedYaml(const scene::Scene& sc)
    : sc_(sc), d_(ship::derive_ship(*sc.ship)), mc_(ship::motion_config(*sc.ship, d_)) {}

void ShipDerivedYaml::emit(YAML::Emitter& e, const std::string& path) const {
  const ship::ShipSpec& s = *sc_.ship;
  if (path == "ship.resistance") {
    if (s.resistance.kind == ship::ResistanceKind::Ittc1957)
      e << YAML::Key << "derived" << YAML::Value << YAML::BeginMap << YAML::Key << "wetted_area" << YAML::Value
        << mc_.resistance.wetted_area << YAML::Key << "length" << YAML::Value << mc_.resistance.length << YAML::EndMap;
    return;
  }
  e << YAML::Key << "derived" << YAML::Value << YAML::BeginMap << YAML::Key << "mass" << YAML::Value << d_.mass << YAML::Key
    << "displacement_volume" << YAML::Value << d_.design.volume << YAML::Key << "wetted_area" << YAML::Value
    << d_.design.wetted_area << YAML::Key << "waterplane_area" << YAML::Value << d_.design.waterplane_area << YAML::Key
    << "waterline_length" << YAML::Value << d_.waterline_length << YAML::Key << "block_coefficient" << YAML::Value
    << d_.block_coefficient;
  vec(e, "centre_of_buoyancy", d_.design.centre_of_buoyancy);
  vec(e, "centre_of_mass", d_.centre_of_mass);
  vec(e, "inertia", d_.inertia);
  e << YAML::Key << "triangles" << YAML::Value << d_.triangles << YAML::Key << "time_step" << YAML::Value << ship_time_step(sc_);
  if (s.mode == ship::MotionMode::Thrust)
    e << YAML::Key << "balance_speed_at_final_thrust" << YAML::Value << mc_.resistance.balance_speed(s.thrust.values.back());
  e << YAML::EndMap;
}

}  // namespace periship::run
