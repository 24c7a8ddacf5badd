#pragma once
// Scene -> the objects a run works on: the solid with its bonds and the boundary conditions.
#include <string>
#include <vector>

#include "peri/boundary.hpp"
#include "peri/solid.hpp"
#include "scene/scene.hpp"

namespace periship::app {

struct Model {
  peri::Solid solid;
  std::vector<peri::BoundaryCondition> conditions;
  double stable_time_step = 0.0;  // Silling-Askari bound, s
  double time_step = 0.0;         // used, s
};

// Fills the bodies, finds the families, applies the material, selects the regions. Throws
// scene::InputError for a body with no points or a region that holds no point.
Model build_model(const scene::Scene& scene);

// Index of the condition acting on the named region (first match), or -1.
int condition_on(const std::vector<peri::BoundaryCondition>& conditions, const std::string& region);

}  // namespace periship::app
