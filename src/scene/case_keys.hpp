#pragma once
// Every key of a case file, described once (case_keys.cpp, ship_keys.cpp): its name, unit,
// default, range or allowed values, help text and the Scene field it fills. Three visitors walk
// the one description: the reader (read_scene), the resolved-case writer (run/resolved_case.cpp)
// and the key reference (docs/case-keys.md, printed by `periship keys`).
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/case_reader.hpp"
#include "scene/scene.hpp"

namespace periship::scene {

struct Key {
  const char* name;
  const char* help;
  // The default as the reference states it, when it depends on other keys; nullptr: the value.
  const char* default_text = nullptr;
  // The range as the reference states it, when it depends on other keys; nullptr: the Range.
  const char* range_text = nullptr;
};

inline constexpr std::optional<double> kRequired = std::nullopt;

// A choice's spellings and the values they stand for; the first spelling of a value names it.
template <class E>
using Names = std::vector<std::pair<std::string, E>>;

template <class E>
std::string_view name_of(const Names<E>& names, E value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return "?";
}

// A walk over the description, in the order the resolved case writes the keys. Each visit binds
// a key to the field it fills: the reader sets it, the writer emits it, the reference lists it.
class KeyVisitor {
 public:
  virtual ~KeyVisitor() = default;
  // The section being read (nullptr when writing or listing): for checks and derived fields.
  virtual Section* reading() { return nullptr; }
  // Whether an optional key is there: in the file (reading), set (writing); listed always.
  virtual bool given(const Key& key, bool is_set) = 0;
  // Applies only when `applies` holds (the reference lists it under `condition`).
  virtual void when(bool applies, const char* /*condition*/, const std::function<void()>& keys) {
    if (applies) keys();
  }

  virtual void quantity(const Key&, double& v, Dimension, std::optional<double> def, Range = {}) = 0;
  virtual void integer(const Key&, std::int64_t& v, std::int64_t def, std::int64_t min, std::int64_t max) = 0;
  virtual void flag(const Key&, bool& v, bool def) = 0;
  virtual void text(const Key&, std::string& v, const std::string& def) = 0;
  virtual void choice(const Key&, std::string& v, const std::string& def, const std::vector<std::string>& names) = 0;
  virtual void vector3(const Key&, Vec3& v, Dimension, std::optional<Vec3> def) = 0;
  virtual void list(const Key&, std::vector<double>& v, Dimension) = 0;
  virtual void section(const Key&, const std::function<void()>& keys) = 0;
  // A list of count sections (count set when reading); entry(i) visits the i-th.
  virtual void sections(const Key&, std::size_t& count, const std::function<void(std::size_t)>& entry) = 0;
  // `derived:`, written for information (horizon, mass, ...) and ignored on input.
  virtual void derived() = 0;

  template <class E>
  void choice(const Key& k, E& v, E def, const Names<E>& names) {
    std::vector<std::string> spellings;
    for (const auto& n : names) spellings.push_back(n.first);
    std::string s(name_of(names, v));
    choice(k, s, std::string(name_of(names, def)), spellings);
    for (const auto& [name, value] : names)
      if (name == s) v = value;
  }
  template <class I>
  void integer(const Key& k, I& v, std::int64_t def, std::int64_t min, std::int64_t max) {
    std::int64_t x = static_cast<std::int64_t>(v);
    integer(k, x, def, min, max);
    v = static_cast<I>(x);
  }
  template <class T>
  void sections(const Key& k, std::vector<T>& items, const std::function<void(T&)>& entry) {
    std::size_t n = items.size();
    sections(k, n, [&](std::size_t i) {
      if (items.size() <= i) items.resize(i + 1);
      entry(items[i]);
    });
  }
};

// The whole case, in the order the resolved case writes it.
void visit_case(KeyVisitor& io, Scene& sc);
// The `ship:` section (ship_keys.cpp).
void visit_ship(KeyVisitor& io, Scene& sc);

// The key reference in markdown (docs/case-keys.md), and every key's dotted path in it
// ("bodies[].channel.x_min").
std::string case_keys_markdown();
std::vector<std::string> case_key_paths();

}  // namespace periship::scene
