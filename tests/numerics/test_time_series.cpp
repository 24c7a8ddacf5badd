// The load statistics of numerics/time_series.hpp on synthetic signals with a known answer:
// white and correlated noise (coverage of the interval), a spike train (filter and crossings).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "numerics/time_series.hpp"

using namespace periship::numerics;

namespace {

// AR(1): x_k = mu + rho (x_{k-1} - mu) + e_k, stationary start; its mean's variance is
// sigma^2 / n * (1 + rho) / (1 - rho) for n >> 1 / (1 - rho).
std::vector<double> ar1(std::mt19937_64& rng, std::size_t n, double mu, double rho, double sigma) {
  std::normal_distribution<double> e(0.0, sigma * std::sqrt(1.0 - rho * rho));  // unit-variance process times sigma
  std::vector<double> x(n);
  double v = std::normal_distribution<double>(0.0, sigma)(rng);
  for (auto& xi : x) {
    v = rho * v + e(rng);
    xi = mu + v;
  }
  return x;
}

// Share of `reps` signals whose interval (from `interval`) holds the true mean mu.
template <class Interval>
double coverage(double rho, int reps, std::size_t n, Interval interval) {
  std::mt19937_64 rng(12345);
  int hits = 0;
  for (int r = 0; r < reps; ++r) {
    const std::vector<double> x = ar1(rng, n, 3.0, rho, 2.0);
    const auto [mean, half] = interval(x);
    hits += std::abs(mean - 3.0) <= half;
  }
  return static_cast<double>(hits) / reps;
}

}  // namespace

TEST(StudentT, MatchesTheTableAndTendsToTheNormal) {
  EXPECT_DOUBLE_EQ(student_t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t_975(10), 2.228);
  // dof 40 and 120 from the standard table (2.021, 1.980): the series holds 1e-3
  EXPECT_NEAR(student_t_975(40), 2.021, 1e-3);
  EXPECT_NEAR(student_t_975(120), 1.980, 1e-3);
  EXPECT_NEAR(student_t_975(100000), 1.95996, 1e-4);
}

TEST(BatchMeans, WhiteNoiseIntervalCoversTheMean95PercentOfTheTime) {
  // 400 signals: the coverage's binomial sd is 1.1 %; 0.92-0.98 is about 3 sd either side
  // (measured 0.9575).
  const double c = coverage(0.0, 400, 4096, [](const std::vector<double>& x) {
    const MeanInterval m = batch_means(x);
    return std::pair{m.mean, m.half_width};
  });
  EXPECT_GE(c, 0.92);
  EXPECT_LE(c, 0.98);
}

TEST(BatchMeans, CorrelatedNoiseIntervalStillCoversWhereTheNaiveOneFails) {
  // rho = 0.99: correlation time ~200 samples, the mean's sd 14x the naive sigma / sqrt(n).
  const std::size_t n = 1 << 16;
  const double c = coverage(0.99, 200, n, [](const std::vector<double>& x) {
    const MeanInterval m = batch_means(x);
    return std::pair{m.mean, m.half_width};
  });
  // 200 signals: binomial sd 1.5 %; batches of 2048 samples are 10 correlation times long, so
  // the interval is nearly exact; 0.90 allows 3 sd and the residual batch correlation
  // (measured 0.930).
  EXPECT_GE(c, 0.90);
  EXPECT_LE(c, 0.99);
  // Negative control: the interval that ignores the correlation covers the mean rarely.
  const double naive = coverage(0.99, 200, n, [](const std::vector<double>& x) {
    const double sd = standard_deviation(x);
    double mu = 0.0;
    for (double v : x) mu += v;
    mu /= static_cast<double>(x.size());
    return std::pair{mu, 1.96 * sd / std::sqrt(static_cast<double>(x.size()))};
  });
  EXPECT_LT(naive, 0.4);  // expected 2 Phi(1.96 / 14) - 1 = 0.11, measured 0.135
}

TEST(BatchMeans, MergesBatchesWhileTheirMeansAreCorrelatedAndFlagsAShortRun) {
  std::mt19937_64 rng(7);
  // Correlation time 1000 samples in 32768: 32 batches of 1024 are correlated at lag 1
  // (rho^1024 = 0.36 for the process, about that for the batch means): merged to fewer
  // (measured: 16 batches, lag-1 correlation 0.08).
  const std::vector<double> slow = ar1(rng, 1 << 15, 0.0, 0.999, 1.0);
  const MeanInterval m = batch_means(slow);
  EXPECT_LT(m.batches, 32u);
  EXPECT_EQ(m.batch_size * m.batches, slow.size() / m.batches * m.batches);
  // White noise keeps its 32 batches and is reliable.
  const std::vector<double> white = ar1(rng, 1 << 15, 0.0, 0.0, 1.0);
  const MeanInterval w = batch_means(white);
  EXPECT_EQ(w.batches, 32u);
  EXPECT_TRUE(w.reliable);
  // A signal far shorter than its correlation time cannot be made reliable.
  const std::vector<double> tiny = ar1(rng, 4000, 0.0, 0.9999, 1.0);
  EXPECT_FALSE(batch_means(tiny).reliable);
}

TEST(MovingAverage, KeepsConstantsAndRampsAndRemovesASineOfItsPeriod) {
  const std::size_t n = 1000, w = 25;
  std::vector<double> c(n, 4.5), ramp(n), sine(n);
  for (std::size_t k = 0; k < n; ++k) {
    ramp[k] = 0.3 * k - 7.0;
    sine[k] = std::sin(2.0 * std::numbers::pi * k / w);
  }
  const auto fc = moving_average(c, w), fr = moving_average(ramp, w), fs = moving_average(sine, w);
  ASSERT_EQ(fc.size(), n - w + 1) << "one value per whole window";
  for (std::size_t k = 0; k < fc.size(); ++k) {
    EXPECT_NEAR(fc[k], 4.5, 1e-12);
    EXPECT_NEAR(fr[k], ramp[k + w / 2], 1e-9);  // centred: a linear signal is kept
    EXPECT_NEAR(fs[k], 0.0, 1e-12);             // a full period sums to zero
  }
}

TEST(MovingAverage, AWindowIsNeverShorterThanItsWidth) {
  // A spike in the last sample is averaged over a whole window like any other, not passed on
  // raw by a window shortened at the end; a width beyond the series is cut to it (its mean).
  const std::size_t n = 1000, w = 51;
  std::vector<double> x(n, 1.0e3);
  x.back() = 1.0e5;
  const auto f = moving_average(x, w);
  EXPECT_NEAR(*std::max_element(f.begin(), f.end()), 1.0e3 + (1.0e5 - 1.0e3) / w, 1e-9);
  EXPECT_EQ(moving_average(x, 50).size(), n - w + 1) << "an even width is made odd by one more";
  const auto whole = moving_average(x, 5000);
  ASSERT_EQ(whole.size(), 2u) << "999 samples per window, the longest odd window in 1000";
  EXPECT_NEAR(whole[1], mean(std::vector<double>(x.begin() + 1, x.end())), 1e-9);
  EXPECT_TRUE(moving_average({}, w).empty());
}

TEST(MovingAverage, SpikeTrainPeakAndCrossingsAreKnown) {
  // Spikes of 1e5 N, one sample wide, every 400 samples, on a 1e3 N floor: the raw peak is the
  // spike, the filtered one the spike spread over the window, and each spike is one crossing.
  const std::size_t n = 40000, period = 400, w = 51;
  std::vector<double> x(n, 1.0e3);
  for (std::size_t k = 200; k < n; k += period) x[k] = 1.0e5;
  const auto f = moving_average(x, w);
  const double filtered_peak = *std::max_element(f.begin(), f.end());
  EXPECT_NEAR(filtered_peak, 1.0e3 + (1.0e5 - 1.0e3) / w, 1e-9);
  EXPECT_EQ(upcrossings(x, 5.0e4), n / period);
  EXPECT_EQ(upcrossings(f, 1.0e3 + 0.5 * (1.0e5 - 1.0e3) / w), n / period);
  EXPECT_EQ(upcrossings(f, filtered_peak), 0u);  // nothing above its maximum
  EXPECT_NEAR(standard_deviation(std::vector<double>(10, 2.0)), 0.0, 1e-15);
}
