#include "peri/stage.hpp"

namespace periship::peri {
std::string Stages::describe() const {
  std::string d;
  // " [a, b]" of a list's names, nothing for an empty one.
  const auto names = [&d](const char* open, const char* close, const auto& items, auto name) {
    for (std::size_t k = 0; k < items.size(); ++k) d += (k ? ", " : open) + name(items[k]);
    if (!items.empty()) d += close;
  };
  for (const Stage& s : list_) {
    d += s.name;
    names(" [", "]", s.ledger_terms, [](const std::string& t) { return t; });
    if (s.save) d += " {" + s.key + "}";
    names(" (", ")", s.columns, [](const HistoryColumn& c) { return c.name; });
    d += "\n";
  }
  return d;
}

}  // namespace periship::peri
