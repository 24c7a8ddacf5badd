#pragma once
// Derived per-point and whole-body measures: damage (eq 9), energies, momentum.
#include <array>
#include <vector>

#include "peri/bonds.hpp"
#include "peri/particles.hpp"
#include "peri/pmb_law.hpp"

namespace periship::peri {

// phi_i = 1 - (intact neighbour volume) / (all neighbour volume), eq 9. The volume of a bond
// is V_j beta, recomputed from the reference geometry because the stiffness of a broken bond
// is 0.
std::vector<double> damage(const Particles& p, const Bonds& b, const FamilyOptions& f);

// Elastic energy of the bonds, J: sum_i V_i * 1/2 * sum_j w_ij.
double elastic_energy(const Particles& p, const Bonds& b, const PmbLaw& law);
// Point i's share of it, V_i * 1/2 * sum_j w_ij, J.
double elastic_energy_of_point(const Particles& p, const Bonds& b, const PmbLaw& law, std::size_t i);
// Whether an intact bond of point i is stretched beyond `fraction` of its critical stretch, s >
// fraction s0t or s < -fraction s0c; tested on squared lengths, with no square root.
bool any_bond_beyond(const Particles& p, const Bonds& b, const PmbLaw& law, std::size_t i, double fraction);
// How near point i's force density f_i would bring its bonds to breaking if they carried it
// in line, all at one stretch: |f_i| / (s0t sum_j k_ij), the stretch that takes as a fraction
// of the tensile critical stretch (infinite with no intact bond). For a point whose bonds are
// not computed, so that f_i holds only the external forces.
double load_stretch_fraction(const Particles& p, const Bonds& b, const PmbLaw& law, std::size_t i);
// Elastic energy the broken bonds held when they broke, J (sum of Bonds::released_energy).
double released_energy(const Bonds& b);
// Kinetic energy, J.
double kinetic_energy(const Particles& p, double density);
// Linear momentum, kg m/s.
std::array<double, 3> momentum(const Particles& p, double density);
// Fraction of the initial bonds that are broken.
double broken_bond_fraction(const Bonds& b, std::size_t initial_bonds);
std::size_t intact_bond_count(const Bonds& b);

}  // namespace periship::peri
