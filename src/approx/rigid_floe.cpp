#include "approx/rigid_floe.hpp"

namespace periship::approx {

using V3 = Eigen::Vector3d;

namespace {
V3 position(const peri::Particles& p, std::int32_t i) { return V3(p.x[i], p.y[i], p.z[i]); }
V3 velocity(const peri::Particles& p, std::int32_t i) { return V3(p.vx[i], p.vy[i], p.vz[i]); }
}  // namespace

bool make_rigid_floe(const peri::Particles& p, double density, std::vector<std::int32_t> points, RigidFloe& f) {
  f = RigidFloe{};
  f.points = std::move(points);
  V3 first_moment = V3::Zero(), momentum = V3::Zero();
  for (const std::int32_t i : f.points) {
    const double m = density * p.volume[i];
    f.mass += m;
    first_moment += m * position(p, i);
    momentum += m * velocity(p, i);
  }
  f.centre = first_moment / f.mass;
  f.velocity = momentum / f.mass;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const std::int32_t i : f.points) {
    const double m = density * p.volume[i];
    const V3 r = position(p, i) - f.centre;
    f.rx.push_back(r.x());
    f.ry.push_back(r.y());
    f.rz.push_back(r.z());
    inertia += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    f.angular_momentum += m * r.cross(velocity(p, i) - f.velocity);
  }
  // Point masses in a line have no inertia about it; a floe of two layers never does.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  if (!(eig.eigenvalues().minCoeff() > 1e-9 * eig.eigenvalues().maxCoeff())) return false;
  f.inverse_inertia_body = inertia.inverse();
  gather_wrench(p, f);
  return true;
}

double kinetic_energy_beyond_rigid(const peri::Particles& p, double density, const RigidFloe& f) {
  const V3 w = f.angular_velocity();
  double beyond = 0.0;
  for (std::size_t a = 0; a < f.points.size(); ++a) {
    const std::int32_t i = f.points[a];
    const V3 rigid = f.velocity + w.cross(f.rotation * V3(f.rx[a], f.ry[a], f.rz[a]));
    // v^2 - v_rigid^2 summed is |v - v_rigid|^2 summed: the rigid field is the projection.
    beyond += 0.5 * density * p.volume[i] * (velocity(p, i) - rigid).squaredNorm();
  }
  return beyond;
}

void gather_wrench(const peri::Particles& p, RigidFloe& f) {
  V3 force = V3::Zero(), torque = V3::Zero();
  for (const std::int32_t i : f.points) {
    const V3 fi = p.volume[i] * V3(p.fx[i], p.fy[i], p.fz[i]);
    force += fi;
    torque += (position(p, i) - f.centre).cross(fi);
  }
  f.force = force;
  f.torque = torque;
}

void half_kick(RigidFloe& f, double dt) {
  f.velocity += 0.5 * dt / f.mass * f.force;
  f.angular_momentum += 0.5 * dt * f.torque;
}

namespace {
Eigen::Matrix3d turn(const V3& w, double dt) {
  const double angle = w.norm() * dt;
  return angle > 0.0 ? Eigen::AngleAxisd(angle, w / w.norm()).toRotationMatrix() : Eigen::Matrix3d::Identity();
}
}  // namespace

void drift(RigidFloe& f, double dt) {
  f.centre += dt * f.velocity;
  // Midpoint rule for the rotation: w at the half-turned orientation (the inertia turns with
  // the body), so an unsymmetric top keeps its energy to second order in w dt.
  const Eigen::Matrix3d half = turn(f.angular_velocity(), 0.5 * dt) * f.rotation;
  f.rotation = turn(f.angular_velocity_at(half), dt) * f.rotation;
}

void write_motion(const RigidFloe& f, peri::Particles& p) {
  const V3 w = f.angular_velocity();
  for (std::size_t a = 0; a < f.points.size(); ++a) {
    const std::int32_t i = f.points[a];
    const V3 q = f.rotation * V3(f.rx[a], f.ry[a], f.rz[a]);
    const V3 x = f.centre + q, v = f.velocity + w.cross(q);
    p.x[i] = x.x();
    p.y[i] = x.y();
    p.z[i] = x.z();
    p.vx[i] = v.x();
    p.vy[i] = v.y();
    p.vz[i] = v.z();
  }
}

void write_velocities(const RigidFloe& f, peri::Particles& p) {
  const V3 w = f.angular_velocity();
  for (std::size_t a = 0; a < f.points.size(); ++a) {
    const std::int32_t i = f.points[a];
    const V3 v = f.velocity + w.cross(f.rotation * V3(f.rx[a], f.ry[a], f.rz[a]));
    p.vx[i] = v.x();
    p.vy[i] = v.y();
    p.vz[i] = v.z();
  }
}

}  // namespace periship::approx
