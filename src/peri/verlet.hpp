#pragma once
// Velocity-Verlet explicit integration of eq 1 (second order, symplectic for elastic bonds).
#include <functional>
#include <vector>

#include "peri/boundary.hpp"
#include "peri/solid.hpp"
#include "peri/stage.hpp"

namespace periship::peri {

class VerletIntegrator {
 public:
  // The force stages start with the bond forces and, when there are any, the boundary
  // conditions (their reactions and body forces).
  VerletIntegrator(Solid& solid, const std::vector<BoundaryCondition>& bcs);

  // An extra force stage (e.g. the water), run after those at every evaluation; it adds force
  // densities at time t. Stages the scene does not call for are never added.
  using ForceStage = std::function<void(Particles&, double t)>;
  // name: the stage's row in a --profile ("ice-ice contact", "water", ...).
  void add_force_stage(ForceStage stage, const char* name = "other forces") {
    forces_.add({name, [this, stage = std::move(stage)](double) { stage(solid_.points, t_); }});
  }
  void add_force_stage(Stage stage) { forces_.add(std::move(stage)); }

  // The step as stages: "integration" (the first half; it saves the points and the clock), the
  // force stages, "integration" (the second half). A caller that moves another body between the
  // drift and the forces (the ship coupling) takes the three parts apart.
  Stage first_half_stage();
  const Stages& force_stages() const { return forces_; }
  Stage second_half_stage();
  Stages stages() {
    Stages s;
    s.add(first_half_stage());
    s.append(forces_);
    s.add(second_half_stage());
    return s;
  }

  // Forces at the start (t = 0); call once before the first step.
  void start(double t);
  void step(double dt) {
    first_half(dt);
    evaluate_forces();
    second_half(dt);
  }
  void first_half(double dt);  // half kick, drift, t += dt, position constraints
  void evaluate_forces() { forces_.run(0.0, nullptr); }
  void second_half(double dt);  // half kick, velocity constraints
  double time() const { return t_; }
  // Reaction force of each constrained region after the last force evaluation, N: the force the
  // rest of the body exerts on the region (sum of V_i f_i of bond forces only).
  const std::vector<Vec3>& reactions() const { return reactions_; }

 private:
  Solid& solid_;
  const std::vector<BoundaryCondition>& bcs_;
  std::vector<Vec3> reactions_;
  Stages forces_;
  double t_ = 0.0;
};

}  // namespace periship::peri
