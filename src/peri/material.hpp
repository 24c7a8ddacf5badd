#pragma once
// Elastic constants of bond-based peridynamics and the bond stiffnesses they imply.
#include <numbers>

#include "peri/bonds.hpp"
#include "peri/particles.hpp"
#include "peri/pmb_law.hpp"

namespace periship::peri {

struct Material {
  double youngs_modulus = 1.8e9;  // Pa (paper section 3)
  double density = 900.0;         // kg/m^3
  PmbLaw law;                     // critical stretches
  // Bond-based PD in 3D fixes Poisson's ratio at 1/4.
  static constexpr double poisson_ratio = 0.25;
  double bulk_modulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
};

// Micromodulus c = 18 K / (pi delta^4) (Silling & Askari 2005, 3D).
inline double micromodulus(const Material& m, double delta) {
  return 18.0 * m.bulk_modulus() / (std::numbers::pi * delta * delta * delta * delta);
}

struct StiffnessOptions {
  bool surface_correction = true;  // Madenci & Oterkus 2014, energy method
};

// Turns the geometric weights V_j beta left by find_families into bond stiffnesses
// c V_j beta G. Returns nothing; the correction factors are kept only inside the bonds.
void apply_material(const Particles& p, const FamilyOptions& family, const Material& m, const StiffnessOptions& options,
                    Bonds& bonds);

}  // namespace periship::peri
