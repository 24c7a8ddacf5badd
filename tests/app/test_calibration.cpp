// Small versions of the calibration cases, checked against the paper's figures and the
// analytic solutions with the tolerances.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/model.hpp"
#include "app/run_case.hpp"
#include "cli_support.hpp"
#include "tolerance.hpp"

using namespace periship::test;

namespace {
double run_and_read(const std::string& name, const std::string& case_file, const std::string& sets,
                    const std::string& key, std::filesystem::path* dir_out = nullptr) {
  const auto dir = fresh_dir(name);
  const Outcome o = run_periship("run " + source_path(case_file) + " --out " + dir.string() + " --quiet " + sets);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  if (dir_out) *dir_out = dir;
  return summary_value(dir, key);
}
}  // namespace

TEST(Calibration, CompressionStrengthWithin10PercentOfPaper) {
  // The indenter at 0.2 m/s instead of 0.02 (10x fewer steps); quasi-static all the same:
  // kinetic energy under 1 % of the strain energy at the peak (measured 0.3 %).
  std::filesystem::path dir;
  const double strength = run_and_read("compression", "cases/calibration/compression.yaml",
                                       "--set conditions[1].velocity=[0,0,-0.2] --set conditions[1].ramp_time=0.5ms",
                                       "strength_Pa", &dir);
  EXPECT_TRUE(near_rel(strength, 5.6e6, 0.10));
  EXPECT_LT(summary_value(dir, "kinetic_to_strain_energy_at_peak"), 0.01);
  // Secant modulus at the peak: the corrected PD solid is E stiff; 8 % allows for the softening
  // just before the peak as the first bonds break (measured 0.95 E at 0.2 m/s, 0.97 E at 0.02).
  EXPECT_TRUE(near_rel(summary_value(dir, "apparent_modulus_Pa"), 1.8e9, 0.08));
}

TEST(Calibration, TensionAdrMatchesElasticBar) {
  EXPECT_LT(run_and_read("tension", "cases/calibration/tension_adr.yaml", "", "max_rel_error"), 0.05);
}

TEST(Calibration, BendingBreaksAtTheBottomAndDropsBrittly) {
  // The case itself at 0.02 m/s (about 2 minutes): a faster loader is not quasi-static here,
  // as the beam's first bending period (about 7 ms) is longer than the time to failure.
  // Checks: the first broken bonds lie in the bottom (tension) sixth of the depth, the load
  // falls by more than half after the peak, and the strength (eq 11) lies within the issue's
  // 10 % of E s0t = 1.125 MPa. Measured +9.4 % with single-line supports (README, "Bending":
  // 7 % of it is the lowest point layer sitting half a spacing above the face); the former
  // two-line supports clamped the beam a little and gave +13.6 %.
  std::filesystem::path dir;
  const double strength = run_and_read("bending", "cases/calibration/bending.yaml", "", "strength_Pa", &dir);
  EXPECT_TRUE(near_rel(strength, 1.125e6, 0.10));
  EXPECT_LT(summary_value(dir, "first_damage_height_fraction"), 1.0 / 6.0);
  EXPECT_GT(summary_value(dir, "load_drop_after_peak"), 0.5);
}

TEST(Calibration, CantileverAdrMatchesEulerBernoulliAwayFromTheEnds) {
  // The case itself (about 2 minutes: ADR needs ~28,000 iterations on a 140-point beam).
  // Away from the ends (one depth plus one horizon left out), against Euler-Bernoulli, which
  // the issue names: under its 5 % (measured 4.19 %, nearly all of it the shear deflection of
  // a stocky beam, L/h = 9.3). Against Timoshenko (bending + shear): measured 0.55 %, 1 % pins
  // it (README, "ADR cases").
  std::filesystem::path dir;
  const double timoshenko = run_and_read("cantilever", "cases/calibration/cantilever_adr.yaml", "",
                                         "max_rel_error_timoshenko", &dir);
  EXPECT_LT(timoshenko, 0.01);
  EXPECT_LT(summary_value(dir, "max_rel_error"), 0.05);
}
