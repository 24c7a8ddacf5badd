#pragma once
// The one energy and momentum ledger of a run, ice alone or ice and ship. Each stage books its
// own terms (the stage list names them, peri/stage.hpp); the energies and momenta now are
// measured only when a history row asks (they cost passes over every bond and point).
//   residual = E + fracture + sleep loss + recycled - E0 - work in,
// what no term explains: the integration error.
#include <array>
#include <cmath>

#include "peri/stage.hpp"

namespace periship::peri {

struct Ledger {
  using Vec = std::array<double, 3>;
  Vec ice_contact_impulse{0, 0, 0};   // given to the ice by the hull, N s
  Vec ship_contact_impulse{0, 0, 0};  // given to the ship by the ice, N s (would-be, if kinematic)
  Vec ice_momentum{0, 0, 0};          // now, kg m/s
  Vec ship_momentum{0, 0, 0};         // m V of the body now, kg m/s
  Vec initial_momentum{0, 0, 0};      // ice + ship at the start
  Vec recycled_momentum{0, 0, 0};     // the ice's, taken out by floes put back at rest (field/floe_recycler.hpp)
  // Energies now, J.
  double ice_kinetic = 0, elastic = 0, ice_contact = 0, hull_contact = 0, water_potential = 0, ship_kinetic = 0;
  double propulsion_work = 0;  // work of thrust minus resistance on the ship so far, J
  double driven_work = 0;      // work of a prescribed-speed hull on the ice so far, J
  double drag_work = 0;        // work of the water drag on the ice so far, J (<= 0)
  // Work of contact friction and damping so far, J (<= 0): the trapezoid rule on their power,
  // the force's dissipative part against the sliding velocity (forces/contact_law.hpp).
  double contact_dissipation = 0;
  // Work of the boundary conditions (and, in a run without a ship, the water drag) so far, J:
  // the trapezoid rule on their power plus the change of the constrained kinetic energy.
  double boundary_work = 0;
  double last_power = 0, last_constrained_kinetic = 0;  // W and J at the end of the last step
  double fracture = 0;                                  // elastic energy broken bonds held when they broke, J
  double work_magnitude = 0;                            // sum of |each step's work| of the terms above, J (run guard)
  double sleep_loss = 0;  // energy sleeping floes dropped: vibration on sleeping, strain on waking, J
  double recycled = 0;    // energy (with their fracture energy) floes put back at rest took out, J
  double initial_energy = 0;

  double total_energy() const { return ice_kinetic + elastic + ice_contact + hull_contact + water_potential + ship_kinetic; }
  double work_in() const { return propulsion_work + driven_work + drag_work + contact_dissipation + boundary_work; }
  double residual() const { return total_energy() + fracture + sleep_loss + recycled - initial_energy - work_in(); }

  // A work term's step: booked, and its magnitude counted for the run guard.
  void book(double& term, double w) {
    term += w;
    work_magnitude += std::abs(w);
  }
  void start_boundary_work(double power, double constrained_kinetic) {
    last_power = power;
    last_constrained_kinetic = constrained_kinetic;
  }
  void add_boundary_step(double dt, double power, double constrained_kinetic) {
    book(boundary_work, 0.5 * dt * (last_power + power) + (constrained_kinetic - last_constrained_kinetic));
    start_boundary_work(power, constrained_kinetic);
  }

  // Every term under its name.
  template <class Self, class F>
  static void each(Self& l, F&& f) {
    f("ice_contact_impulse", l.ice_contact_impulse.data(), 3);
    f("ship_contact_impulse", l.ship_contact_impulse.data(), 3);
    f("ice_momentum", l.ice_momentum.data(), 3);
    f("ship_momentum", l.ship_momentum.data(), 3);
    f("initial_momentum", l.initial_momentum.data(), 3);
    f("recycled_momentum", l.recycled_momentum.data(), 3);
    for (auto [name, x] : {std::pair{"ice_kinetic", &l.ice_kinetic},
                           {"elastic", &l.elastic},
                           {"ice_contact", &l.ice_contact},
                           {"hull_contact", &l.hull_contact},
                           {"water_potential", &l.water_potential},
                           {"ship_kinetic", &l.ship_kinetic},
                           {"propulsion_work", &l.propulsion_work},
                           {"driven_work", &l.driven_work},
                           {"drag_work", &l.drag_work},
                           {"contact_dissipation", &l.contact_dissipation},
                           {"boundary_work", &l.boundary_work},
                           {"last_power", &l.last_power},
                           {"last_constrained_kinetic", &l.last_constrained_kinetic},
                           {"fracture", &l.fracture},
                           {"work_magnitude", &l.work_magnitude},
                           {"sleep_loss", &l.sleep_loss},
                           {"recycled", &l.recycled},
                           {"initial_energy", &l.initial_energy}})
      f(name, x, 1);
  }
  void save(StateOut& out) const {
    each(*this, [&](const char* name, const double* x, std::size_t n) { out.put(name, std::span<const double>(x, n)); });
  }
  void restore(const StateIn& in) {
    each(*this, [&](const char* name, double* x, std::size_t n) {
      const auto v = in.doubles(name, static_cast<std::int64_t>(n));
      for (std::size_t k = 0; k < n; ++k) x[k] = v[k];
    });
  }
};

}  // namespace periship::peri
