#include "coupling/ship_ice_coupling.hpp"

#include <algorithm>
#include <cmath>

#include "coupling/ice_stages.hpp"
#include "peri/measures.hpp"

namespace periship::coupling {

using V3 = ship::Vec3;

namespace {
V3 vec(const peri::Ledger::Vec& a) { return {a[0], a[1], a[2]}; }
peri::Ledger::Vec vec(const V3& a) { return {a[0], a[1], a[2]}; }

void put(peri::StateOut& out, const std::string& name, const V3& v) { out.put(name, std::span<const double>(v.data(), 3)); }
V3 get(const peri::StateIn& in, const std::string& name) { return Eigen::Map<const V3>(in.doubles(name, 3).data()); }
void put(peri::StateOut& out, const std::string& name, const ship::Pose& p) {
  put(out, name + "_translation", p.translation);
  out.put(name + "_rotation", std::span<const double>(p.rotation.data(), 9));  // column-major
}
ship::Pose get_pose(const peri::StateIn& in, const std::string& name) {
  ship::Pose p;
  p.translation = get(in, name + "_translation");
  p.rotation = Eigen::Map<const Eigen::Matrix3d>(in.doubles(name + "_rotation", 9).data());
  return p;
}
// The awake fraction, and with rigid floes the fraction whose bonds are computed.
std::vector<peri::HistoryColumn> sleeping_columns(const approx::SleepingFloes& s) {
  std::vector<peri::HistoryColumn> columns{{"awake_fraction", [&s] { return s.awake_fraction(); }}};
  if (s.options().rigid_touching) columns.push_back({"deforming_fraction", [&s] { return s.deforming_fraction(); }});
  return columns;
}
}  // namespace

ShipIceCoupling::ShipIceCoupling(peri::Solid& ice, const std::vector<peri::BoundaryCondition>& conditions, ship::Ship& ship,
                                 HullContact& hull, forces::IceContact* ice_contact, const forces::WaterForces* water,
                                 approx::SleepingFloes* sleeping, const EndlessField& endless)
    : ice_(ice),
      ship_(ship),
      hull_(hull),
      ice_contact_(ice_contact),
      water_(water),
      verlet_(ice, conditions),
      sleeping_(sleeping),
      endless_(endless) {
  // The force stages after the bonds, each only when the scene calls for it.
  if (ice_contact_) verlet_.add_force_stage(ice_contact_stage(ice_, *ice_contact_, ledger_));
  verlet_.add_force_stage({"ship-ice contact",
                           [this](double) {
                             contact_ = hull_.add_forces(ice_.points, pose_, velocity_, angular_velocity_,
                                                         ice_.active.deforming_subset());
                           },
                           {},
                           "hull_contact",
                           // The last wrench (the next step's first ship kick) and which points touched
                           // the hull (they get the full search next).
                           [this](peri::StateOut& out) {
                             put(out, "force", contact_.on_ship.force);
                             put(out, "torque", contact_.on_ship.torque);
                             out.put("points_in_contact", static_cast<double>(contact_.points_in_contact));
                             out.put("potential_energy", contact_.potential_energy);
                             out.put("max_penetration", contact_.max_penetration);
                             out.put("dissipation_power", contact_.dissipation_power);
                             const auto& t = hull_.touched();
                             const std::vector<std::int64_t> touched(t.begin(), t.end());
                             if (!touched.empty()) out.put("touched", std::span<const std::int64_t>(touched));
                           },
                           [this](const peri::StateIn& in) {
                             contact_.on_ship.force = get(in, "force");
                             contact_.on_ship.torque = get(in, "torque");
                             contact_.points_in_contact = static_cast<std::size_t>(in.scalar("points_in_contact"));
                             contact_.potential_energy = in.scalar("potential_energy");
                             contact_.max_penetration = in.scalar("max_penetration");
                             contact_.dissipation_power = in.scalar("dissipation_power");
                             if (!in.has("touched")) return;
                             const auto t = in.int64s("touched");
                             hull_.restore_touched(std::vector<std::uint8_t>(t.begin(), t.end()));
                           },
                           {{"hull_contact_J", [this] { return ledger_.hull_contact; }}}});
  if (water_ && water_->any()) verlet_.add_force_stage(water_stage(ice_, *water_, ledger_, &water_force_));

  const std::vector<std::string> impulses{"ice_contact_impulse", "ship_contact_impulse"};
  stages_.add(verlet_.first_half_stage());
  // Rigid floes that touch other ice move every step beside the deforming points: the same
  // kicks and drift, as bodies (approx/sleeping_floes.hpp).
  const bool rigid = sleeping && sleeping->options().rigid_touching;
  if (rigid) stages_.add({"rigid floes", [this, sleeping](double dt) { sleeping->rigid_first_half(ice_, dt); }});
  stages_.add({"ship half kick",
               [this](double dt) {
                 // The step's start, for the trapezoid rules of the ledger stage.
                 force_before_ = contact_.on_ship.force;
                 velocity_before_ = velocity_;
                 drag_before_ = water_ ? water_->last_drag_power() : 0.0;
                 dissipation_before_ = dissipation_power();
                 ship_half_kick(dt);
               },
               impulses});
  stages_.add({"ship (Bullet)",
               [this](double dt) { bullet_step(dt); },
               {"propulsion_work"},
               "ship",
               [this](peri::StateOut& out) {
                 const ship::ShipBody::State b = ship_.body().state();
                 put(out, "pose", b.pose);
                 put(out, "linear_velocity", b.linear_velocity);
                 put(out, "angular_velocity", b.angular_velocity);
                 put(out, "kinematic_target", b.kinematic_target);
                 out.put("time", b.time);
               },
               [this](const peri::StateIn& in) {
                 ship::ShipBody::State b;
                 b.pose = get_pose(in, "pose");
                 b.linear_velocity = get(in, "linear_velocity");
                 b.angular_velocity = get(in, "angular_velocity");
                 b.kinematic_target = get_pose(in, "kinematic_target");
                 b.time = in.scalar("time");
                 ship_.body().restore(b);
                 read_ship_kinematics();
               }});
  stages_.append(verlet_.force_stages());
  stages_.add(verlet_.second_half_stage());
  if (rigid) stages_.add({"rigid floes", [this, sleeping](double dt) { sleeping->rigid_second_half(ice_, dt); }});
  stages_.add({"ship half kick",
               [this](double dt) {
                 ship_half_kick(dt);
                 read_ship_kinematics();
               },
               impulses});
  stages_.add({"ledger",
               [this](double dt) { book_step_work(dt); },
               {"driven_work", "drag_work", "contact_dissipation"},
               "ledger",
               [this](peri::StateOut& out) { ledger_.save(out); },
               [this](const peri::StateIn& in) { ledger_.restore(in); }});
  if (sleeping)  // at the step's end: positions, velocities and forces all at t + dt
    stages_.add({"sleeping floes",
                 [this, sleeping](double dt) {
                   const approx::SleepingFloes::Outcome o = sleeping->update(ice_, ice_contact_, pose_, dt);
                   ledger_.sleep_loss += o.energy_dropped;
                   ledger_.book(ledger_.drag_work, o.drag_work);
                 },
                 {"sleep_loss", "drag_work"},
                 "sleeping",
                 [sleeping](peri::StateOut& out) { sleeping->save(out); },
                 [this, sleeping](const peri::StateIn& in) { sleeping->restore(in, ice_); },
                 sleeping_columns(*sleeping)});
  if (endless_.recycler)  // after the sleeping floes' decision, with every point up to date
    stages_.add({"recycle floes",
                 [this](double dt) { recycle_floes(dt); },
                 {"recycled", "recycled_momentum"},
                 "recycling",
                 [this](peri::StateOut& out) {
                   endless_.recycler->save(out);
                   out.put("steps", static_cast<double>(endless_steps_));
                   out.put("missed_kick", std::span<const double>(missed_kick_.data(), 3));
                 },
                 [this](const peri::StateIn& in) {
                   endless_.recycler->restore(in, ice_);
                   endless_steps_ = static_cast<std::int64_t>(in.scalar("steps"));
                   const auto kick = in.doubles("missed_kick", 3);
                   std::copy(kick.begin(), kick.end(), missed_kick_.begin());
                 },
                 {{"floes_recycled", [this] { return static_cast<double>(endless_.recycler->recycled()); }},
                  {"recycled_momentum_x_kg_m_per_s", [this] { return ledger_.recycled_momentum[0]; }},
                  {"recycled_momentum_y_kg_m_per_s", [this] { return ledger_.recycled_momentum[1]; }},
                  {"recycled_momentum_z_kg_m_per_s", [this] { return ledger_.recycled_momentum[2]; }}}});
}

void ShipIceCoupling::recycle_floes(double dt) {
  recycled_bodies_.clear();  // the run reads them after the step that put them back only
  // The half kick the floes put back at the last step missed, now that it has been given.
  ledger_.recycled_momentum = vec(vec(ledger_.recycled_momentum) + vec(missed_kick_));
  missed_kick_ = {0, 0, 0};
  if (++endless_steps_ % endless_.check_every != 0) return;
  field::FloeRecycler& r = *endless_.recycler;
  const double x = pose_.translation.x();
  const std::vector<std::size_t> floes = r.ready(ice_, x + endless_.hull_aft - endless_.behind,
                                                 x + endless_.hull_bow + endless_.ahead);
  if (floes.empty()) return;
  // What the floes carry away, booked: their energies (with the fracture energy of their
  // broken bonds, restored) and momentum, measured before and after the move.
  update_energies();
  const double before = ledger_.total_energy() + ledger_.fracture;
  const V3 momentum_before = vec(ledger_.ice_momentum);
  // Their forces, dropped, are the impulse dt/2 V f the next step's first half kick would
  // have given them: booked once that kick is past, so every history row balances.
  const peri::Vec3 dropped = r.recycle(ice_, floes);
  for (int a = 0; a < 3; ++a) missed_kick_[a] = 0.5 * dt * dropped[a];
  std::vector<std::int32_t> points;
  for (const std::size_t f : floes) {
    recycled_bodies_.push_back(r.body(f));
    for (std::size_t i = r.first_point(f); i < r.last_point(f); ++i) points.push_back(static_cast<std::int32_t>(i));
  }
  if (sleeping_) sleeping_->release(points, ice_);
  update_energies();
  ledger_.recycled += before - (ledger_.total_energy() + ledger_.fracture);
  ledger_.recycled_momentum = vec(vec(ledger_.recycled_momentum) + momentum_before - vec(ledger_.ice_momentum));
}

void ShipIceCoupling::read_ship_kinematics() {
  const ship::ShipBody& b = ship_.body();
  pose_ = b.pose();
  velocity_ = b.linear_velocity();
  angular_velocity_ = b.angular_velocity();
}

void ShipIceCoupling::ship_half_kick(double dt) {
  const double h = 0.5 * dt;
  ledger_.ship_contact_impulse = vec(vec(ledger_.ship_contact_impulse) + h * contact_.on_ship.force);
  ledger_.ice_contact_impulse = vec(vec(ledger_.ice_contact_impulse) - h * contact_.on_ship.force);
  ship_.body().apply_impulse(h * contact_.on_ship.force, h * contact_.on_ship.torque);
}

void ShipIceCoupling::bullet_step(double dt) {
  const double u0 = ship_.surge_speed();
  ship_.step(dt);
  // Work of thrust minus resistance over the step, at the step's mean surge speed (a driven
  // ship's propulsion is outside the balance: its work on the ice is driven_work).
  if (!ship_.body().config().kinematic)
    ledger_.book(ledger_.propulsion_work,
                 (ship_.last_thrust() - ship_.last_resistance()) * 0.5 * (u0 + ship_.surge_speed()) * dt);
  read_ship_kinematics();
}

void ShipIceCoupling::book_step_work(double dt) {
  // Work over the step by the trapezoid rule: a driven hull on the ice (the ice feels minus
  // the force on the hull), the water drag, and the contacts' friction and damping.
  if (ship_.body().config().kinematic)
    ledger_.book(ledger_.driven_work, -0.5 * dt * (force_before_.dot(velocity_before_) + contact_.on_ship.force.dot(velocity_)));
  if (water_) ledger_.book(ledger_.drag_work, 0.5 * dt * (drag_before_ + water_->last_drag_power()));
  ledger_.book(ledger_.contact_dissipation, 0.5 * dt * (dissipation_before_ + dissipation_power()));
}

double ShipIceCoupling::dissipation_power() const {
  return contact_.dissipation_power + (ice_contact_ ? ice_contact_->dissipation_power() : 0.0);
}

void ShipIceCoupling::update_momenta() {
  ledger_.ice_momentum = peri::momentum(ice_.points, ice_.material.density);
  ledger_.ship_momentum = vec(ship_.body().config().kinematic ? V3::Zero()
                                                              : V3(ship_.body().mass() * ship_.body().linear_velocity()));
}

void ShipIceCoupling::update_energies() {
  measure_ice(ledger_, ice_, ice_contact_, water_);
  update_momenta();
  ledger_.hull_contact = contact_.potential_energy;
  const ship::ShipBody& b = ship_.body();
  if (b.config().kinematic) {
    ledger_.ship_kinetic = 0.0;  // driven: its energy is not part of the ice's balance
  } else {
    const Eigen::Matrix3d inertia = pose_.rotation * b.config().inertia.asDiagonal() * pose_.rotation.transpose();
    ledger_.ship_kinetic = 0.5 * b.mass() * velocity_.squaredNorm() + 0.5 * angular_velocity_.dot(inertia * angular_velocity_);
  }
}

void ShipIceCoupling::start() {
  read_ship_kinematics();
  verlet_.start(ship_.time());
  update_momenta();
  ledger_.initial_momentum = vec(vec(ledger_.ice_momentum) + vec(ledger_.ship_momentum));
  update_energies();
  ledger_.initial_energy = ledger_.total_energy();
}

}  // namespace periship::coupling
