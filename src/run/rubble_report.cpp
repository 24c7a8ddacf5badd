#include "run/rubble_report.hpp"

namespace periship::run {

void write_rubble_summary(io::Json& summary, const scene::Scene& sc, const Model& m) {
  if (m.rubble.empty()) return;
  io::Json fields = io::Json::array();
  for (const auto& r : m.rubble) {
    const auto& st = r.stats;
    io::Json f = io::Json::object();
    f["body"] = sc.bodies[r.scene_body].name;
    f["first_body_id"] = r.first_body;
    f["floes"] = st.floes;
    std::size_t points = 0;
    for (const auto id : m.solid.points.body)
      points += id >= r.first_body && id < r.first_body + static_cast<std::int32_t>(st.floes);
    f["points"] = points;
    f["target_concentration"] = r.spec.concentration;
    f["concentration"] = st.concentration;
    f["target_mean_floe_area_m2"] = r.spec.mean_floe_area;
    f["mean_floe_area_m2"] = st.mean_area;
    io::Json d = io::Json::object();
    d["std_m2"] = st.std_area;
    d["min_m2"] = st.min_area;
    d["p10_m2"] = field::quantile(st.areas, 0.10);
    d["p25_m2"] = field::quantile(st.areas, 0.25);
    d["median_m2"] = field::quantile(st.areas, 0.50);
    d["p75_m2"] = field::quantile(st.areas, 0.75);
    d["p90_m2"] = field::quantile(st.areas, 0.90);
    d["max_m2"] = st.max_area;
    d["areas_m2"] = st.areas;
    f["floe_area_distribution"] = d;
    f["min_gap_between_floes_m"] = st.min_gap;
    f["contact_radius_m"] = r.spec.contact_radius;
    f["shrink_factor"] = r.field.shrink_factor;
    f["lower_face_z_m"] = r.spec.bottom;
    fields.push_back(f);
  }
  summary["rubble"] = fields;
}

}  // namespace periship::run
