#pragma once
// Prototype micro-elastic brittle law (Silling & Askari 2005; paper eqs 6-8) with separate
// critical stretches in tension and compression. A small value type called through templates
// in the bond loop, never through a virtual call.
#include <cmath>
#include <limits>

namespace periship::peri {

struct PmbLaw {
  double s0_tension = 0.000625;      // paper: s0b, bending/tension critical stretch
  double s0_compression = 0.003133;  // paper: s0c; a bond breaks below -s0c
  // Force density per unit neighbour volume along the deformed bond, given the bond's
  // stiffness k = c V_j beta G (eq 7: g(s) = c s).
  double force(double s, double k) const { return k * s; }
  // Micropotential of the bond per unit volume of its owner (w = c s^2 |xi| / 2), so that the
  // strain-energy density is W_i = 1/2 sum_j w_ij.
  double energy(double s, double k, double length) const { return 0.5 * k * s * s * length; }
  // How far the stretch lies past the nearer limit: > 0 exactly when the bond breaks (eq 8
  // with two limits). One max and one compare, so the loop stays free of branches.
  double excess(double s) const {
    const double over_tension = s - s0_tension, over_compression = -s0_compression - s;
    return over_tension > over_compression ? over_tension : over_compression;
  }
  bool breaks(double s) const { return excess(s) > 0.0; }
  // The same test on the elongation d = r - |xi| of a bond of reference length L, with no
  // division (the bond loop's form): > 0 exactly when d leaves [-s0c L, s0t L]. Fused, so the
  // vector loop's fused operations give the same bits.
  double excess_of_elongation(double d, double L) const {
    const double over_tension = std::fma(-s0_tension, L, d), over_compression = std::fma(-s0_compression, L, -d);
    return over_tension > over_compression ? over_tension : over_compression;
  }
};

// The paper's compression test breaks bonds by compression alone (section 3).
inline PmbLaw compression_only(PmbLaw law) {
  law.s0_tension = std::numeric_limits<double>::infinity();
  return law;
}

}  // namespace periship::peri
