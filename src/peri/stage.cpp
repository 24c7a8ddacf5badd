#include "peri/stage.hpp"

namespace periship::peri {
std::string Stages::describe() const {
  std::string d;
  for (const Stage& s : list_) {
    d += s.name;
    if (!s.ledger_terms.empty()) {
      d += " [";
      for (std::size_t k = 0; k < s.ledger_terms.size(); ++k) d += (k ? ", " : "") + s.ledger_terms[k];
      d += "]";
    }
    if (s.save) d += " {" + s.key + "}";
    if (!s.columns.empty()) {
      d += " (";
      for (std::size_t k = 0; k < s.columns.size(); ++k) d += (k ? ", " : "") + s.columns[k].name;
      d += ")";
    }
    d += "\n";
  }
  return d;
}

}  // namespace periship::peri
