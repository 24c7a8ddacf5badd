// Coupled ship-ice runs through the command line (issue 5, test 5): a prescribed-speed ship
// through a small rubble field gives a force history with peaks, no NaN, and a ledger that
// closes; the exchange case moves the floe ahead of the bow.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <hdf5.h>

#include <cmath>

#include "cli_support.hpp"
#include "tolerance.hpp"

using namespace periship::test;

TEST(CoupledCase, AShipThroughASmallRubbleFieldLoadsItsHullAndTheLedgerCloses) {
  const auto out = fresh_dir("rubble_transit");
  const Outcome o = run_periship("run " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + out.string() +
                                 " --quiet --set solver.end_time=1.2");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  EXPECT_GT(s["points"].as<int>(), 1000);
  const double peak = s["ice_force_peak_N"]["total"].as<double>();
  EXPECT_GT(peak, 0.0);
  EXPECT_TRUE(std::isfinite(peak));
  EXPECT_GE(s["ice_load_events"].as<int>(), 1);
  EXPECT_GT(s["ice_force_mean_N"]["total"].as<double>(), 0.0);
  const YAML::Node l = s["ledger"];
  for (int d = 0; d < 3; ++d) {
    // The same half kicks on both sides: the contact impulses cancel exactly.
    EXPECT_EQ(l["ice_contact_impulse_N_s"][d].as<double>(), -l["ship_contact_impulse_N_s"][d].as<double>());
  }
  // Energy: E + fracture - E0 - (hull work + drag work) is the integration error; 5 % of the
  // work put in (1 % measured at 2 s; it halves with the step).
  EXPECT_LT(l["energy_residual_relative"].as<double>(), 0.05);
  EXPECT_GT(l["driven_hull_work_J"].as<double>(), 0.0);
  EXPECT_LT(l["drag_work_J"].as<double>(), 0.0);
  // Nothing in the history is NaN or infinite.
  const hid_t f = H5Fopen((out / "results.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* name : {"/history/ice_load/force_N", "/history/coupled/energy_residual_J", "/history/coupled/ice_kinetic_J"}) {
    const hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
    ASSERT_GE(ds, 0) << name;
    const hid_t space = H5Dget_space(ds);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    std::vector<double> v(n);
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(ds);
    EXPECT_GT(n, 10u) << name;
    for (const double x : v) ASSERT_TRUE(std::isfinite(x)) << name;
  }
  H5Fclose(f);
}

TEST(CoupledCase, TheBowPushesTheFloeAheadAtItsPrescribedSpeed) {
  const auto out = fresh_dir("bow_pushes_floe");
  const Outcome o = run_periship("run " + source_path("cases/coupling/bow_pushes_floe.yaml") + " --out " + out.string() + " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  EXPECT_TRUE(near_rel(s["ship"]["final_speed_m_per_s"].as<double>(), 1.0, 1e-9));  // followed whatever the ice does
  const YAML::Node l = s["ledger"];
  EXPECT_GT(l["momentum_kg_m_per_s"][0].as<double>(), 100.0);  // the floe moves ahead
  EXPECT_GT(s["ice_force_peak_N"]["x"].as<double>(), 0.0);
  EXPECT_LT(s["ice_force_mean_N"]["x"].as<double>(), 0.0);  // the ice resists the ship
  EXPECT_LT(l["energy_residual_relative"].as<double>(), 0.15);  // fracture events at dt (7 % measured)
}
