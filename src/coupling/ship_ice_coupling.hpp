#pragma once
// The substep protocol between the ice (peridynamic solid, velocity Verlet) and the ship
// (Bullet): one ordered list of stages (peri/stage.hpp), built once from the case, with no lag
// anywhere; docs/design.md ("Ice and ship") lists the stages and what each does. The contact
// force enters ice and ship as the same leapfrog half kicks, so their impulses cancel to
// round-off every step and the closed system's momentum is conserved. A prescribed-speed ship
// takes no kicks: the ice cannot slow it, and W is the ice load it feels (eq 24).
#include "approx/sleeping_floes.hpp"
#include "coupling/hull_contact.hpp"
#include "field/floe_recycler.hpp"
#include "forces/ice_contact.hpp"
#include "forces/water.hpp"
#include "peri/ledger.hpp"
#include "peri/verlet.hpp"
#include "ship/ship_motion.hpp"

namespace periship::coupling {

// A field that never ends (field/floe_recycler.hpp): floes wholly `behind` aft of the hull's
// aft end come back in wholly `ahead` of its bow, checked every check_every steps (with
// sleeping floes, at their decisions, when every point is up to date). The hull's ends are x
// in its body frame, taken along the world's x (the ship keeps its heading).
struct EndlessField {
  field::FloeRecycler* recycler = nullptr;
  double hull_aft = 0.0, hull_bow = 0.0;  // m, body frame
  double behind = 0.0, ahead = 0.0;       // m
  std::int64_t check_every = 50;
};

class ShipIceCoupling {
 public:
  // ice_contact, water and sleeping may be null (not in the scene); the others are required.
  // All are borrowed and must outlive the coupling. With sleeping floes, the steps' passes
  // skip the sleeping points, which move rigidly on their own clock.
  ShipIceCoupling(peri::Solid& ice, const std::vector<peri::BoundaryCondition>& conditions, ship::Ship& ship, HullContact& hull,
                  forces::IceContact* ice_contact, const forces::WaterForces* water, approx::SleepingFloes* sleeping = nullptr,
                  const EndlessField& endless = {});
  ShipIceCoupling(const ShipIceCoupling&) = delete;
  ShipIceCoupling& operator=(const ShipIceCoupling&) = delete;

  // Forces at t = 0 with the ship where it starts; call once before the first substep.
  void start();
  void substep(double dt) { stages_.run(dt, profile_); }
  // The substep's stages; their save and restore are the coupled run's checkpoint.
  const peri::Stages& stages() const { return stages_; }

  double time() const { return verlet_.time(); }
  // The ice load of eq 24 at the last evaluation: the force on the hull and its torque.
  const HullContactResult& contact() const { return contact_; }
  const peri::Ledger& ledger() const { return ledger_; }
  // The bodies (floes) the last substep put back ahead (empty at most steps).
  const std::vector<std::int32_t>& recycled_bodies() const { return recycled_bodies_; }
  // Recomputes the energies and momenta of the ledger (not done every substep: they cost
  // passes over the bonds and points; the impulses and work terms are kept every substep).
  void update_energies();
  // The momenta alone (ice and ship), e.g. for a check after every substep.
  void update_momenta();
  // Times the substep's stages into `profile` (null: no timing), for --profile.
  void set_profile(peri::StageProfile* profile) { profile_ = profile; }

 private:
  void read_ship_kinematics();
  void ship_half_kick(double dt);
  void bullet_step(double dt);
  void book_step_work(double dt);
  double dissipation_power() const;  // of the hull's and the ice's contacts now, W
  void recycle_floes(double dt);     // every check_every-th call: the floes behind, put back ahead

  peri::Solid& ice_;
  ship::Ship& ship_;
  HullContact& hull_;
  forces::IceContact* ice_contact_;
  const forces::WaterForces* water_;
  peri::VerletIntegrator verlet_;
  peri::Stages stages_;
  ship::Pose pose_;
  ship::Vec3 velocity_ = ship::Vec3::Zero(), angular_velocity_ = ship::Vec3::Zero();
  // At the start of the step, for the ledger's trapezoid rules.
  ship::Vec3 force_before_ = ship::Vec3::Zero(), velocity_before_ = ship::Vec3::Zero();
  double drag_before_ = 0.0, dissipation_before_ = 0.0;
  HullContactResult contact_;
  forces::Vec3 water_force_{0, 0, 0};  // the water's net force on the awake points, N (its stage's history)
  peri::Ledger ledger_;
  peri::StageProfile* profile_ = nullptr;
  approx::SleepingFloes* sleeping_;
  EndlessField endless_;
  std::int64_t endless_steps_ = 0;             // steps since the start, for the checks
  peri::Ledger::Vec missed_kick_{0, 0, 0};     // dt/2 V f of the floes put back at the last step, N s
  std::vector<std::int32_t> recycled_bodies_;  // the bodies the last substep put back
};

}  // namespace periship::coupling
