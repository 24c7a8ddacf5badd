#include "run/run_guard.hpp"

#include <algorithm>

namespace periship::run {

RunGuard::RunGuard(const scene::Scene& sc) {
  double fastest = 0.0;
  for (const auto& c : sc.conditions)
    if (c.kind == peri::ConditionKind::Velocity)
      fastest = std::max(fastest, std::hypot(c.velocity[0], c.velocity[1], c.velocity[2]));
  if (sc.ship) fastest = std::max(fastest, sc.ship->speed);
  limit_ = 50.0 + 10.0 * fastest;
  energy_limit_ = sc.solver.energy_growth_limit;
}

void RunGuard::check(const peri::Solid& solid, std::optional<ShipAtSnapshot> ship, double t, std::int64_t step,
                     io::ResultsFile& out) {
  const peri::Particles& p = solid.points;
  const double limit2 = limit_ * limit_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    if (v2 > max_v2_ && v2 <= limit2) max_v2_ = v2;
    const bool finite = std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.z[i]) && std::isfinite(v2);
    if (finite && v2 <= limit2) continue;
    std::ostringstream m;
    m << "the run went numerically unstable at t = " << t << " s (step " << step << "): point " << i << " of body " << p.body[i]
      << " at (" << p.x0[i] << ", " << p.y0[i] << ", " << p.z0[i] << ") in the reference ";
    if (finite)
      m << "moves at " << std::sqrt(v2) << " m/s, above the guard's " << limit_ << " m/s";
    else
      m << "has a non-finite position or velocity";
    fail(m, solid, out);
  }
  const std::vector<double>* now[] = {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz};
  for (std::size_t k = 0; k < good_.size(); ++k) good_[k] = *now[k];  // into the arrays of the last check
  ship_ = std::move(ship);
  good_time_ = t;
  good_step_ = step;
}

void RunGuard::fail(std::ostringstream& m, const peri::Solid& solid, io::ResultsFile& out) const {
  if (good_step_ >= 0) {
    write_snapshot(out, solid, PointMotion{good_[0], good_[1], good_[2], good_[3], good_[4], good_[5]}, ship_ ? &*ship_ : nullptr,
                   good_time_, good_step_);
    out.flush();
    m << "; the last good state (t = " << good_time_ << " s, step " << good_step_ << ") is the last snapshot in results.h5";
  }
  m << ". Lower solver.safety_factor or solver.time_step.";
  throw NumericalInstability(m.str());
}

void RunGuard::check_energy(double growth, double work, double initial, const peri::Solid& solid, double t, std::int64_t step,
                            io::ResultsFile& out) {
  if (energy_limit_ <= 0.0 || !std::isfinite(growth)) return;
  const double allowed = energy_limit_ * std::abs(work) + 1e-3 * std::abs(initial) + 1e-9;
  if (growth <= allowed) return;
  std::ostringstream m;
  m << "the run went numerically unstable at t = " << t << " s (step " << step << "): the total energy grew by " << growth
    << " J beyond its start and the work put in (" << work << " J; allowed " << allowed
    << " J, solver.energy_growth_limit = " << energy_limit_ << ")";
  // Where: the fastest point, where the growing energy shows first.
  const peri::Particles& p = solid.points;
  std::size_t fastest = 0;
  double v2max = -1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    if (v2 > v2max) {
      v2max = v2;
      fastest = i;
    }
  }
  if (p.size() > 0)
    m << "; the fastest point is point " << fastest << " of body " << p.body[fastest] << " at (" << p.x0[fastest] << ", "
      << p.y0[fastest] << ", " << p.z0[fastest] << ") in the reference, at " << std::sqrt(v2max) << " m/s";
  fail(m, solid, out);
}

}  // namespace periship::run
