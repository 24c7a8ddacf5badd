#include "peri/verlet.hpp"

namespace periship::peri {

VerletIntegrator::VerletIntegrator(Solid& solid, const std::vector<BoundaryCondition>& bcs)
    : solid_(solid), bcs_(bcs), reactions_(bcs.size(), Vec3{0, 0, 0}) {}

void VerletIntegrator::start(double t) {
  t_ = t;
  constrain_positions(solid_.points, bcs_, t_);
  constrain_velocities(solid_.points, bcs_, t_);
  evaluate_forces();
}

void VerletIntegrator::evaluate_forces() {
  {
    ScopedStage timed(profile_, solid_.fracture ? "bonds and fracture" : "bonds");
    solid_.compute_bond_forces();
  }
  {
    ScopedStage timed(profile_, "boundary conditions");
    for (std::size_t c = 0; c < bcs_.size(); ++c)
      reactions_[c] = region_force(solid_.points, bcs_[c].points);
    add_body_forces(solid_.points, bcs_, t_);
  }
  for (std::size_t s = 0; s < stages_.size(); ++s) {
    ScopedStage timed(profile_, stage_names_[s]);
    stages_[s](solid_.points, t_);
  }
}

namespace {
// Calls pass(first, last) on every range of awake points: all of them at once, or, while
// floes sleep, the awake ranges (a sleeping point is moved by its rigid floe instead). Only
// the awake points' data is read: testing every point's flag streamed the sleeping half of
// the field through the cache twice a step (5.1 with sleeping floes: 0.157 ms a step, 0.071
// over the ranges).
template <class Pass>
void over_awake(const Particles& p, const Solid::ActivePoints& active, Pass pass) {
  for_each_range(static_cast<std::int64_t>(p.size()), active.some_asleep ? &active.awake_ranges : nullptr, pass);
}
// u += c w, component by component, over the points [first, last).
void add_scaled(double* __restrict ux, double* __restrict uy, double* __restrict uz, const double* __restrict wx,
                const double* __restrict wy, const double* __restrict wz, double c, std::int64_t first, std::int64_t last) {
#pragma omp simd
  for (std::int64_t i = first; i < last; ++i) {
    ux[i] += c * wx[i];
    uy[i] += c * wy[i];
    uz[i] += c * wz[i];
  }
}
void half_kick(Particles& p, double dt, double density, const Solid::ActivePoints& active) {
  const double h = 0.5 * dt / density;
  over_awake(p, active, [&p, h](std::int64_t first, std::int64_t last) {
    add_scaled(p.vx.data(), p.vy.data(), p.vz.data(), p.fx.data(), p.fy.data(), p.fz.data(), h, first, last);
  });
}
void drift(Particles& p, double dt, const Solid::ActivePoints& active) {
  over_awake(p, active, [&p, dt](std::int64_t first, std::int64_t last) {
    add_scaled(p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(), dt, first, last);
  });
}
}  // namespace

void VerletIntegrator::first_half(double dt) {
  ScopedStage timed(profile_, "integration");
  Particles& p = solid_.points;
  half_kick(p, dt, solid_.material.density, solid_.active);
  drift(p, dt, solid_.active);
  t_ += dt;
  constrain_positions(p, bcs_, t_);
}

void VerletIntegrator::second_half(double dt) {
  ScopedStage timed(profile_, "integration");
  half_kick(solid_.points, dt, solid_.material.density, solid_.active);
  constrain_velocities(solid_.points, bcs_, t_);
}

void VerletIntegrator::step(double dt) {
  first_half(dt);
  evaluate_forces();
  second_half(dt);
}

}  // namespace periship::peri
