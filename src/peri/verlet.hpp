#pragma once
// Velocity-Verlet explicit integration of eq 1 (second order, symplectic for elastic bonds).
#include <functional>
#include <vector>

#include "peri/boundary.hpp"
#include "peri/solid.hpp"
#include "peri/stage_profile.hpp"

namespace periship::peri {

class VerletIntegrator {
 public:
  VerletIntegrator(Solid& solid, const std::vector<BoundaryCondition>& bcs);

  // An extra force stage (e.g. the water), run after the bond forces at every evaluation; it
  // adds force densities at time t. Stages the scene does not call for are never added.
  using ForceStage = std::function<void(Particles&, double t)>;
  // name: the stage's row in a --profile ("ice-ice contact", "water", ...).
  void add_force_stage(ForceStage stage, const char* name = "other forces") {
    stages_.push_back(std::move(stage));
    stage_names_.push_back(name);
  }
  // Times every stage of every step into `profile` from now on (null: no timing).
  void set_profile(StageProfile* profile) { profile_ = profile; }

  // Forces at the start (t = 0); call once before the first step.
  void start(double t);
  // One step of dt: half kick, drift, constraints, forces at t + dt, half kick.
  void step(double dt);
  // The same step in its three parts, for a caller that moves another body between the drift
  // and the force evaluation (the ship coupling): first_half(dt); ...; evaluate_forces();
  // second_half(dt). step(dt) is exactly these three calls.
  void first_half(double dt);   // half kick, drift, t += dt, position constraints
  void evaluate_forces();       // bond forces, reactions, body forces, the force stages
  void second_half(double dt);  // half kick, velocity constraints
  double time() const { return t_; }
  // Continue from a checkpoint: the points (with their forces f(t)) are already restored, so
  // only the clock is set; no force evaluation, which would change velocity-dependent forces.
  void resume_at(double t) { t_ = t; }
  // Reaction force of each constrained region after the last force evaluation, N: the force the
  // rest of the body exerts on the region (sum of V_i f_i of bond forces only).
  const std::vector<Vec3>& reactions() const { return reactions_; }

 private:
  Solid& solid_;
  const std::vector<BoundaryCondition>& bcs_;
  std::vector<Vec3> reactions_;
  std::vector<ForceStage> stages_;
  std::vector<const char*> stage_names_;
  StageProfile* profile_ = nullptr;
  double t_ = 0.0;
};

}  // namespace periship::peri
