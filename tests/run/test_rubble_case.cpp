// A rubble case through the command line: the realised field in summary.json and the resolved
// case, and clear errors for fields that cannot be built.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "cli_support.hpp"
#include "tolerance.hpp"

using namespace periship::test;
namespace fs = std::filesystem;

TEST(RubbleCase, TheSmallFieldMeetsItsTargetsAndReportsThem) {
  const auto out = fresh_dir("small_field");
  const Outcome o = run_periship("run " + source_path("cases/rubble/small_field.yaml") + " --out " + out.string() + " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const periship::io::Json s = summary_json(out);
  const periship::io::Json& r = s.at("rubble").at(0);
  // 0.6 x 320 m^2 / 8 m^2 = 24 floes: the generator draws again until the count is within 2 %
  // of that (rubble_field.cpp), which for 24 is 24 itself; measured 24.
  EXPECT_EQ(r.at("floes").get<int>(), 24);
  // measured +7.8e-4 (3,076 lattice columns for 3,072: the bisected shrink factor stops at a
  // jump of the count); 3e-3, 12 columns.
  EXPECT_NEAR(r.at("concentration").get<double>(), 0.6, 3e-3);
  // measured +0.13 %, the same 4 columns over 24 floes of 128; 1 %.
  EXPECT_TRUE(near_rel(r.at("mean_floe_area_m2").get<double>(), 8.0, 0.01));
  EXPECT_GE(r.at("floe_area_distribution").at("min_m2").get<double>(), 2.0);  // min_floe_area, a hard limit: measured 5.06
  EXPECT_EQ(r.at("points").get<std::size_t>(), s.at("points").get<std::size_t>());
  // Floes start apart: measured 0.71 m against the 0.225 m contact radius.
  EXPECT_GT(r.at("min_gap_between_floes_m").get<double>(), r.at("contact_radius_m").get<double>());
  // Floating at the equilibrium draft from the start: the heave momentum stays small against
  // the floes' weight times the run time (a released field would gain ~ M g t). Measured 5e-8
  // of M g t; a draft wrong by d gains rho_w g A d t, 2.3e-3 of M g t per mm, so 1e-5 still
  // catches a draft 5 um off.
  const double mass = 900.0 * 0.6 * 320.0 * 0.5, t = s.at("sim_time_s").get<double>();
  EXPECT_LT(std::abs(s.at("ledger").at("momentum_kg_m_per_s").at(2).get<double>()), 1e-5 * mass * 9.81 * t);

  const YAML::Node resolved = YAML::LoadFile((out / "case.resolved.yaml").string());
  const YAML::Node derived = resolved["bodies"][0]["derived"];
  EXPECT_EQ(derived["realised_concentration"].as<double>(), r.at("concentration").get<double>());
  EXPECT_EQ(derived["floes"].as<int>(), r.at("floes").get<int>());
  EXPECT_TRUE(near_rel(derived["lower_face_z"].as<double>(), -0.5 * 900.0 / 1025.0, 1e-12));  // measured exact: one division
  // The resolved case is a valid case that builds the same field.
  const Outcome again = run_periship("check " + (out / "case.resolved.yaml").string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
}

TEST(RubbleCase, AnUnreachableConcentrationNamesTheKeyAndLine) {
  const auto out = fresh_dir("rubble_unreachable");
  const Outcome o = run_periship("run " + source_path("cases/rubble/small_field.yaml") + " --out " + out.string() +
                                 " --set bodies[0].concentration=1 --set bodies[0].contact_radius=0.3");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("key 'bodies[0].concentration'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("cannot be reached"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written for bad input";
}

TEST(RubbleCase, AThicknessThatIsNotWholeLayersIsRejectedAtItsLine) {
  const auto file = source_path("cases/rubble/small_field.yaml");
  const Outcome o = run_periship("check " + file + " --set bodies[0].thickness=0.6");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("key 'bodies[0].thickness'"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("whole number of spacings"), std::string::npos) << o.output;
}
