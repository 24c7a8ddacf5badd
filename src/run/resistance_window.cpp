#include "run/resistance_window.hpp"

#include <stdexcept>

namespace periship::run {

void ResistanceWindow::add(double t, double x, double speed, double ice_force_x, double thrust, double open_water) {
  if (x >= to_x_) passed_ = true;
  if (x < from_x_ || x >= to_x_) return;
  if (n_ == 0.0) {
    t0_ = t;
    v0_ = speed;
  }
  const double tau = t - t0_;
  n_ += 1.0;
  st_ += tau;
  stt_ += tau * tau;
  sv_ += speed;
  stv_ += tau * speed;
  sf_ += ice_force_x;
  sthrust_ += thrust;
  sr_ += open_water;
  t_last_ = t;
  v_last_ = speed;
}

io::Json ResistanceWindow::summary(const ship::ResistanceModel& open_water, double effective_mass, bool thrust_mode) const {
  io::Json j = {{"from_x_m", from_x_},
                {"to_x_m", to_x_},
                {"window_complete", passed_ && n_ >= 2.0},
                {"window_samples", static_cast<std::int64_t>(n_)}};
  if (n_ < 2.0) return j;  // the ship never crossed the window: nothing to report
  const double mean_v = sv_ / n_, mean_f = sf_ / n_, mean_t = sthrust_ / n_;
  // Least-squares slope of V(t) over the window.
  const double var_t = stt_ - st_ * st_ / n_;
  const double slope = var_t > 0.0 ? (stv_ - st_ * sv_ / n_) / var_t : 0.0;
  const double r_ow = open_water(mean_v);
  const double r_ice = thrust_mode ? mean_t - r_ow : -mean_f;
  const double duration = t_last_ - t0_;
  j["window_start_s"] = t0_;
  j["window_end_s"] = t_last_;
  j["window_mean_speed_m_per_s"] = mean_v;
  j["window_speed_slope_m_per_s2"] = slope;
  j["window_speed_change_m_per_s"] = v_last_ - v0_;
  j["effective_mass_kg"] = effective_mass;
  j["inertia_force_N"] = effective_mass * slope;
  j["inertia_fraction"] = r_ice != 0.0 ? effective_mass * slope / r_ice : 0.0;
  j["window_mean_thrust_N"] = mean_t;
  j["open_water_resistance_N"] = r_ow;  // R_ow at the mean speed (ship::ResistanceModel)
  j["window_mean_open_water_resistance_N"] = sr_ / n_;
  j["window_mean_ice_force_x_N"] = mean_f;
  j["ice_resistance_N"] = r_ice;
  // The window's surge balance of a free ship: T - <R_ow> + <F_x> - (m + a_x) dV / dt, zero up
  // to the integrator and the sampling (only for a ship free in surge alone).
  if (thrust_mode)
    j["surge_balance_residual_N"] = mean_t - sr_ / n_ + mean_f -
                                    (duration > 0.0 ? effective_mass * (v_last_ - v0_) / duration : 0.0);
  return j;
}

// The numbers a checkpoint holds, in its order (one list, so saving and restoring agree).
std::array<double ResistanceWindow::*, 12> ResistanceWindow::saved() {
  return {&ResistanceWindow::n_,      &ResistanceWindow::t0_, &ResistanceWindow::v0_,      &ResistanceWindow::t_last_,
          &ResistanceWindow::v_last_, &ResistanceWindow::st_, &ResistanceWindow::stt_,     &ResistanceWindow::sv_,
          &ResistanceWindow::stv_,    &ResistanceWindow::sf_, &ResistanceWindow::sthrust_, &ResistanceWindow::sr_};
}

std::vector<double> ResistanceWindow::state() const {
  std::vector<double> s{passed_ ? 1.0 : 0.0};
  for (const auto member : saved()) s.push_back(this->*member);
  return s;
}

void ResistanceWindow::restore(const std::vector<double>& s) {
  if (s.size() != 1 + saved().size()) throw std::runtime_error("checkpoint: the resistance window's state has the wrong length");
  passed_ = s[0] != 0.0;
  for (std::size_t k = 0; k < saved().size(); ++k) this->*saved()[k] = s[k + 1];
}

}  // namespace periship::run
