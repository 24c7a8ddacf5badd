#include "cli/study.hpp"

#include <sstream>

#include "scene/input_error.hpp"
#include "scene/scene.hpp"

namespace periship::cli {

namespace {

std::vector<std::pair<std::string, std::vector<std::string>>> settings_of(const scene::Scene& sc) {
  auto number = [](double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
  };
  // Every body's spacing times f (the bodies keep their ratio).
  auto spacing = [&](double f) {
    std::vector<std::string> sets;
    for (std::size_t b = 0; b < sc.bodies.size(); ++b)
      sets.push_back("bodies[" + std::to_string(b) + "].spacing=" + number(f * sc.bodies[b].spacing));
    return sets;
  };
  const double dx = sc.bodies.empty() ? 0.0 : sc.bodies.front().spacing;
  std::vector<std::pair<std::string, std::vector<std::string>>> v;
  v.push_back({"reference: dx " + number(0.5 * dx) + " m (finest)", spacing(0.5)});
  v.push_back({"case as given: dx " + number(dx) + " m", {}});
  v.push_back({"dx " + number(2.0 * dx) + " m", spacing(2.0)});
  v.push_back({"safety factor " + number(0.5 * sc.solver.safety_factor),
               {"solver.safety_factor=" + number(0.5 * sc.solver.safety_factor)}});
  if (sc.family.horizon_factor != 4.0) v.push_back({"horizon factor 4.0", {"discretisation.horizon_factor=4.0"}});
  if (sc.ship)
    for (const double f : {0.5, 2.0})
      v.push_back({"contact stiffness x " + number(f),
                   {"contact.hull_stiffness_factor=" + number(f * sc.contact.hull.stiffness_factor),
                    "contact.ice_stiffness_factor=" + number(f * sc.contact.ice.stiffness_factor)}});
  if (sc.contact.ice_ice) v.push_back({"approximation: no ice-ice contact", {"contact.ice_ice=false"}});
  if (sc.water && sc.water->drag) v.push_back({"approximation: no water drag", {"water.drag=false"}});
  if (sc.ship && !sc.bodies.empty() && !sc.sleeping.enabled)
    v.push_back({"approximation: sleeping floes (2 m)", {"sleeping.enabled=true"}});
  return v;
}

}  // namespace

std::vector<LabelledVariant> study_variants(const SweepOptions& o) {
  const scene::Scene sc = scene::read_scene(o.case_file, o.overrides);
  std::vector<std::size_t> rubble;
  for (std::size_t b = 0; b < sc.bodies.size(); ++b)
    if (sc.bodies[b].shape == scene::Shape::Rubble) rubble.push_back(b);
  if (!o.seeds.empty() && rubble.empty())
    throw scene::InputError(o.case_file.string(), 0, "--seeds", "the case has no rubble body whose seed could vary");
  std::vector<LabelledVariant> out;
  // Without --seeds, one group (no seed) with the case's own seeds.
  for (const std::string& seed : o.seeds.empty() ? std::vector<std::string>{""} : o.seeds)
    for (auto& [label, sets] : settings_of(sc)) {
      if (!seed.empty())
        for (const std::size_t b : rubble) sets.push_back("bodies[" + std::to_string(b) + "].seed=" + seed);
      out.push_back({label, seed, sets});
    }
  return out;
}

}  // namespace periship::cli
