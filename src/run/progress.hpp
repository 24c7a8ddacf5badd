#pragma once
// A one-line progress report on stderr (simulated time, steps per second, time left), shown
// only once a run has lasted a few seconds and then at most every two seconds.
#include <chrono>
#include <cstdio>

namespace periship::run {

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), start_(Clock::now()), last_(start_) {}
  void update(long step, long total_steps, double sim_time) {
    if (!due()) return;
    const double since_start = seconds(Clock::now() - start_);
    const double rate = step / since_start;
    const double left = rate > 0 ? (total_steps - step) / rate : 0.0;
    std::fprintf(stderr, "\r  t = %.4g s  step %ld/%ld  %.0f steps/s  ~%.0f s left   ", sim_time, step, total_steps, rate, left);
    std::fflush(stderr);
  }
  // Relaxation (ADR) has no end time: show the residual against its target instead.
  void update_relaxation(long iteration, double residual, double tolerance) {
    if (!due()) return;
    std::fprintf(stderr, "\r  ADR iteration %ld  %.0f it/s  residual %.2e (target %.1e)   ", iteration,
                 iteration / seconds(Clock::now() - start_), residual, tolerance);
    std::fflush(stderr);
  }
  void done() {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  // Whether to print now: enabled, past the first few seconds, and two seconds since the last.
  bool due() {
    if (!enabled_) return false;
    const auto now = Clock::now();
    if (seconds(now - start_) < 3.0 || seconds(now - last_) < 2.0) return false;
    last_ = now;
    shown_ = true;
    return true;
  }
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
  bool enabled_, shown_ = false;
  Clock::time_point start_, last_;
};

}  // namespace periship::run
