#pragma once
// Statistics of a uniformly sampled signal (the ice load): the mean with a confidence interval
// that allows for correlation in time, a low-pass filter, and threshold up-crossings.
#include <cstddef>
#include <vector>

namespace periship::numerics {

// The mean of x and the half-width of its 95 % confidence interval by non-overlapping batch
// means (Schmeiser 1982, Oper. Res. 30:556, 10-30 batches): x is cut into `batches` equal
// batches, and the interval is t(0.975, b-1) s_b / sqrt(b) of the b batch means. While the
// batch means stay correlated at lag 1 (above `max_lag1`), neighbouring batches are merged
// (Law and Carson 1979, Oper. Res. 27:1011), down to `min_batches`; if they still are,
// `reliable` is false and the run is too short for its correlation time.
struct MeanInterval {
  double mean = 0.0;
  double half_width = 0.0;     // 95 % interval: mean +- half_width
  std::size_t batches = 0;     // batches the interval was taken over
  std::size_t batch_size = 0;  // samples per batch (the last partial batch is left out)
  double lag1 = 0.0;           // lag-1 autocorrelation of the batch means
  bool reliable = false;       // lag1 <= max_lag1 with at least min_batches batches
};
MeanInterval batch_means(const std::vector<double>& x, std::size_t batches = 32, std::size_t min_batches = 8,
                         double max_lag1 = 0.2);

// Student's t quantile t(0.975, dof) for dof >= 1 (table to 30, then the normal limit's series).
double student_t_975(std::size_t dof);

// The mean, summed in order; 0 for no samples.
double mean(const std::vector<double>& x);

// Sample standard deviation (n - 1 in the denominator); 0 for fewer than two samples.
double standard_deviation(const std::vector<double>& x);

// Centred moving average over `width` samples (odd; an even width is made odd by one more), at
// every sample whose whole window lies in the series: element k is centred on sample
// k + width / 2. A window shortened at the ends would let an end's few raw samples pass as a
// filtered value. A width longer than the series is cut to it (one value: the mean). Its
// response to a sine of period equal to the window is zero: it removes what changes faster.
std::vector<double> moving_average(const std::vector<double>& x, std::size_t width);
// The window moving_average uses for `width` over n samples: odd, at most n.
std::size_t centred_width(std::size_t width, std::size_t n);

// Up-crossings of `level`: samples k with x[k-1] <= level < x[k].
std::size_t upcrossings(const std::vector<double>& x, double level);

}  // namespace periship::numerics
