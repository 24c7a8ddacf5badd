#include "cli/check_case.hpp"

#include <iostream>

#include "run/model.hpp"
#include "run/resolved_case.hpp"
#include "run/run_coupled.hpp"
#include "scene/input_error.hpp"
#include "ship/mesh_validation.hpp"

namespace periship::cli {

int check_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  try {
    const scene::Scene sc = scene::read_scene(file, overrides);
    if (sc.bodies.empty()) {  // ship only
      std::cout << run::resolved_case_yaml(sc, nullptr);
      return 0;
    }
    run::Model m = run::build_model(sc);                         // regions that hold no point are input errors too
    if (run::is_coupled(sc)) run::set_coupled_time_step(sc, m);  // the hull's contact spring shortens the step, as in a run
    std::cout << run::resolved_case_yaml(sc, &m);
    return 0;
  } catch (const scene::InputError& e) {
    std::cerr << "periship: " << e.what() << "\n";
    return 2;
  } catch (const ship::MeshError& e) {  // a parametric hull the given proportions break
    std::cerr << "periship: " << file.string() << ": key 'ship.hull': bad hull mesh: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace periship::cli
