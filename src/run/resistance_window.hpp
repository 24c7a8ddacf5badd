#pragma once
// Resistance in ice over a window of the ship's track (analysis kind `resistance`, the
// free-running study, docs/free-running.md). Every coupled step whose end finds the hull frame's
// origin at world x in [from_x, to_x) is a sample of the time t, the surge speed V, the ice load
// F_x on the ship (eq 24, x component), the thrust T and the open-water resistance R_ow(V).
//
// Surge balance of a free ship (dofs surge), (m + a_x) dV/dt = T - R_ow(V) + F_x, averaged over
// the window: T - <R_ow> + <F_x> = (m + a_x) (V_end - V_start) / (t_end - t_start).
//   thrust mode:      ice resistance R_ice = <T> - R_ow(<V>), the thrust less the open-water
//                     resistance at the mean speed; the speed is steady when the least-squares
//                     slope dV/dt times (m + a_x) is small against R_ice (inertia_fraction);
//   prescribed speed: R_ice = -<F_x>, the mean ice load against the motion.
#include <array>
#include <vector>

#include "io/json.hpp"
#include "ship/resistance.hpp"

namespace periship::run {

class ResistanceWindow {
 public:
  ResistanceWindow(double from_x, double to_x) : from_x_(from_x), to_x_(to_x) {}
  // One step's end: time, hull-origin x, surge speed, ice load on the ship along x, thrust and
  // open-water resistance of the step.
  void add(double t, double x, double speed, double ice_force_x, double thrust, double open_water);
  // summary.json's "resistance" block. effective_mass = m + a_x; thrust_mode picks R_ice.
  io::Json summary(const ship::ResistanceModel& open_water, double effective_mass, bool thrust_mode) const;
  // What it has seen so far, for checkpoints (the same numbers back give the same figures).
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  double from_x_, to_x_;
  bool passed_ = false;  // the ship has reached to_x: the window is complete
  double n_ = 0.0;
  double t0_ = 0.0, v0_ = 0.0, t_last_ = 0.0, v_last_ = 0.0;
  // Sums over the samples, times taken from t0 (so the slope's sums keep their digits).
  double st_ = 0.0, stt_ = 0.0, sv_ = 0.0, stv_ = 0.0, sf_ = 0.0, sthrust_ = 0.0, sr_ = 0.0;
  static std::array<double ResistanceWindow::*, 12> saved();
};

}  // namespace periship::run
