#include "run/memory_report.hpp"

#include <sys/resource.h>

#include <algorithm>

namespace periship::run {

void memory_summary(io::Json& summary, const Model& m) {
  const auto& p = m.solid.points;
  const auto& b = m.solid.bonds;
  // Each component counts its own arrays.
  const double points = static_cast<double>(p.bytes()), bonds = static_cast<double>(b.bytes());
  const double contact = m.ice_contact ? static_cast<double>(m.ice_contact->list_bytes()) : 0.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double n = static_cast<double>(std::max<std::size_t>(p.size(), 1));
  summary["memory"] = {{"points_bytes_per_point", points / n},
                       {"bonds_bytes_per_point", bonds / n},
                       {"contact_list_bytes_per_point", contact / n},
                       {"state_bytes_per_point", (points + bonds + contact) / n},
                       {"directed_bonds_per_point", static_cast<double>(b.size()) / n},
                       {"peak_process_bytes_per_point", static_cast<double>(usage.ru_maxrss) * 1024.0 / n}};  // ru_maxrss: KiB
}

}  // namespace periship::run
