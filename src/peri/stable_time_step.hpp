#pragma once
#include "peri/bonds.hpp"
#include "peri/particles.hpp"

namespace periship::peri {

// Largest stable explicit step (Silling & Askari 2005, eq 16):
//   dt_i = sqrt(2 rho / sum_j V_j c / |xi_ij|), min over the points,
// here with the full bond stiffness k = c V_j beta G in place of V_j c. Multiply by a safety
// factor < 1 before use. Returns +inf for a body with no bonds.
double stable_time_step(const Particles& p, const Bonds& b, double density);

}  // namespace periship::peri
