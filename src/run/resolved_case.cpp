#include "run/resolved_case.hpp"

#include <yaml-cpp/yaml.h>

#include "peri/material.hpp"
#include "run/run_ship.hpp"
#include "scene/case_keys.hpp"

namespace periship::run {
namespace {

using scene::Key;

// Emits every key of the description with its value, in SI; `derived` maps come from `derived`.
class Writer : public scene::KeyVisitor {
 public:
  Writer(YAML::Emitter& e, std::function<void(const std::string& path)> derived) : e_(e), derived_(std::move(derived)) {}

  bool given(const Key&, bool is_set) override { return is_set; }
  void quantity(const Key& k, double& v, scene::Dimension, std::optional<double>, scene::Range) override { key(k) << v; }
  void integer(const Key& k, std::int64_t& v, std::int64_t, std::int64_t, std::int64_t) override { key(k) << v; }
  void flag(const Key& k, bool& v, bool) override { key(k) << v; }
  void text(const Key& k, std::string& v, const std::string&) override { key(k) << v; }
  void choice(const Key& k, std::string& v, const std::string&, const std::vector<std::string>&) override { key(k) << v; }
  void vector3(const Key& k, peri::Vec3& v, scene::Dimension, std::optional<peri::Vec3>) override {
    key(k) << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2] << YAML::EndSeq;
  }
  void list(const Key& k, std::vector<double>& v, scene::Dimension) override {
    key(k) << YAML::Flow << YAML::BeginSeq;
    for (const double x : v) e_ << x;
    e_ << YAML::EndSeq;
  }
  void section(const Key& k, const std::function<void()>& keys) override {
    key(k) << YAML::BeginMap;
    nest(k.name, keys);
    e_ << YAML::EndMap;
  }
  void sections(const Key& k, std::size_t& count, const std::function<void(std::size_t)>& entry) override {
    key(k) << YAML::BeginSeq;
    for (std::size_t i = 0; i < count; ++i) {
      e_ << YAML::BeginMap;
      std::string name(k.name);  // appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "[" + std::string
      name.append("[").append(std::to_string(i)).append("]");
      nest(name, [&] { entry(i); });
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndSeq;
  }
  void derived() override { derived_(path_); }

 private:
  YAML::Emitter& key(const Key& k) { return e_ << YAML::Key << k.name << YAML::Value; }
  void nest(const std::string& name, const std::function<void()>& keys) {
    const std::string outer = path_;
    path_ += (path_.empty() ? "" : ".") + name;
    keys();
    path_ = outer;
  }
  YAML::Emitter& e_;
  std::function<void(const std::string&)> derived_;
  std::string path_;  // dotted path of the section being written
};

// The field as realised, measured from the points (written with the resolved case).
void rubble_derived(YAML::Emitter& e, const RubbleRecord& r) {
  const auto& st = r.stats;
  e << YAML::Key << "floes" << YAML::Value << st.floes << YAML::Key << "realised_concentration" << YAML::Value << st.concentration
    << YAML::Key << "realised_mean_floe_area" << YAML::Value << st.mean_area << YAML::Comment("quantiles: 10, 25, 50, 75, 90 %")
    << YAML::Key << "floe_area_std" << YAML::Value << st.std_area << YAML::Key << "floe_area_min" << YAML::Value << st.min_area
    << YAML::Key << "floe_area_max" << YAML::Value << st.max_area << YAML::Key << "floe_area_quantiles" << YAML::Value
    << YAML::Flow << YAML::BeginSeq << field::quantile(st.areas, 0.1) << field::quantile(st.areas, 0.25)
    << field::quantile(st.areas, 0.5) << field::quantile(st.areas, 0.75) << field::quantile(st.areas, 0.9) << YAML::EndSeq
    << YAML::Key << "min_gap_between_floes" << YAML::Value << st.min_gap << YAML::Key << "shrink_factor" << YAML::Value
    << r.field.shrink_factor << YAML::Key << "lower_face_z" << YAML::Value << r.spec.bottom << YAML::Key << "layers"
    << YAML::Value << r.field.layers;
}

void body_derived(YAML::Emitter& e, const scene::Scene& sc, const Model* m, std::size_t b) {
  const double delta = sc.family.horizon_factor * sc.bodies[b].spacing;
  e << YAML::Key << "derived" << YAML::Value << YAML::BeginMap << YAML::Key << "horizon" << YAML::Value << delta << YAML::Key
    << "micromodulus" << YAML::Value << peri::micromodulus(sc.material, delta);
  if (m)
    for (const auto& r : m->rubble)
      if (r.scene_body == b) rubble_derived(e, r);
  e << YAML::EndMap;
}

void vec(YAML::Emitter& e, const char* key, const ship::Vec3& v) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

// The `derived` map of the section at path: "ship.resistance" (the ITTC line's wetted area and
// length) or "ship" (mass, displacement, wetted and waterplane areas, ...).
void ship_derived(YAML::Emitter& e, const scene::Scene& sc, const ship::ShipDerived& d, const std::string& path) {
  const ship::ShipSpec& s = *sc.ship;
  const ship::MotionConfig mc = ship::motion_config(s, d);
  if (path == "ship.resistance") {
    if (s.resistance.kind == ship::ResistanceKind::Ittc1957)
      e << YAML::Key << "derived" << YAML::Value << YAML::BeginMap << YAML::Key << "wetted_area" << YAML::Value
        << mc.resistance.wetted_area << YAML::Key << "length" << YAML::Value << mc.resistance.length << YAML::EndMap;
    return;
  }
  e << YAML::Key << "derived" << YAML::Value << YAML::BeginMap << YAML::Key << "mass" << YAML::Value << d.mass << YAML::Key
    << "displacement_volume" << YAML::Value << d.design.volume << YAML::Key << "wetted_area" << YAML::Value
    << d.design.wetted_area << YAML::Key << "waterplane_area" << YAML::Value << d.design.waterplane_area << YAML::Key
    << "waterline_length" << YAML::Value << d.waterline_length << YAML::Key << "block_coefficient" << YAML::Value
    << d.block_coefficient;
  vec(e, "centre_of_buoyancy", d.design.centre_of_buoyancy);
  vec(e, "centre_of_mass", d.centre_of_mass);
  vec(e, "inertia", d.inertia);
  e << YAML::Key << "triangles" << YAML::Value << d.triangles << YAML::Key << "time_step" << YAML::Value << ship_time_step(sc);
  if (s.mode == ship::MotionMode::Thrust)
    e << YAML::Key << "balance_speed_at_final_thrust" << YAML::Value << mc.resistance.balance_speed(s.thrust.values.back());
  e << YAML::EndMap;
}

void model_derived(YAML::Emitter& e, const Model& m) {
  e << YAML::Key << "derived" << YAML::Value << YAML::BeginMap << YAML::Key << "points" << YAML::Value << m.solid.points.size()
    << YAML::Key << "directed_bonds" << YAML::Value << m.solid.bonds.size() << YAML::Key << "stable_time_step" << YAML::Value
    << m.stable_time_step << YAML::Key << "time_step" << YAML::Value << m.time_step << YAML::EndMap;
}

}  // namespace

std::string resolved_case_yaml(const scene::Scene& sc, const Model* m) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::Comment("resolved case: SI units, defaults filled in; derived values are for information");
  e << YAML::BeginMap;
  std::optional<ship::ShipDerived> ship;  // the hull built once, for ship.resistance and ship
  Writer writer(e, [&](const std::string& path) {
    if (path.empty() && m) model_derived(e, *m);
    for (std::size_t b = 0; b < sc.bodies.size(); ++b)
      if (path == "bodies[" + std::to_string(b) + "]") body_derived(e, sc, m, b);
    if (path.rfind("ship", 0) == 0) {
      if (!ship) ship = ship::derive_ship(*sc.ship);
      ship_derived(e, sc, *ship, path);
    }
  });
  scene::Scene copy = sc;  // the walk binds fields by reference; writing changes none
  scene::visit_case(writer, copy);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace periship::run
