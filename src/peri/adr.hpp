#pragma once
// Adaptive dynamic relaxation (Kilic & Madenci 2010, Theor. Appl. Fract. Mech. 53:194) for the
// static solution of eq 1: fictitious diagonal density and a damping coefficient chosen each
// iteration from Rayleigh's quotient of a local diagonal stiffness.
#include <cstdint>
#include <functional>
#include <vector>

#include "peri/boundary.hpp"
#include "peri/solid.hpp"

namespace periship::peri {

struct AdrOptions {
  std::int64_t max_iterations = 200000;
  double tolerance = 1e-6;  // converged when |residual force| <= tolerance |applied body force| (L2, free DOFs)
  // Called every 200 iterations with the iteration and |residual| / |applied| (may be empty).
  std::function<void(std::int64_t, double)> progress;
};

struct AdrResult {
  std::int64_t iterations = 0;
  double residual_ratio = 0.0;  // |residual| / |applied|
  bool converged = false;
};

// Solves for the static displacement under the body forces at full ramp and the fixed and
// prescribed-displacement constraints at time `t_load`. Bonds do not break during relaxation.
AdrResult relax(Solid& solid, const std::vector<BoundaryCondition>& bcs, double t_load, const AdrOptions& options);

}  // namespace periship::peri
