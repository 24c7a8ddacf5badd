#pragma once
// The figures a calibration case reports: what is sampled during the run (history columns)
// and the numbers that go into summary.json at the end.
#include <string>
#include <vector>

#include "run/model.hpp"
#include "io/json.hpp"
#include "scene/scene.hpp"

namespace periship::run {

// Load monitor of a dynamic (Verlet) run: compression (eq 10) or three-point bending (eq 11).
class LoadAnalysis {
 public:
  LoadAnalysis(const scene::Scene& scene, const Model& model);
  // History columns this analysis adds to every row, and their values now.
  std::vector<std::string> columns() const;
  // What the run samples for its history anyway, passed on rather than computed again.
  struct Measures {
    double time = 0.0, kinetic = 0.0, elastic = 0.0, broken_fraction = 0.0;
  };
  std::vector<double> sample(const Model& model, const std::vector<peri::Vec3>& reactions, const Measures& now);
  // Whether bonds have broken and the load has since fallen below stop_after_drop times its
  // peak, so the test is over (solver.stop_after_drop). Without the fracture condition, the
  // load's swing in the first stress waves would end a run before anything broke.
  bool finished(double stop_after_drop) const;
  void summarise(io::Json& summary) const;
  // What it has seen so far, for checkpoints (the same numbers back give the same figures).
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  scene::AnalysisSpec spec_;
  int condition_ = -1;
  double peak_load_ = 0.0, peak_time_ = 0.0, peak_displacement_ = 0.0, last_load_ = 0.0;
  double peak_kinetic_ratio_ = 0.0, min_load_after_peak_ = 0.0, broken_fraction_ = 0.0;
  // Bending: when, where and at what load the first bonds broke.
  double first_damage_time_ = -1.0, first_damage_height_ = 0.0, first_damage_x_ = 0.0, first_damage_load_ = 0.0;
  double bottom_ = 0.0;
};

// Static (ADR) centre-line check against the elastic bar or the Euler-Bernoulli cantilever.
struct CentreLine {
  std::vector<double> position, computed, exact;  // along the line, m
  double max_rel_error = 0.0;                     // over the part away from both ends
  // Cantilever only: Timoshenko's deflection (bending + shear) and the error against it, the
  // classical reference for a beam as stocky as ours (L/h = 9.3).
  std::vector<double> exact_timoshenko;
  double max_rel_error_timoshenko = 0.0;
};
CentreLine centre_line_check(const scene::Scene& scene, const Model& model);

}  // namespace periship::run
