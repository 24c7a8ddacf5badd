#pragma once
// The ice load's statistics for summary.json (whole run, and a window of it): the mean with its
// 95 % interval, the spread, the raw peak (the paper's measure) and the peak and exceedances of
// the load after a low-pass filter as long as the time the hull takes to pass one horizon.
#include <cstddef>
#include <string>
#include <vector>

#include "io/json.hpp"
#include "numerics/time_series.hpp"

namespace periship::run {

struct LoadSeries {
  std::vector<double> time, force_x, force;  // s, N (x component and magnitude), every step
};

// Filter width: the load is resolved in space no finer than the PD horizon delta, which a hull
// at speed U passes in delta / U; what is faster is the lattice, not the ice.
double load_filter_width(double horizon, double speed);

struct Exceedance {
  int sds = 0;         // level = mean + sds * std of the filtered load
  double level = 0.0;  // N
  std::size_t upcrossings = 0;
  double per_second = 0.0;  // upcrossings over the span of the filtered series, 1/s
};

struct LoadStatistics {
  double from = 0.0, to = 0.0;  // first and last sample taken, s
  std::size_t samples = 0;
  numerics::MeanInterval force_x, force;  // the x component (minus the resistance) and |F|
  double std_x = 0.0, std = 0.0;          // N
  double raw_peak = 0.0;                  // max |F|, N
  double filter_width = 0.0;              // s (an odd number of steps)
  std::size_t filter_steps = 1;
  double filtered_peak = 0.0, filtered_std = 0.0;  // of the filtered |F|, N
  std::vector<Exceedance> exceedances;             // mean + 1, 2, 3 std
};

// Statistics of the samples with from <= time <= to; filter_width in s (0: no filtering).
LoadStatistics load_statistics(const LoadSeries& s, double from, double to, double filter_width);
// filter: what the filter is, in words, for summary.json.
io::Json to_json(const LoadStatistics& s, const std::string& filter);

}  // namespace periship::run
