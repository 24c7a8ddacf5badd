#pragma once
// The stages every run with ice has beyond the bonds, with their own state: ice-ice contact
// (its pair list and the positions it was built at) and the water (its last drag power, the
// trapezoid rule's start); and the ice's terms of the ledger.
#include "forces/ice_contact.hpp"
#include "forces/water.hpp"
#include "peri/ledger.hpp"
#include "peri/solid.hpp"
#include "peri/stage.hpp"

namespace periship::coupling {

// The awake points only, while floes sleep. Its history column contact_J is the ledger's
// ice-ice contact energy at the row (`ledger` measured by measure_ice).
peri::Stage ice_contact_stage(peri::Solid& ice, forces::IceContact& contact, const peri::Ledger& ledger);
// net_force: where each evaluation's net water force on the awake points goes (null: nowhere);
// read there, since the sleeping floes' own pass overwrites the water's. Its history columns:
// the ledger's water_potential_J and, with net_force, water_force_x/y/z_N.
peri::Stage water_stage(peri::Solid& ice, const forces::WaterForces& water, const peri::Ledger& ledger, forces::Vec3* net_force);

// The ice's momentum and energies now, and the energy its broken bonds released; contact and
// water may be null (not in the case).
void measure_ice(peri::Ledger& l, const peri::Solid& ice, const forces::IceContact* contact, const forces::WaterForces* water);

}  // namespace periship::coupling
