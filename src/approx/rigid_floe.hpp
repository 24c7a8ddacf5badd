#pragma once
// A sleeping floe: a connected piece of ice moved as one rigid body. Its points
// keep their forces from the water and from contacts; their sum and moment drive the body
// by the same velocity-Verlet kicks and drift the points take, and the points are then put
// where the body is, x_i = c + R r_i, moving at v_i = v + w x (R r_i).
//
// The body's bonds are not computed while it sleeps: bond forces are internal, so they add
// nothing to the sum nor (central forces) to the moment, and a rigid motion leaves every
// stretch as it was.
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "peri/particles.hpp"

namespace periship::approx {

struct RigidFloe {
  std::vector<std::int32_t> points;                                    // ascending
  double mass = 0.0;                                                   // kg
  Eigen::Matrix3d inverse_inertia_body = Eigen::Matrix3d::Identity();  // about the centre of mass, body frame, 1/(kg m^2)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();                    // centre of mass, world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();                  // of the centre, m/s
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();          // about the centre, world, kg m^2/s
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();              // world from body
  std::vector<double> rx, ry, rz;                                      // each point's place in the body frame, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();  // at the last evaluation
  bool touching = false;  // moved every step, its points in the force passes (a rigid floe), not on the sleeping clock

  Eigen::Vector3d angular_velocity() const { return angular_velocity_at(rotation); }
  // The angular velocity its momentum gives at orientation R (the inertia turns with the body).
  Eigen::Vector3d angular_velocity_at(const Eigen::Matrix3d& R) const {
    return R * (inverse_inertia_body * (R.transpose() * angular_momentum));
  }
};

// The rigid body that carries the points' linear and angular momentum exactly (least-squares
// rigid velocity field), in the body frame of their current positions. Forces from the
// arrays' current contents. Returns false (and leaves `floe` unusable) if the points are
// (nearly) collinear, so one axis has no inertia.
bool make_rigid_floe(const peri::Particles& p, double density, std::vector<std::int32_t> points, RigidFloe& floe);

// Kinetic energy the points have beyond the rigid motion, J: what going to sleep discards
// (the points' internal vibration). Call before write_velocities.
double kinetic_energy_beyond_rigid(const peri::Particles& p, double density, const RigidFloe& floe);

// Sum and moment about the centre of V_i f_i over the floe's points (the arrays hold force
// densities), in point order.
void gather_wrench(const peri::Particles& p, RigidFloe& floe);
// Half kick of dt/2 with the last wrench.
void half_kick(RigidFloe& floe, double dt);
// Drift over dt: centre by the velocity, rotation by exp(dt w) with w from the momentum.
void drift(RigidFloe& floe, double dt);
// The points moving with the body (velocities), and also where it is (motion: positions and
// velocities, each point's turned place computed once).
void write_velocities(const RigidFloe& floe, peri::Particles& p);
void write_motion(const RigidFloe& floe, peri::Particles& p);

}  // namespace periship::approx
