#include "coupling/ice_stages.hpp"

#include "peri/measures.hpp"

namespace periship::coupling {

peri::Stage ice_contact_stage(peri::Solid& ice, forces::IceContact& contact, const peri::Ledger& ledger) {
  return {"ice-ice contact",
          [&ice, &contact](double) { contact.add_forces(ice.points, ice.bonds, ice.active); },
          {},
          "ice_contact",
          [&contact](peri::StateOut& out) {
            const auto& s = contact.list_state();
            out.put("offset", std::span<const std::int64_t>(s.offset));
            const std::vector<std::int64_t> other(s.other.begin(), s.other.end());
            out.put("other", std::span<const std::int64_t>(other));
            out.put("x", std::span<const double>(s.x));
            out.put("y", std::span<const double>(s.y));
            out.put("z", std::span<const double>(s.z));
            out.put("rebuilds", static_cast<double>(s.rebuilds));
            out.put("dissipation_power", contact.dissipation_power());
          },
          [&contact](const peri::StateIn& in) {
            forces::IceContact::ListState s;
            s.offset = in.int64s("offset");
            const auto other = in.int64s("other");
            s.other.assign(other.begin(), other.end());
            s.x = in.doubles("x");
            s.y = in.doubles("y");
            s.z = in.doubles("z");
            s.rebuilds = static_cast<std::int64_t>(in.scalar("rebuilds"));
            contact.restore_list(std::move(s));
            contact.restore_dissipation_power(in.scalar("dissipation_power"));
          },
          {{"contact_J", [&ledger] { return ledger.ice_contact; }}}};
}

peri::Stage water_stage(peri::Solid& ice, const forces::WaterForces& water, const peri::Ledger& ledger, forces::Vec3* net_force) {
  std::vector<peri::HistoryColumn> columns{{"water_potential_J", [&ledger] { return ledger.water_potential; }}};
  if (net_force)
    for (int a = 0; a < 3; ++a)
      columns.push_back({std::string("water_force_") + "xyz"[a] + "_N", [net_force, a] { return (*net_force)[a]; }});
  return {"water",
          [&ice, &water, net_force](double) {
            water.add_forces(ice.points, ice.bonds, ice.active.awake_points());
            if (net_force) *net_force = water.last_net_force();
          },
          {},
          "water",
          [&water](peri::StateOut& out) { out.put("drag_power", water.last_drag_power()); },
          [&water](const peri::StateIn& in) { water.restore_last_drag_power(in.scalar("drag_power")); },
          std::move(columns)};
}

void measure_ice(peri::Ledger& l, const peri::Solid& ice, const forces::IceContact* contact, const forces::WaterForces* water) {
  const auto& p = ice.points;
  l.ice_momentum = peri::momentum(p, ice.material.density);
  l.ice_kinetic = peri::kinetic_energy(p, ice.material.density);
  l.elastic = peri::elastic_energy(p, ice.bonds, ice.material.law);
  l.ice_contact = contact ? contact->potential_energy(p) : 0.0;
  l.water_potential = water ? water->potential_energy(p) : 0.0;
  l.fracture = peri::released_energy(ice.bonds);
}

}  // namespace periship::coupling
