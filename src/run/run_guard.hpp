#pragma once
// The run guard: a NaN or infinite value, or a point far faster than anything in the scene
// could make it, stops the run (exit code 3) with what, where (point, body) and when, after
// the last good state has been written to results.h5 as a snapshot.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/results_file.hpp"
#include "peri/solid.hpp"
#include "run/snapshot.hpp"
#include "scene/scene.hpp"

namespace periship::run {

class NumericalInstability : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunGuard {
 public:
  // Speed limit: 50 m/s plus 10 times the fastest motion the scene prescribes (loaders, the
  // ship); PD ice in these scenes moves at a few m/s at most.
  explicit RunGuard(const scene::Scene& sc);

  // Checks every point at time t (step). On a failure writes the last good state (from the
  // previous check that passed: the points' motion and the ship beside them, if any) as a
  // snapshot into `out` and throws NumericalInstability.
  void check(const peri::Solid& solid, std::optional<ShipAtSnapshot> ship, double t, std::int64_t step, io::ResultsFile& out);
  // Energy: `growth` is the total energy (kinetic, elastic, contact, water potential, ship
  // kinetic) plus the fracture energy, minus its start and minus the work put in (a ledger's
  // residual); `work` the magnitude of all work put in so far, `initial` the starting total.
  // Damping, friction and drag only lower it; it grows when the integration does. Fails when
  // growth > solver.energy_growth_limit * work + 1e-3 |initial| + 1e-9 J (the floor: round-off
  // of a large constant such as the water potential). Call before check() at the same step, so
  // the last good state stays the previous check's; a non-finite value is left to check().
  void check_energy(double growth, double work, double initial, const peri::Solid& solid, double t, std::int64_t step,
                    io::ResultsFile& out);
  // The largest point speed any check has seen, m/s (summary.json: max_point_speed_m_per_s).
  double max_speed_seen() const { return std::sqrt(max_v2_); }
  void restore_max_speed(double speed) { max_v2_ = speed * speed; }  // from a checkpoint

 private:
  [[noreturn]] void fail(std::ostringstream& message, const peri::Solid& solid, io::ResultsFile& out) const;
  double limit_;
  double energy_limit_;
  double max_v2_ = 0.0;
  std::array<std::vector<double>, 6> good_;  // x, y, z, vx, vy, vz at the last good check
  std::optional<ShipAtSnapshot> ship_;       // and the ship then
  double good_time_ = 0.0;
  std::int64_t good_step_ = -1;
};

}  // namespace periship::run
