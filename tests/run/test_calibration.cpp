// The calibration cases (cases/calibration) run through the command line. Two kinds of check,
// kept apart: regression pins (pin: has this model's figure changed? tight, with the command
// that reproduces it) and comparisons with the paper or the analytic solution (against_paper,
// near_rel: does the figure agree with the published one? loose, citing the figure).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "run/model.hpp"
#include "run/run_case.hpp"
#include "cli_support.hpp"
#include "tolerance.hpp"

using namespace periship::test;

namespace {
double run_and_read(const std::string& name, const std::string& case_file, const std::string& sets, const std::string& key,
                    std::filesystem::path* dir_out = nullptr) {
  const auto dir = fresh_dir(name);
  const Outcome o = run_periship("run " + source_path(case_file) + " --out " + dir.string() + " --quiet " + sets);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  if (dir_out) *dir_out = dir;
  return summary_value(dir, key);
}

// A regression pin of this model's output: the figure as measured, to a fraction of a percent.
::testing::AssertionResult pin(double actual, double pinned, double rel) {
  ::testing::AssertionResult r = near_rel(actual, pinned, rel);
  if (!r) r << " (regression pin of this model's output: re-measure it if the change is meant)";
  return r;
}

// A comparison with the paper's published figure, to the band the calibration is accepted in.
::testing::AssertionResult against_paper(double actual, double published, double rel) {
  ::testing::AssertionResult r = near_rel(actual, published, rel);
  if (!r) r << " (comparison with the paper's figure)";
  return r;
}
}  // namespace

TEST(Calibration, CompressionStrengthPinnedAndWithin10PercentOfPaper) {
  // The indenter at 0.2 m/s instead of 0.02 (10x fewer steps); quasi-static all the same.
  // Reproduce the pinned figures (summary.json: strength_Pa, apparent_modulus_Pa):
  //   periship run cases/calibration/compression.yaml --out DIR
  //     --set conditions[1].velocity=[0,0,-0.2] --set conditions[1].ramp_time=0.5ms
  std::filesystem::path dir;
  const double strength = run_and_read("compression", "cases/calibration/compression.yaml",
                                       "--set conditions[1].velocity=[0,0,-0.2] --set conditions[1].ramp_time=0.5ms",
                                       "strength_Pa", &dir);
  const double modulus = summary_value(dir, "apparent_modulus_Pa");
  // Pins: measured 5.1373 MPa and 1.70902 GPa. Changing the step by 1e-7 moves them by 1.3e-7
  // and 3e-9 of themselves (smooth, not chaotic), so another build's round-off stays far below
  // 0.1 %, while a 1.3 % shorter step moves the strength by 0.07 % and the modulus by 1.3 %.
  EXPECT_TRUE(pin(strength, 5.1373e6, 0.001));
  EXPECT_TRUE(pin(modulus, 1.70902e9, 0.001));
  // Comparison with the paper (section 3, Figs 2-4: 5.6 MPa = E s0c, Wang et al. 2014's Bohai
  // ice): measured -8.3 % (-8.8 % at 0.02 m/s); within 10 %.
  EXPECT_TRUE(against_paper(strength, 5.6e6, 0.10));
  // Quasi-static: kinetic energy under 1 % of the strain energy at the peak (measured 0.19 %).
  EXPECT_LT(summary_value(dir, "kinetic_to_strain_energy_at_peak"), 0.01);
  // Secant modulus at the peak against E: measured 0.949 E; 8 % allows for the softening just
  // before the peak as the first bonds break (0.97 E at 0.02 m/s).
  EXPECT_TRUE(near_rel(modulus, 1.8e9, 0.08));
}

TEST(Calibration, TensionAdrPinnedAndWithin5PercentOfTheElasticBar) {
  // Reproduce: periship run cases/calibration/tension_adr.yaml --out DIR (max_rel_error).
  const double error = run_and_read("tension", "cases/calibration/tension_adr.yaml", "", "max_rel_error");
  // Pin: measured 0.031792; converging 100x further (solver.adr_tolerance=1e-9) moves it by
  // 1.6e-5 of itself; 1e-3.
  EXPECT_TRUE(pin(error, 0.031792, 1e-3));
  // Against u = F z / (E A) away from the ends: the 5 % the calibration is accepted in.
  EXPECT_LT(error, 0.05);
}

TEST(Calibration, BendingPinnedBreaksAtTheBottomAndDropsBrittly) {
  // The case itself at 0.02 m/s (about 2 minutes): a faster loader is not quasi-static here,
  // as the beam's first bending period (about 7 ms) is longer than the time to failure.
  // Reproduce the pinned strength (summary.json: strength_Pa):
  //   periship run cases/calibration/bending.yaml --out DIR
  std::filesystem::path dir;
  const double strength = run_and_read("bending", "cases/calibration/bending.yaml", "", "strength_Pa", &dir);
  // Pin: measured 1.23068 MPa; a time step 1e-7 longer moves it by 1.7e-7 of itself (the peak
  // comes before the fracture), so 0.1 % leaves room for any build's rounding.
  EXPECT_TRUE(pin(strength, 1.23068e6, 0.001));
  // Comparison with the paper (section 3, Figs 5-7: E s0t = 1.125 MPa, Ji et al. 2011):
  // measured +9.4 %, 0.6 % inside 10 %; 7 % of it is the lattice (the lowest point layer sits
  // half a spacing above the face, README "Bending"). The pin holds the figure to 0.1 %.
  EXPECT_TRUE(against_paper(strength, 1.125e6, 0.10));
  // The first broken bonds: their points' mean height measured 0.0087 of the depth (the lowest
  // point layer); 1/15, one spacing, holds them to the tension face (a crushing under the
  // loader would read near 1).
  EXPECT_LT(summary_value(dir, "first_damage_height_fraction"), 1.0 / 15.0);
  // ... and at mid-span under the loader (x = 350 mm): measured 348.0 mm; within a horizon
  // (15 mm), far from the supports at 52.5 and 652.5 mm.
  EXPECT_NEAR(summary_value(dir, "first_damage_x_m"), 0.35, 0.015);
  // Brittle: measured 0.967. The run stops at the first sample (every 20 steps) below 0.3 of
  // the peak, so a gradual softening would stop near a drop of 0.7; 0.9.
  EXPECT_GT(summary_value(dir, "load_drop_after_peak"), 0.9);
}

TEST(Calibration, CantileverAdrPinnedAndMatchesEulerBernoulliAwayFromTheEnds) {
  // The case itself (about 2 minutes: ADR needs ~28,000 iterations on a 140-point beam).
  // Away from the ends (one depth plus one horizon left out). Reproduce the pinned errors
  // (summary.json: max_rel_error, max_rel_error_timoshenko):
  //   periship run cases/calibration/cantilever_adr.yaml --out DIR
  std::filesystem::path dir;
  const double timoshenko = run_and_read("cantilever", "cases/calibration/cantilever_adr.yaml", "", "max_rel_error_timoshenko",
                                         &dir);
  const double euler_bernoulli = summary_value(dir, "max_rel_error");
  // Pins: measured 0.0055473 (Timoshenko) and 0.041934 (Euler-Bernoulli). Converging 10x
  // further (solver.adr_tolerance=1e-7, 6x the iterations) moves them by 6.7e-4 and 1.0e-4 of
  // themselves, more than another build stopping at the same residual can; 3e-3 and 1e-3.
  EXPECT_TRUE(pin(timoshenko, 0.0055473, 3e-3));
  EXPECT_TRUE(pin(euler_bernoulli, 0.041934, 1e-3));
  // Against Timoshenko (bending + shear): measured 0.55 %; under 1 % (README, "ADR cases").
  EXPECT_LT(timoshenko, 0.01);
  // Against Euler-Bernoulli, within the 5 % the calibration is accepted in: measured 4.19 %,
  // nearly all of it the shear deflection of a stocky beam (L/h = 9.3) that it leaves out.
  EXPECT_LT(euler_bernoulli, 0.05);
}
