#include "ship/ship_body.hpp"

#include <btBulletDynamicsCommon.h>

#include <stdexcept>

namespace periship::ship {
namespace {

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 eig(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

btTransform bt(const Pose& p) {
  btMatrix3x3 b;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) b[r][k] = p.rotation(r, k);
  return btTransform(b, bt(p.translation));
}

// Inertia tensor about the centre of mass in world axes at attitude R: R diag(I) R^T, kg m^2.
Eigen::Matrix3d inertia_world(const Eigen::Matrix3d& R, const Vec3& inertia) { return R * inertia.asDiagonal() * R.transpose(); }

Pose pose_of(const btTransform& t) {
  Pose p;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) p.rotation(r, k) = t.getBasis()[r][k];
  p.translation = eig(t.getOrigin());
  return p;
}

// Holds the target of a kinematic body; Bullet reads it once per step (saveKinematicState).
struct TargetMotionState : btMotionState {
  btTransform target;
  explicit TargetMotionState(const btTransform& t) : target(t) {}
  void getWorldTransform(btTransform& out) const override { out = target; }
  void setWorldTransform(const btTransform&) override {}  // only called for dynamic bodies
};

}  // namespace

struct ShipBody::Impl {
  ShipBodyConfig cfg;
  HullMesh body_mesh;
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btEmptyShape shape;  // no Bullet contacts: ship-ice contact is the coupling's
  std::unique_ptr<TargetMotionState> motion;
  std::unique_ptr<btRigidBody> body;
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  Wrench last_external;
  double time = 0.0;

  explicit Impl(const ShipBodyConfig& c) : cfg(c), body_mesh(c.hull) {
    if (!(c.mass > 0)) throw std::invalid_argument("ship body: the mass must be positive");
    for (Vec3& v : body_mesh.vertices) v -= c.centre_of_mass;
    world.setGravity(btVector3(0, 0, -c.gravity));  // Bullet's default is -10 along y
    btTransform start;
    start.setIdentity();
    start.setOrigin(bt(c.hull_origin + c.centre_of_mass));
    motion = std::make_unique<TargetMotionState>(start);
    const double m = c.kinematic ? 0.0 : c.mass;  // Bullet: kinematic bodies have zero mass
    btRigidBody::btRigidBodyConstructionInfo info(m, motion.get(), &shape, c.kinematic ? btVector3(0, 0, 0) : bt(c.inertia));
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    info.m_friction = 0.0;
    body = std::make_unique<btRigidBody>(info);
    if (c.kinematic) body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    // No implicit gyroscopic term: step() keeps the angular momentum itself (see there).
    body->setFlags(body->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
    body->setActivationState(DISABLE_DEACTIVATION);
    if (c.dofs != Dofs::All) {  // surge, or surge, sway and yaw
      const double sway_yaw = c.dofs == Dofs::SurgeSwayYaw ? 1 : 0;
      body->setLinearFactor(btVector3(1, sway_yaw, 0));
      body->setAngularFactor(btVector3(0, 0, sway_yaw));
    }
    if (!c.kinematic) body->setLinearVelocity(btVector3(c.initial_surge_speed, 0, 0));  // heading +x at t = 0
    world.addRigidBody(body.get());
  }
  ~Impl() { world.removeRigidBody(body.get()); }

  // v scaled by S = R diag(m/(m+a_x), 1, m/(m+a_z)) R^T, the added mass (see ShipBodyConfig).
  Vec3 added_mass_scaled(const Eigen::Matrix3d& R, const Vec3& v) const {
    const Vec3 scale(cfg.mass / (cfg.mass + cfg.added_mass_surge), 1.0, cfg.mass / (cfg.mass + cfg.added_mass_heave));
    return R * scale.asDiagonal() * R.transpose() * v;
  }
};

ShipBody::ShipBody(const ShipBodyConfig& c) : impl_(std::make_unique<Impl>(c)) {}
ShipBody::~ShipBody() = default;
ShipBody::ShipBody(ShipBody&&) noexcept = default;
ShipBody& ShipBody::operator=(ShipBody&&) noexcept = default;

void ShipBody::apply_external_wrench(const Vec3& f, const Vec3& t) {
  impl_->force += f;
  impl_->torque += t;
}

void ShipBody::set_kinematic_pose(const Pose& p) {
  if (!impl_->cfg.kinematic) throw std::logic_error("set_kinematic_pose on a dynamic ship body");
  impl_->motion->target = bt(p);
}

void ShipBody::step(double dt) {
  Impl& s = *impl_;
  const ShipBodyConfig& c = s.cfg;
  s.last_external = {s.force, s.torque};
  if (!c.kinematic) {
    Vec3 f = s.force, t = s.torque;
    const Pose p = pose();
    if (c.hydrostatics) {
      const Wrench b = buoyancy_wrench(hydrostatics(s.body_mesh, p, c.water_level), c.water_density, c.gravity, p.translation);
      f += b.force;
      t += b.torque;
    }
    f.z() -= c.heave_damping * linear_velocity().z();
    if (c.added_mass_surge != 0.0 || c.added_mass_heave != 0.0) {
      const Vec3 weight(0, 0, -c.mass * c.gravity);
      f = s.added_mass_scaled(p.rotation, f + weight) - weight;
    }
    s.body->applyCentralForce(bt(f));
    s.body->applyTorque(bt(t));
  }
  // Angular momentum L = I_world w before the step, plus the torque impulse Bullet adds.
  const bool free_rotation = !c.kinematic && c.dofs == Dofs::All;
  Vec3 angular_momentum = Vec3::Zero();
  if (free_rotation)
    angular_momentum = inertia_world(pose().rotation, c.inertia) * angular_velocity() + dt * eig(s.body->getTotalTorque());
  s.world.stepSimulation(dt, 0);  // maxSubSteps = 0: exactly one step of dt
  // Bullet turns the body at constant w, so I_world w drifts as the inertia turns with it; set
  // w from the conserved L at the new attitude (a torque-free body then keeps L to round-off).
  if (free_rotation) s.body->setAngularVelocity(bt(inertia_world(pose().rotation, c.inertia).inverse() * angular_momentum));
  s.force.setZero();
  s.torque.setZero();
  s.time += dt;
}

void ShipBody::apply_impulse(const Vec3& linear, const Vec3& angular) {
  Impl& s = *impl_;
  const ShipBodyConfig& c = s.cfg;
  if (c.kinematic) return;
  const bool added_mass = c.added_mass_surge != 0.0 || c.added_mass_heave != 0.0;
  const Vec3 j = added_mass ? s.added_mass_scaled(pose().rotation, linear) : linear;
  s.body->applyCentralImpulse(bt(j));       // v += J m^-1, times the linear factor (held dofs)
  s.body->applyTorqueImpulse(bt(angular));  // w += I^-1 L, times the angular factor
}

Pose ShipBody::pose() const { return pose_of(impl_->body->getWorldTransform()); }

Pose ShipBody::hull_pose() const {
  Pose p = pose();
  p.translation -= p.rotation * impl_->cfg.centre_of_mass;
  return p;
}

Vec3 ShipBody::linear_velocity() const { return eig(impl_->body->getLinearVelocity()); }
Vec3 ShipBody::angular_velocity() const { return eig(impl_->body->getAngularVelocity()); }
Vec3 ShipBody::velocity_at(const Vec3& p) const { return linear_velocity() + angular_velocity().cross(p - pose().translation); }

ShipBody::State ShipBody::state() const {
  return {pose(), linear_velocity(), angular_velocity(), pose_of(impl_->motion->target), impl_->time};
}

void ShipBody::restore(const State& s) {
  Impl& m = *impl_;
  const btTransform t = bt(s.pose);
  // Velocities first: setCenterOfMassTransform copies them into the interpolation state.
  m.body->setLinearVelocity(bt(s.linear_velocity));
  m.body->setAngularVelocity(bt(s.angular_velocity));
  // Twice: for a kinematic body the first call stores the old transform as the interpolation
  // (previous-step) transform, from which Bullet derives the next velocity.
  m.body->setCenterOfMassTransform(t);
  m.body->setCenterOfMassTransform(t);
  m.motion->target = bt(s.kinematic_target);
  m.time = s.time;
}

const HullMesh& ShipBody::body_mesh() const { return impl_->body_mesh; }
double ShipBody::time() const { return impl_->time; }
double ShipBody::mass() const { return impl_->cfg.mass; }
const ShipBodyConfig& ShipBody::config() const { return impl_->cfg; }
Wrench ShipBody::last_external_wrench() const { return impl_->last_external; }

}  // namespace periship::ship
