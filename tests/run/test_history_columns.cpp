// A run's history table is its own columns followed by those of the stages in its step
// (peri::Stage::columns): a stage the case does not call for adds none, and a stage's columns
// carry the same figures the run's ledger sums up in summary.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_support.hpp"
#include "h5_compare.hpp"
#include "impulse_balance.hpp"

using namespace periship::test;

namespace {
// Runs a case for its first steps into a fresh folder `name` and returns the folder.
std::filesystem::path run_briefly(const std::string& name, const std::string& case_file, const std::string& sets) {
  const auto dir = fresh_dir(name);
  const Outcome o = run_periship("run " + source_path(case_file) + " --out " + dir.string() + " --quiet" + sets);
  EXPECT_EQ(o.exit_code, 0) << o.output;
  return dir;
}
H5Contents results(const std::filesystem::path& dir) { return read_all_datasets((dir / "results.h5").string()); }
H5Contents coupled_run(const std::string& name, const std::string& sets) {
  return results(run_briefly(name, "cases/coupling/rubble_transit.yaml", " --set solver.end_time=0.02s" + sets));
}
bool has(const H5Contents& h, const std::string& table, const std::string& column) {
  return h.count("history/" + table + "/" + column) > 0;
}
const char* const kWaterColumns[] = {"water_potential_J", "water_force_x_N", "water_force_y_N", "water_force_z_N"};
}  // namespace

TEST(HistoryColumns, ACoupledRunRecordsTheColumnsOfTheStagesItHas) {
  const auto dir = run_briefly("columns_coupled", "cases/coupling/rubble_transit.yaml", " --set solver.end_time=0.02s");
  ASSERT_FALSE(HasFailure());
  const H5Contents h = results(dir);
  for (const char* c : {"contact_J", "hull_contact_J", "time_s", "ice_momentum_x_kg_m_per_s"})
    EXPECT_TRUE(has(h, "coupled", c)) << c;
  for (const char* c : kWaterColumns) EXPECT_TRUE(has(h, "coupled", c)) << c;
  EXPECT_FALSE(has(h, "coupled", "awake_fraction")) << "no sleeping floes, no awake fraction";
  // Every column as long as the time column.
  const std::size_t rows = history_column(h, "coupled", "time_s").size();
  ASSERT_GT(rows, 1u);
  for (const auto& [name, values] : h)
    if (name.rfind("history/coupled/", 0) == 0) {
      EXPECT_EQ(values.size(), rows) << name;
    }
  // The last row is the run's end, where summary.json's ledger measures the same state: the
  // ice-ice and hull contact energies of the two stages add up to its contact energy (a + b
  // the same way, so exactly), and the water stage's potential is its water potential.
  const double ice_ice = history_column(h, "coupled", "contact_J").back();
  const double hull = history_column(h, "coupled", "hull_contact_J").back();
  EXPECT_EQ(ice_ice + hull, summary_value(dir, "ledger.contact_J"));
  EXPECT_EQ(history_column(h, "coupled", "water_potential_J").back(), summary_value(dir, "ledger.water_potential_J"));
  EXPECT_NE(history_column(h, "coupled", "water_potential_J").back(), 0.0) << "floes afloat have potential energy";
}

TEST(HistoryColumns, AStageTheCaseSwitchesOffAddsNoColumns) {
  const H5Contents no_contact = coupled_run("columns_no_ice_ice", " --set contact.ice_ice=false");
  EXPECT_FALSE(has(no_contact, "coupled", "contact_J"));
  EXPECT_TRUE(has(no_contact, "coupled", "hull_contact_J"));

  const H5Contents dry = coupled_run("columns_no_water",
                                     " --set water.gravity=false --set water.buoyancy=false --set water.drag=false");
  for (const char* c : kWaterColumns) EXPECT_FALSE(has(dry, "coupled", c)) << c;
  EXPECT_TRUE(has(dry, "coupled", "contact_J"));

  const H5Contents sleepy = coupled_run("columns_sleeping", " --set sleeping.enabled=true");
  ASSERT_TRUE(has(sleepy, "coupled", "awake_fraction"));
  EXPECT_EQ(history_column(sleepy, "coupled", "awake_fraction").front(), 1.0) << "every point awake at the start";
}

TEST(HistoryColumns, AnIceRunWithoutContactOrWaterHasNeitherColumn) {
  const H5Contents h = results(run_briefly("columns_ice", "cases/calibration/compression.yaml", " --set solver.end_time=0.2ms"));
  ASSERT_FALSE(HasFailure());
  EXPECT_TRUE(has(h, "loads", "elastic_J"));
  EXPECT_TRUE(has(h, "loads", "broken_bond_fraction"));
  EXPECT_FALSE(has(h, "loads", "contact_J"));
  EXPECT_FALSE(has(h, "loads", "water_potential_J"));
}

TEST(HistoryColumns, AnIceRunInWaterRecordsTheWaterAndContactStagesColumns) {
  const H5Contents h = results(run_briefly("columns_rubble", "cases/rubble/small_field.yaml", " --set solver.end_time=0.01s"));
  ASSERT_FALSE(HasFailure());
  EXPECT_TRUE(has(h, "loads", "contact_J"));
  EXPECT_TRUE(has(h, "loads", "water_potential_J"));
  EXPECT_FALSE(has(h, "loads", "water_force_x_N")) << "the ice-alone run keeps no water force";
  EXPECT_EQ(history_column(h, "loads", "contact_J").size(), history_column(h, "loads", "time_s").size());
}
