#include "cli/check_case.hpp"

#include <iostream>

#include "run/model.hpp"
#include "run/resolved_case.hpp"
#include "run/run_case.hpp"
#include "run/run_coupled.hpp"

namespace periship::cli {

int check_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return run::input_exit_code(file, [&] {
    const scene::Scene sc = scene::read_scene(file, overrides);
    if (sc.bodies.empty()) {  // ship only
      std::cout << run::resolved_case_yaml(sc, nullptr);
      return;
    }
    run::Model m = run::build_model(sc);                         // regions that hold no point are input errors too
    if (run::is_coupled(sc)) run::set_coupled_time_step(sc, m);  // the hull's contact spring shortens the step, as in a run
    std::cout << run::resolved_case_yaml(sc, &m);
  });
}

}  // namespace periship::cli
