#pragma once
// The ship as a Bullet rigid body (double-precision Bullet, pkg-config bullet-float64), in its
// own dynamics world: z up, gravity set explicitly along -z, no deactivation. The body frame
// is the hull frame (x forward, y port, z up) moved to the centre of mass.
//
// Call order, once per coupling substep (the ship-ice coupling relies on it):
//   1. read the kinematics: pose(), linear_velocity(), angular_velocity(), velocity_at(p) --
//      the state at the start of the step (the body's own transform and velocities, never the
//      interpolated motion state);
//   2. apply_external_wrench() any number of times: summed for this step;
//   3. a kinematic body: set_kinematic_pose(pose at the end of this step);
//   4. step(dt): adds hull hydrostatics (if on), heave damping and the added-mass scaling, then
//      exactly one Bullet step, stepSimulation(dt, 0); the applied wrench is then cleared.
#include <memory>

#include "ship/hull_mesh.hpp"
#include "ship/hydrostatics.hpp"

namespace periship::ship {

// Degrees of freedom left free (the others are held by Bullet's linear/angular factors).
enum class Dofs { Surge, SurgeSwayYaw, All };

struct ShipBodyConfig {
  HullMesh hull;                       // hull frame
  double mass = 0.0;                   // kg
  Vec3 centre_of_mass = Vec3::Zero();  // hull frame
  Vec3 inertia = Vec3::Zero();         // principal moments about the centre of mass, body axes, kg m^2
  Vec3 hull_origin = Vec3::Zero();     // world position of the hull frame's origin at t = 0
  Dofs dofs = Dofs::Surge;
  bool kinematic = false;         // moved by set_kinematic_pose; Bullet derives its velocity
  bool hydrostatics = false;      // buoyancy of the clipped hull every step (for dofs All)
  double water_density = 1000.0;  // kg/m^3
  double gravity = 9.81;          // m/s^2, along -z
  double water_level = 0.0;       // z of the calm water plane
  // Added mass along the body x (surge) and z (heave) axes, kg: the body then obeys
  // (m + a) dV/dt = F along those axes. Realised by scaling the acceleration Bullet sees:
  // the applied force is S (F + m g) - m g with S = R diag(m/(m+a_x), 1, m/(m+a_z)) R^T.
  double added_mass_surge = 0.0;
  double added_mass_heave = 0.0;
  double heave_damping = 0.0;        // linear damping force -c w_z along z, N s/m
  double initial_surge_speed = 0.0;  // dynamic bodies: velocity along x at t = 0, m/s
};

class ShipBody {
 public:
  explicit ShipBody(const ShipBodyConfig& config);
  ~ShipBody();
  ShipBody(ShipBody&&) noexcept;
  ShipBody& operator=(ShipBody&&) noexcept;

  // Force at the centre of mass and torque about it (world frame), for the next step only.
  void apply_external_wrench(const Vec3& force, const Vec3& torque);
  // An instantaneous change of momentum now (linear impulse at the centre of mass, angular
  // impulse about it, world frame; N s and N m s): the coupling's half kicks of the contact
  // force. Held dofs and the added mass apply as for forces; a kinematic body ignores it.
  void apply_impulse(const Vec3& linear, const Vec3& angular);
  // Kinematic bodies: the body-frame pose the next step() ends at.
  void set_kinematic_pose(const Pose& body_pose);
  // Exactly one Bullet step of dt seconds.
  void step(double dt);

  Pose pose() const;              // body frame (centre of mass) -> world
  Pose hull_pose() const;         // hull frame -> world
  Vec3 linear_velocity() const;   // of the centre of mass, world
  Vec3 angular_velocity() const;  // world
  Vec3 velocity_at(const Vec3& world_point) const;
  const HullMesh& body_mesh() const;  // the hull in the body frame

  double time() const;
  double mass() const;

  // Everything a step depends on, for checkpoints: restoring it continues the motion bitwise.
  struct State {
    Pose pose;  // body frame -> world
    Vec3 linear_velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
    Pose kinematic_target;  // the pose a kinematic body's next step ends at
    double time = 0.0;
  };
  State state() const;
  void restore(const State& s);
  const ShipBodyConfig& config() const;
  // The external wrench summed for the last step (the ice load, say, or the towing force a
  // kinematic ship needs: not applied to it).
  Wrench last_external_wrench() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periship::ship
