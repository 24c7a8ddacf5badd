#pragma once
// Sleeping floes: a floe that nothing touches and that is farther than an
// activation distance from the hull moves as a rigid body under the water's forces
// (approx/rigid_floe.hpp), and its bonds are not computed. It wakes, back to full
// peridynamics, when the hull comes within the activation distance or a point of any other
// piece of ice comes within reach (the contact distance plus half the ice-ice skin).
//
// The unit that sleeps is a piece: a set of points joined by intact bonds (a floe, or a
// fragment of one once cracks cut it through). The sleeping points leave every pass of the
// step (bonds, contacts, water, integration); their floes move on a clock of their own, one
// velocity-Verlet step of check_every x dt under the water's forces at each decision (the
// heave of a floe takes about 1.3 s, thousands of such steps). Decisions are taken at the
// end of every check_every-th step, with every point at the same time:
//  - going to sleep keeps the piece's momentum and angular momentum exactly and drops the
//    kinetic energy of its internal vibration;
//  - waking takes the current (rigid) positions as the undeformed state of the piece's intact
//    bonds: each one's reference length becomes its current length, so the piece wakes free
//    of stress and the bond forces, zero to rounding, match the forces the step carries. The elastic
//    energy the bonds held when the piece fell asleep is dropped.
// Both drops are booked in the ledger (`sleep_loss`), so the energy balance still closes.
//
// With `rigid_touching`, touching another piece no longer keeps a piece in peridynamics: far
// from the hull, a piece whose bonds all stay below `rigid_below` of their critical stretch
// (peri::any_bond_beyond) becomes a rigid floe that moves every step, with its points in
// the contact and water passes and their forces driving the body; only its bonds are not
// computed. It turns back into peridynamics (as a sleeping floe wakes) when the hull comes
// near or a point's force density would take its bonds to `rigid_below` of the tensile
// critical stretch (peri::load_stretch_fraction), and goes to sleep once untouched for
// quiet_checks decisions; a sleeping floe touched far from the hull turns rigid.
#include <cstdint>
#include <vector>

#include "ship/hull_footprint.hpp"
#include "forces/ice_contact.hpp"
#include "approx/piece_labels.hpp"
#include "approx/rigid_floe.hpp"
#include "forces/water.hpp"
#include "peri/boundary.hpp"
#include "peri/solid.hpp"
#include "peri/stage.hpp"

namespace periship::approx {

struct SleepOptions {
  bool enabled = false;
  double activation_distance = 2.0;  // m from the hull
  std::int64_t check_every = 50;     // steps between decisions
  std::int64_t quiet_checks = 3;     // untouched and far for this many decisions before sleeping
  std::int64_t min_points = 8;       // smaller pieces stay awake (they have few bonds anyway)
  bool rigid_touching = false;       // touching pieces far from the hull may move as rigid floes
  double rigid_below = 0.5;          // of the critical stretch: the bound a rigid floe's loads stay under
};

class SleepingFloes {
 public:
  // conditions: points under a boundary condition never sleep. footprint: where the hull
  // wakes. water: the forces a sleeping floe moves under (null: none, it drifts freely).
  SleepingFloes(const SleepOptions& options, const peri::Solid& ice, const std::vector<peri::BoundaryCondition>& conditions,
                ship::HullFootprint footprint, const forces::WaterForces* water);

  struct Outcome {
    double energy_dropped = 0.0;  // by the transitions, J
    double drag_work = 0.0;       // of the water on the sleeping floes since the last decision, J
  };
  // Call at the end of every step of length dt: counts the awake points and bonds of the step
  // just taken; every check_every-th call, brings the sleeping floes up to now and decides.
  // contact may be null (no ice-ice contact). Moving the sleeping floes bumps
  // ice.active.sleeper_moves.
  Outcome update(peri::Solid& ice, const forces::IceContact* contact, const ship::Pose& hull_pose, double dt);
  // The rigid (touching) floes' share of a velocity-Verlet step, beside the integrator's: the
  // first half (kick with the last wrench, drift, the points where the bodies are, their forces
  // cleared for the force stages) and the second (the new wrench, kick, the points' velocities).
  void rigid_first_half(peri::Solid& ice, double dt);
  void rigid_second_half(peri::Solid& ice, double dt);

  const SleepOptions& options() const { return options_; }
  std::size_t awake_points() const { return awake_count_; }
  double awake_fraction() const { return total_ > 0 ? static_cast<double>(awake_count_) / static_cast<double>(total_) : 1.0; }
  std::size_t sleeping_pieces() const { return floes_.size() - touching_.size(); }
  std::size_t rigid_pieces() const { return touching_.size(); }
  // Points whose bonds are computed (neither asleep nor rigid), as a fraction of all.
  double deforming_fraction() const {
    return total_ > 0 ? static_cast<double>(deforming_count_) / static_cast<double>(total_) : 1.0;
  }
  std::int64_t sleeps() const { return sleeps_; }
  std::int64_t wakes() const { return wakes_; }
  std::int64_t rigid_turns() const { return rigid_turns_; }  // pieces that turned rigid (from peridynamics or asleep)
  // Over the steps so far: the mean and least awake fraction, and the directed bond updates
  // made (the bonds of the deforming points, every step).
  double mean_awake_fraction() const { return record_.steps > 0 ? record_.fraction_sum / record_.steps : 1.0; }
  double least_awake_fraction() const { return record_.least_fraction; }
  double mean_deforming_fraction() const { return record_.steps > 0 ? record_.deforming_sum / record_.steps : 1.0; }
  // Over the decisions so far: the mean fraction of the points within the activation distance
  // of the hull (held in peridynamics by nearness alone, whatever their loads).
  double mean_near_hull_fraction() const {
    const std::int64_t decisions = options_.enabled ? static_cast<std::int64_t>(record_.steps) / options_.check_every : 0;
    return decisions > 0 ? near_sum_ / static_cast<double>(decisions) : 0.0;
  }
  double bond_updates() const { return record_.bond_updates; }

  // Points the field has put back whole elsewhere (field/floe_recycler.hpp), their bonds
  // reset: the sleeping or rigid floes holding any of them are dissolved without a wake (their
  // points deform, their counts start again), and the pieces are found anew (broken bonds
  // were restored). Call after the reset.
  void release(const std::vector<std::int32_t>& points, peri::Solid& ice);

  // Checkpoints: everything above, and the rigid bodies. restore() goes after the bonds (it
  // finds the pieces again) and rebuilds the solid's awake list and asleep flags.
  void save(peri::StateOut& out) const;
  void restore(const peri::StateIn& in, peri::Solid& ice);

 private:
  void wake(std::size_t floe, peri::Solid& ice);
  void rebuild_active(peri::Solid& ice);
  // The water's forces on the sleeping (not rigid) points now, their floes' wrenches; returns the drag power.
  double evaluate(peri::Solid& ice);
  // move(floe) on every rigid (touching) floe, in parallel.
  template <class Move>
  void each_rigid(Move move);
  // One velocity-Verlet step of dt for every sleeping (not rigid) floe; returns the drag work over it.
  double advance(peri::Solid& ice, double dt);

  SleepOptions options_;
  ship::HullFootprint footprint_;
  const forces::WaterForces* water_;
  double drag_power_ = 0.0;          // on the sleeping floes at their last evaluation, W
  std::vector<std::uint8_t> held_;   // under a boundary condition: never sleeps
  std::vector<std::int64_t> quiet_;  // per point: decisions in a row its piece was quiet (far, calm, untouched)
  std::vector<std::int64_t> calm_;   // per point: decisions in a row far and below rigid_below (= quiet_ without rigid_touching)
  std::vector<std::int32_t> touching_;  // the rigid floes (moved every step), ascending
  std::vector<std::int32_t> floe_of_;   // per point: its sleeping floe, or -1
  std::vector<RigidFloe> floes_;
  PieceLabels pieces_;  // the pieces of ice, updated where bonds broke
  double density_;
  std::size_t total_ = 0, awake_count_ = 0, deforming_count_ = 0;
  double deforming_bonds_ = 0;  // directed bonds of the deforming points
  struct Record {
    double steps = 0, fraction_sum = 0, least_fraction = 1, bond_updates = 0, deforming_sum = 0;
  } record_;
  std::int64_t sleeps_ = 0, wakes_ = 0, rigid_turns_ = 0;
  double near_sum_ = 0.0;  // the near-hull fractions of the decisions so far
};

}  // namespace periship::approx
