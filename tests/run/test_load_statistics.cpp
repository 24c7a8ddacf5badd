// summary.json's ice-load statistics (run/load_statistics.hpp) on a synthetic load history with
// a known answer: the window, the filter's width and peak, the crossings and a known mean.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include "run/load_statistics.hpp"
#include "cli_support.hpp"
#include "tolerance.hpp"

using namespace periship;

namespace {

// Every 1e-3 s for 10 s: a -2 kN x load with white noise of 300 N; |F| = 2 kN with one spike of
// 50 kN, one step long, every second at t = k + 0.5 s.
run::LoadSeries history() {
  run::LoadSeries s;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 300.0);
  for (int k = 0; k <= 10000; ++k) {
    s.time.push_back(1e-3 * k);
    s.force_x.push_back(-2000.0 + noise(rng));
    s.force.push_back(k % 1000 == 500 ? 5.0e4 : 2000.0);
  }
  return s;
}

}  // namespace

TEST(LoadStatistics, FilterWidthIsTheTimeToPassOneHorizon) {
  EXPECT_DOUBLE_EQ(run::load_filter_width(0.75, 3.6), 0.75 / 3.6);
  EXPECT_EQ(run::load_filter_width(0.75, 0.0), 0.0);  // no speed: no filter
}

TEST(LoadStatistics, WindowMeanIntervalPeaksAndExceedancesAreTheSignals) {
  // Window [2, 6] s: 4001 samples and four spikes (2.5, 3.5, 4.5, 5.5 s).
  const run::LoadStatistics s = run::load_statistics(history(), 2.0, 6.0, 0.021);
  EXPECT_EQ(s.samples, 4001u);
  EXPECT_DOUBLE_EQ(s.from, 2.0);
  EXPECT_DOUBLE_EQ(s.to, 6.0);
  // White noise of 300 N over 4001 samples: the mean's sd is 4.7 N, within 20 N (4 sd); the
  // interval's half-width about 2.04 x 4.7 = 9.7 N (t(31) over 32 batches); 6-13 N allows the
  // scatter of a 32-batch sd (12 % each way at 95 %).
  EXPECT_NEAR(s.force_x.mean, -2000.0, 20.0);
  EXPECT_GT(s.force_x.half_width, 6.0);
  EXPECT_LT(s.force_x.half_width, 13.0);
  EXPECT_TRUE(s.force_x.reliable);
  EXPECT_NEAR(s.std_x, 300.0, 15.0);  // 4 sd of the sd's estimate (300 / sqrt(2 x 4000) = 3.4 N)
  EXPECT_DOUBLE_EQ(s.raw_peak, 5.0e4);
  // 0.021 s at 1 ms is 21 steps, and the spike spreads over them: 2 kN + 48 kN / 21.
  EXPECT_EQ(s.filter_steps, 21u);
  EXPECT_NEAR(s.filter_width, 0.021, 1e-12);
  EXPECT_NEAR(s.filtered_peak, 2000.0 + 48000.0 / 21.0, 1e-6);
  // Each spike's plateau rises above mean + 1, 2 and 3 std once (the plateau is 2.3 kN above a
  // floor the 84 plateau samples move by 48 N; the std is 0.33 kN): four crossings at each level.
  ASSERT_EQ(s.exceedances.size(), 3u);
  for (const run::Exceedance& e : s.exceedances) {
    EXPECT_EQ(e.upcrossings, 4u) << e.sds;
    // Four in the 3.98 s the filtered series spans (4001 - 21 intervals of 1 ms), not the 4 s window.
    EXPECT_NEAR(e.per_second, 4.0 / 3.98, 1e-9) << e.sds;
  }
  // Without the filter the raw spike is the filtered peak.
  EXPECT_DOUBLE_EQ(run::load_statistics(history(), 2.0, 6.0, 0.0).filtered_peak, 5.0e4);
  // The whole run: ten spikes.
  EXPECT_EQ(run::load_statistics(history(), 0.0, 10.0, 0.021).exceedances[0].upcrossings, 10u);
}

// A run's summary.json carries the statistics, taken from its own /history/ice_load: the mean and
// the peak agree with the figures the run sums step by step, the window after the ramp starts
// at the ramp's end, and the filter spans one horizon at the ship's mean speed.
TEST(LoadStatistics, ARunsSummaryCarriesThemFromItsOwnHistory) {
  using namespace periship::test;
  const auto out = fresh_dir("load_statistics");
  const Outcome o = run_periship("run " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + out.string() +
                                 " --quiet --set solver.end_time=1.2");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string w("ice_load_statistics.whole_run."), a("ice_load_statistics.after_ramp.");
  // The same doubles summed in the same order, apart: equal to the last digit of the summary.
  EXPECT_TRUE(near_rel(summary_value(out, w + "force_x.mean_N"), summary_value(out, "ice_force_mean_N.x"), 1e-12));
  EXPECT_TRUE(near_rel(summary_value(out, w + "force.mean_N"), summary_value(out, "ice_force_mean_N.total"), 1e-12));
  EXPECT_EQ(summary_value(out, w + "raw_peak_N"), summary_value(out, "ice_force_peak_N.total"));
  EXPECT_GT(summary_value(out, w + "force_x.ci95_half_width_N"), 0.0);
  EXPECT_LE(summary_value(out, w + "filtered.peak_N"), summary_value(out, w + "raw_peak_N"));
  // The case ramps 1.5 m/s over 0.3 s: the ship covers 1.5 (t - 0.15) m by t (the ramp's
  // closed form); 1e-9 allows the rounding of the ship's travel.
  const double speed = summary_value(out, "ice_load_statistics.mean_ship_speed_m_per_s");
  const double t_end = summary_value(out, "sim_time_s");
  EXPECT_TRUE(near_rel(speed, 1.5 * (t_end - 0.15) / t_end, 1e-9));
  // The filter: horizon 3.015 x 0.25 m over the case's speed, 1.5 m/s, to within 1.5 steps (the
  // width is rounded to steps, then made odd); the hull panels' filter spans the same within one block.
  const double dt = summary_value(out, "time_step_s");
  EXPECT_EQ(summary_value(out, "ice_load_statistics.filter_speed_m_per_s"), 1.5);
  EXPECT_NEAR(summary_value(out, w + "filtered.width_s"), 3.015 * 0.25 / 1.5, 1.51 * dt);
  const double panel_width = summary_value(out, "hull_pressure_area.filter_width_s");
  EXPECT_NEAR(panel_width, 3.015 * 0.25 / 1.5, 3.015 * 0.25 / 1.5 / 8 + dt);
  EXPECT_LE(summary_value(out, "hull_pressure_area.filtered_peak_force_N"),
            summary_value(out, "hull_pressure_area.peak_force_N"));
  EXPECT_GE(summary_value(out, a + "from_s"), 0.3);
  EXPECT_LT(summary_value(out, a + "from_s"), 0.3 + 1.01 * dt);
  EXPECT_LT(summary_value(out, a + "samples"), summary_value(out, w + "samples"));
}

// output.load_filter fixes the width for both filters, whatever the spacing and speed: to within
// 1.5 steps for the load (rounded to a step count, then made odd, at most the samples), within
// one block (an eighth) for the panels.
TEST(LoadStatistics, AGivenFilterWidthOverridesTheHorizonsTime) {
  using namespace periship::test;
  const auto out = fresh_dir("load_filter");
  const Outcome o = run_periship("run " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + out.string() +
                                 " --quiet --set solver.end_time=0.6 --set output.load_filter=0.5s");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double dt = summary_value(out, "time_step_s");
  EXPECT_NEAR(summary_value(out, "ice_load_statistics.whole_run.filtered.width_s"), 0.5, 1.51 * dt);
  // After the 0.3 s ramp 0.3 s are left, shorter than the width: the window is cut to the
  // samples. The bow meets the ice at 0.43 s, so there is a load to average.
  ASSERT_GT(summary_value(out, "ice_load_statistics.after_ramp.force.mean_N"), 0.0);
  const std::string a = "ice_load_statistics.after_ramp.";
  EXPECT_NEAR(summary_value(out, a + "filtered.width_s"), summary_value(out, a + "to_s") - summary_value(out, a + "from_s"),
              1.51 * dt);
  // One window (of all the samples, or all but one when their count is even): the mean, to
  // within one sample's share of the largest load.
  EXPECT_NEAR(summary_value(out, a + "filtered.peak_N"), summary_value(out, a + "force.mean_N"),
              summary_value(out, a + "raw_peak_N") / summary_value(out, a + "samples"))
      << "one window: the mean";
  EXPECT_NEAR(summary_value(out, "hull_pressure_area.filter_width_s"), 0.5, 0.5 / 8 + dt);
  EXPECT_NE(summary_text(out).find("over output.load_filter"), std::string::npos);
  // The resolved case keeps it (the run's identity on --resume), in SI units to 17 digits.
  std::ifstream resolved(out / "case.resolved.yaml");
  const std::string text((std::istreambuf_iterator<char>(resolved)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("load_filter: 0.5"), std::string::npos) << text;
}
