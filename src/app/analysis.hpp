#pragma once
// The figures a calibration case reports: what is sampled during the run (history columns)
// and the numbers that go into summary.json at the end.
#include <string>
#include <vector>

#include "app/model.hpp"
#include "io/json_writer.hpp"
#include "scene/scene.hpp"

namespace periship::app {

// Load monitor of a dynamic (Verlet) run: compression (eq 10) or three-point bending (eq 11).
class LoadAnalysis {
 public:
  LoadAnalysis(const scene::Scene& scene, const Model& model);
  // History columns this analysis adds to every row, and their values now.
  std::vector<std::string> columns() const;
  // kinetic and elastic are the energies now, J (the run samples them for its history anyway).
  std::vector<double> sample(const Model& model, const std::vector<peri::Vec3>& reactions, double t,
                             double kinetic, double elastic);
  // Whether the load has dropped enough after its peak to end the run (solver.stop_after_drop).
  bool finished(double stop_after_drop) const;
  void summarise(io::Json& summary) const;

 private:
  double load(const std::vector<peri::Vec3>& reactions) const;
  double mean_displacement(const Model& model) const;
  scene::AnalysisSpec spec_;
  int condition_ = -1;
  double peak_load_ = 0.0, peak_time_ = 0.0, peak_displacement_ = 0.0, last_load_ = 0.0;
  double peak_kinetic_ratio_ = 0.0, min_load_after_peak_ = 0.0;
  // Bending: when, where and at what load the first bonds broke.
  double first_damage_time_ = -1.0, first_damage_height_ = 0.0, first_damage_x_ = 0.0, first_damage_load_ = 0.0;
  double bottom_ = 0.0;
};

// Static (ADR) centre-line check against the elastic bar or the Euler-Bernoulli cantilever.
struct CentreLine {
  std::vector<double> position, computed, exact;  // along the line, m
  double max_rel_error = 0.0;                     // over the part away from both ends
};
CentreLine centre_line_check(const scene::Scene& scene, const Model& model);

}  // namespace periship::app
