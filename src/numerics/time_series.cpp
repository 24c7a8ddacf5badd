#include "numerics/time_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periship::numerics {
namespace {

double mean_of(const double* x, std::size_t n) {
  double s = 0.0;
  for (std::size_t k = 0; k < n; ++k) s += x[k];
  return n ? s / static_cast<double>(n) : 0.0;
}

double lag1_autocorrelation(const std::vector<double>& m) {
  const double mu = mean_of(m.data(), m.size());
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    den += (m[k] - mu) * (m[k] - mu);
    if (k) num += (m[k] - mu) * (m[k - 1] - mu);
  }
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace

double student_t_975(std::size_t dof) {
  static const double table[] = {0.0,   12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201, 2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                                 2.074, 2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof == 0) return std::numeric_limits<double>::infinity();
  if (dof <= 30) return table[dof];
  // Cornish-Fisher series about z = 1.959964 (Abramowitz and Stegun 26.7.5), 4e-4 at dof 31.
  const double z = 1.959964, n = static_cast<double>(dof);
  const double g1 = (z * z * z + z) / 4.0, g2 = (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / 96.0;
  return z + g1 / n + g2 / (n * n);
}

double mean(const std::vector<double>& x) { return mean_of(x.data(), x.size()); }

double standard_deviation(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double mu = mean_of(x.data(), x.size());
  double s = 0.0;
  for (const double v : x) s += (v - mu) * (v - mu);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

MeanInterval batch_means(const std::vector<double>& x, std::size_t batches, std::size_t min_batches, double max_lag1) {
  MeanInterval r;
  r.mean = mean_of(x.data(), x.size());
  batches = std::min(batches, x.size());
  if (batches < 2) return r;
  std::size_t size = x.size() / batches;
  std::vector<double> m;
  while (true) {
    m.assign(batches, 0.0);
    for (std::size_t b = 0; b < batches; ++b) m[b] = mean_of(x.data() + b * size, size);
    r.lag1 = lag1_autocorrelation(m);
    if (r.lag1 <= max_lag1 || batches / 2 < min_batches) break;
    batches /= 2;  // merge neighbours: batches twice as long
    size = x.size() / batches;
  }
  r.batches = batches;
  r.batch_size = size;
  r.reliable = r.lag1 <= max_lag1 && batches >= min_batches;
  r.half_width = student_t_975(batches - 1) * standard_deviation(m) / std::sqrt(static_cast<double>(batches));
  return r;
}

std::size_t centred_width(std::size_t width, std::size_t n) { return n == 0 ? 0 : std::min(width | 1, n % 2 == 1 ? n : n - 1); }

std::vector<double> moving_average(const std::vector<double>& x, std::size_t width) {
  const std::size_t n = x.size();
  if (n == 0) return {};
  width = centred_width(width, n);
  std::vector<double> prefix(n + 1, 0.0), out(n - width + 1);
  for (std::size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + x[k];
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = (prefix[k + width] - prefix[k]) / static_cast<double>(width);
  return out;
}

std::size_t upcrossings(const std::vector<double>& x, double level) {
  std::size_t n = 0;
  for (std::size_t k = 1; k < x.size(); ++k) n += x[k - 1] <= level && x[k] > level;
  return n;
}

}  // namespace periship::numerics
