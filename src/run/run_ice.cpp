#include "run/run_ice.hpp"

#include "run/analysis.hpp"
#include "run/memory_report.hpp"
#include "coupling/ice_stages.hpp"
#include "peri/boundary.hpp"
#include "peri/ledger.hpp"
#include "peri/measures.hpp"
#include "peri/verlet.hpp"

namespace periship::run {
namespace {

// summary["rubble"], one object per rubble body (nothing when the case has none): concentration,
// mean area and the floe-area distribution, measured from the points, beside their targets.
void write_rubble_summary(io::Json& summary, const scene::Scene& sc, const Model& m) {
  if (m.rubble.empty()) return;
  io::Json fields = io::Json::array();
  for (const auto& r : m.rubble) {
    const auto& st = r.stats;
    std::size_t points = 0;
    for (const auto id : m.solid.points.body)
      points += id >= r.first_body && id < r.first_body + static_cast<std::int32_t>(st.floes);
    const io::Json distribution = {{"std_m2", st.std_area},
                                   {"min_m2", st.min_area},
                                   {"p10_m2", field::quantile(st.areas, 0.10)},
                                   {"p25_m2", field::quantile(st.areas, 0.25)},
                                   {"median_m2", field::quantile(st.areas, 0.50)},
                                   {"p75_m2", field::quantile(st.areas, 0.75)},
                                   {"p90_m2", field::quantile(st.areas, 0.90)},
                                   {"max_m2", st.max_area},
                                   {"areas_m2", st.areas}};
    fields.push_back({{"body", sc.bodies[r.scene_body].name},
                      {"first_body_id", r.first_body},
                      {"floes", st.floes},
                      {"points", points},
                      {"target_concentration", r.spec.concentration},
                      {"concentration", st.concentration},
                      {"target_mean_floe_area_m2", r.spec.mean_floe_area},
                      {"mean_floe_area_m2", st.mean_area},
                      {"floe_area_distribution", distribution},
                      {"min_gap_between_floes_m", st.min_gap},
                      {"contact_radius_m", r.spec.contact_radius},
                      {"shrink_factor", r.field.shrink_factor},
                      {"lower_face_z_m", r.spec.bottom}});
  }
  summary["rubble"] = fields;
}

class IceRun final : public SteppedRun {
 public:
  IceRun(const scene::Scene& sc, Model& m, io::ResultsFile& out)
      : sc_(sc), m_(m), out_(out), analysis_(sc, m), verlet_(m.solid, m.conditions) {
    // The force stages after the bond forces; those the scene does not call for are not added.
    if (m_.ice_contact) verlet_.add_force_stage(coupling::ice_contact_stage(m_.solid, *m_.ice_contact, ledger_));
    if (m_.water && m_.water->any()) verlet_.add_force_stage(coupling::water_stage(m_.solid, *m_.water, ledger_, nullptr));
    stages_ = verlet_.stages();
    // The work of the boundary conditions and the water drag, and the contacts' friction, over
    // every step (the trapezoid rule).
    stages_.add({"ledger",
                 [this](double dt) {
                   ledger_.add_boundary_step(dt, power_now(), constrained_kinetic());
                   const double dissipation = dissipation_power();
                   ledger_.book(ledger_.contact_dissipation, 0.5 * dt * (dissipation_before_ + dissipation));
                   dissipation_before_ = dissipation;
                 },
                 {"boundary_work", "contact_dissipation"},
                 "ledger",
                 [this](peri::StateOut& o) { ledger_.save(o); },
                 [this](const peri::StateIn& in) { ledger_.restore(in); }});
    // The run's own columns (as record() fills a row), then the stages' (peri::Stage::columns).
    std::vector<std::string> columns{"time_s"};
    for (const auto& bc : m_.conditions)
      if (bc.kind != peri::ConditionKind::BodyForce)
        for (const char* c : {".reaction_x_N", ".reaction_y_N", ".reaction_z_N"}) columns.push_back(bc.region + c);
    for (const auto& c : analysis_.columns()) columns.push_back(c);
    columns.insert(columns.end(), {"kinetic_J", "elastic_J", "broken_bond_fraction"});
    for (std::string& c : stages_.column_names()) columns.push_back(std::move(c));
    out_.define_history("loads", columns);
  }

  std::vector<std::string> history_tables() const override { return {"loads"}; }

  void start() override {
    verlet_.start(0.0);
    measure();
    ledger_.initial_energy = ledger_.total_energy();
    ledger_.initial_momentum = ledger_.ice_momentum;
    ledger_.start_boundary_work(power_now(), constrained_kinetic());
    dissipation_before_ = dissipation_power();
    record();
  }

  void save(peri::StateOut& out) const override {
    stages_.save(out);
    out.put("ice_run.energy_growth", last_growth_);
    out.put("ice_run.load_analysis", std::span<const double>(analysis_.state()));
  }

  void restore(const peri::StateIn& in) override {
    stages_.restore(in);
    dissipation_before_ = dissipation_power();  // the restored contact's, at the checkpoint's step
    last_growth_ = in.scalar("ice_run.energy_growth");
    analysis_.restore(in.doubles("ice_run.load_analysis"));
  }

  double time() const override { return verlet_.time(); }
  void step(double dt) override { stages_.run(dt, profile_); }

  EnergyCheck record() override {
    measure();
    const peri::Ledger& l = ledger_;
    std::vector<double> row{verlet_.time()};
    for (std::size_t c = 0; c < m_.conditions.size(); ++c)
      if (m_.conditions[c].kind != peri::ConditionKind::BodyForce)
        for (int d = 0; d < 3; ++d) row.push_back(verlet_.reactions()[c][d]);
    const LoadAnalysis::Measures now{verlet_.time(), l.ice_kinetic, l.elastic,
                                     peri::broken_bond_fraction(m_.solid.bonds, m_.solid.initial_bonds)};
    for (const double v : analysis_.sample(m_, verlet_.reactions(), now)) row.push_back(v);
    row.insert(row.end(), {l.ice_kinetic, l.elastic, now.broken_fraction});
    stages_.record(row);
    out_.append_history("loads", row);
    last_growth_ = l.residual();
    return {last_growth_, l.work_magnitude, l.initial_energy};
  }

  bool finished() const override { return analysis_.finished(sc_.solver.stop_after_drop); }
  void set_profile(peri::StageProfile* profile) override { profile_ = profile; }
  std::string stage_list() const override { return stages_.describe(); }
  double bond_updates(std::int64_t steps) const override {
    return static_cast<double>(m_.solid.bonds.size()) * static_cast<double>(steps);
  }

  void summarise(io::Json& summary, std::int64_t, double) override {
    ice_ledger_summary(summary, m_);
    summary["ledger"]["boundary_work_J"] = ledger_.boundary_work;
    if (m_.ice_contact) summary["ledger"]["contact_dissipation_J"] = ledger_.contact_dissipation;
    summary["ledger"]["energy_growth_J"] = last_growth_;
    analysis_.summarise(summary);
    write_rubble_summary(summary, sc_, m_);
  }

 private:
  void measure() {
    coupling::measure_ice(ledger_, m_.solid, m_.ice_contact ? &*m_.ice_contact : nullptr, m_.water ? &*m_.water : nullptr);
  }
  double constrained_kinetic() const {
    return peri::constrained_kinetic_energy(m_.solid.points, m_.conditions, m_.solid.material.density);
  }
  double power_now() const {
    return peri::boundary_power(m_.solid.points, m_.conditions, verlet_.reactions(), verlet_.time()) +
           (m_.water ? m_.water->last_drag_power() : 0.0);
  }
  double dissipation_power() const { return m_.ice_contact ? m_.ice_contact->dissipation_power() : 0.0; }

  const scene::Scene& sc_;
  Model& m_;
  io::ResultsFile& out_;
  LoadAnalysis analysis_;
  peri::VerletIntegrator verlet_;
  peri::Stages stages_;
  peri::Ledger ledger_;              // growth: E + fracture - E0 - the work put in (the run guard's balance)
  double last_growth_ = 0.0;         // at the last history row
  double dissipation_before_ = 0.0;  // the contacts' friction power at the end of the last step, W
  peri::StageProfile* profile_ = nullptr;
};

}  // namespace

void ice_ledger_summary(io::Json& s, const Model& m) {
  peri::Ledger l;
  coupling::measure_ice(l, m.solid, m.ice_contact ? &*m.ice_contact : nullptr, m.water ? &*m.water : nullptr);
  io::Json ledger = {{"kinetic_J", l.ice_kinetic}, {"elastic_J", l.elastic}};
  if (m.water) ledger["water_potential_J"] = l.water_potential;
  if (m.ice_contact) {
    ledger["contact_J"] = l.ice_contact;
    s["ice_contact_pairs"] = m.ice_contact->pairs_in_contact(m.solid.points);
    s["ice_contact_list_builds"] = m.ice_contact->rebuilds();
  }
  ledger["momentum_kg_m_per_s"] = l.ice_momentum;
  s["ledger"] = ledger;
  memory_summary(s, m);
}

std::unique_ptr<SteppedRun> ice_run(const scene::Scene& sc, Model& m, io::ResultsFile& out) {
  return std::make_unique<IceRun>(sc, m, out);
}

}  // namespace periship::run
