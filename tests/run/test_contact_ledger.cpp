// The ledger books what contact friction and damping dissipate: with them on, the energy
// residual E + fracture - E0 - work in stays the integration error it is without them.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_support.hpp"

using namespace periship::test;

namespace {

// A block pressed onto a held base and pushed along it by a body force (400 N down, 400 N
// along, ramped over 20 ms), for 0.2 s: it slides and hops over the base's rows of points.
const char* kSlidingBlock = R"(name: sliding_block
material: {youngs_modulus: 1 GPa, density: 900 kg/m^3, critical_stretch_compression: 0.003, critical_stretch_tension: 0.003}
bodies:
  - {name: base, shape: box, min: [0 m, 0 m, 0 m], max: [1 m, 0.5 m, 0.2 m], spacing: 0.05 m}
  - {name: block, shape: box, min: [0.2 m, 0 m, 0.2 m], max: [0.5 m, 0.5 m, 0.3 m], spacing: 0.05 m}
regions:
  - {name: base, min: [0 m, 0 m, 0 m], max: [1 m, 0.5 m, 0.2 m]}
  - {name: block, min: [0.2 m, 0 m, 0.2 m], max: [0.5 m, 0.5 m, 0.3 m]}
conditions:
  - {region: base, kind: fixed}
  - {region: block, kind: body_force, force: [400 N, 0, -400 N], ramp_time: 0.02 s}
contact: {ice_friction: 0.3}
solver: {method: verlet, end_time: 0.2 s}
output: {history_every: 50}
)";

}  // namespace

// An ice run: the body force's work (boundary work) goes into the ice, less what friction takes.
TEST(ContactLedger, ABlockSlidingOnABaseLosesToFrictionWhatTheLedgerBooks) {
  const auto out = fresh_dir("sliding_block");
  const Outcome o = run_periship("run " + write_case("sliding_block", kSlidingBlock).string() + " --out " + out.string() +
                                 " --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const double work = summary_value(out, "ledger.boundary_work_J"), lost = summary_value(out, "ledger.contact_dissipation_J");
  const double gross = work - lost;
  // Measured -1.34 J of 122 J (1.1 %; -0.025 J of 131 J frictionless, and -1.07 J, -0.50 J at
  // safety factors 0.3, 0.15: the step's error on the regularised friction); 3 %.
  EXPECT_LT(std::abs(summary_value(out, "ledger.energy_growth_J")), 0.03 * gross);
  // Negative control: friction took 35 J of the 87 J put in, 29 % of the gross 122 J; unbooked,
  // it would be the residual, 10x the tolerance.
  EXPECT_LT(lost, -0.2 * gross);
}

// With friction on the hull and between floes and a damped hull contact, the ledger books
// their dissipation, and the energy residual stays the integration error of the frictionless
// run: E + fracture - E0 - (hull work + drag work + dissipation).
TEST(ContactLedger, InARubbleTransitTheLedgerBooksWhatFrictionAndDampingDissipate) {
  const auto out = fresh_dir("rubble_transit_friction");
  const Outcome o = run_periship("run " + source_path("cases/coupling/rubble_transit.yaml") + " --out " + out.string() +
                                 " --quiet --set solver.end_time=1.2 --set contact.hull_friction=0.05"
                                 " --set contact.ice_friction=0.1 --set contact.hull_damping_ratio=0.2");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  // Measured 0.50 % (0.51 % frictionless); 2 %, as for the frictionless transit (test_coupled_case.cpp).
  const double relative = summary_value(out, "ledger.energy_residual_relative");
  EXPECT_LT(relative, 0.02);
  // Negative control: the dissipation (-621 J measured) is 8.0 % of the residual's scale, so a
  // ledger without it would miss by 4x the tolerance's half or more.
  const double scale = std::abs(summary_value(out, "ledger.energy_residual_J")) / relative;
  EXPECT_LT(summary_value(out, "ledger.contact_dissipation_J"), -0.04 * scale);
}
