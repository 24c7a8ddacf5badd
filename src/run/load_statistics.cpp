#include "run/load_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace periship::run {
namespace {

io::Json interval_json(const numerics::MeanInterval& m, double sd) {
  return {{"mean_N", m.mean},
          {"ci95_half_width_N", m.half_width},
          {"std_N", sd},
          {"batches", m.batches},
          {"batch_length_samples", m.batch_size},
          {"batch_means_lag1", m.lag1},
          {"interval_reliable", m.reliable}};
}

}  // namespace

double load_filter_width(double horizon, double speed) { return speed > 0.0 ? horizon / speed : 0.0; }

LoadStatistics load_statistics(const LoadSeries& s, double from, double to, double filter_width) {
  LoadStatistics r;
  std::vector<double> fx, f;
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    if (s.time[k] < from || s.time[k] > to) continue;
    if (fx.empty()) r.from = s.time[k];
    r.to = s.time[k];
    fx.push_back(s.force_x[k]);
    f.push_back(s.force[k]);
  }
  r.samples = fx.size();
  if (r.samples < 2) return r;
  const double dt = (r.to - r.from) / static_cast<double>(r.samples - 1);
  r.force_x = numerics::batch_means(fx);
  r.force = numerics::batch_means(f);
  r.std_x = numerics::standard_deviation(fx);
  r.std = numerics::standard_deviation(f);
  r.raw_peak = *std::max_element(f.begin(), f.end());
  // The odd step count nearest the width (rounded up when even), so the window is centred; at
  // most the samples.
  r.filter_steps = numerics::centred_width(std::max<std::size_t>(1, static_cast<std::size_t>(std::round(filter_width / dt))),
                                           r.samples);
  r.filter_width = static_cast<double>(r.filter_steps) * dt;
  const std::vector<double> smooth = numerics::moving_average(f, r.filter_steps);
  r.filtered_peak = *std::max_element(smooth.begin(), smooth.end());
  r.filtered_std = numerics::standard_deviation(smooth);
  const double mean = numerics::mean(smooth);
  // The crossings are counted on the filtered series, which spans the window less the width.
  const double span = static_cast<double>(smooth.size() - 1) * dt;
  for (int k = 1; k <= 3; ++k) {
    Exceedance e{k, mean + k * r.filtered_std, 0, 0.0};
    e.upcrossings = numerics::upcrossings(smooth, e.level);
    e.per_second = span > 0.0 ? static_cast<double>(e.upcrossings) / span : 0.0;
    r.exceedances.push_back(e);
  }
  return r;
}

io::Json to_json(const LoadStatistics& s, const std::string& filter) {
  io::Json j = {{"from_s", s.from},
                {"to_s", s.to},
                {"samples", s.samples},
                {"force_x", interval_json(s.force_x, s.std_x)},
                {"force", interval_json(s.force, s.std)},
                {"raw_peak_N", s.raw_peak}};
  io::Json& f = j["filtered"];
  f = {{"filter", filter},
       {"width_s", s.filter_width},
       {"width_steps", s.filter_steps},
       {"peak_N", s.filtered_peak},
       {"std_N", s.filtered_std}};
  for (const Exceedance& e : s.exceedances)
    f["exceedances"].push_back({{"level", "mean + " + std::to_string(e.sds) + " std"},
                                {"level_N", e.level},
                                {"upcrossings", e.upcrossings},
                                {"per_s", e.per_second}});
  return j;
}

}  // namespace periship::run
