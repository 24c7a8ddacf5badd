#pragma once
// Reading YAML case files: typed values with units, range checks, and errors that name the
// file, line and dotted key, so a typo is reported instead of silently taking a default.

#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/node/node.h>

#include "scene/input_error.hpp"
#include "scene/units.hpp"

namespace periship::scene {

// No length of a case may exceed this in magnitude, m (1000 km); see Section::quantity.
inline constexpr double kMaxCaseLength = 1e6;
// A case file larger than this is refused unread (a case is a few kB of YAML).
inline constexpr std::uintmax_t kMaxCaseFileBytes = std::uintmax_t{16} << 20;

// Accepted interval of a quantity, in SI.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range between(double a, double b) { return {a, b, true, true}; }

  bool contains(double v) const { return (min_inclusive ? v >= min : v > min) && (max_inclusive ? v <= max : v < max); }
};

// "in [0, 1]", "> 0", "<= 5 m": the range as messages and the key reference state it; "" for
// no bound.
std::string range_text(const Range& r, Dimension dim);
// The same for whole numbers in [min, max]: "in [1, 1000]", ">= 0".
std::string range_text(std::int64_t min, std::int64_t max);

// A view of one YAML mapping in a case file. Every read records its key, so that finish()
// can reject keys nobody asked for (usually typos). Copies are cheap and share the document,
// including the record of read keys; they are not thread-safe.
//
// Usage: read every key of a section, then call finish() on it. finish() checks only its
// own level: the caller must also finish() each child section it obtained.
class Section {
 public:
  // Throws InputError if the file is missing or unreadable, is not valid YAML (with
  // yaml-cpp's line), or its top level is not a mapping.
  static Section load_file(const std::filesystem::path& path);
  // Same, from text; pseudo_file_name is used in messages in place of a file name.
  static Section load_string(const std::string& yaml, const std::string& pseudo_file_name);

  // Key present in this mapping (with any value). Counts as a read, like the getters.
  bool has(const std::string& key) const;

  // A number with an optional unit ("70 mm", or a YAML number taken as SI), in SI.
  // Absent -> default_value (not range-checked), or InputError without one (a required key).
  // Out of range -> InputError; so is any length beyond kMaxCaseLength, here and in the
  // vectors and lists below.
  double quantity(const std::string& key, Dimension dim, std::optional<double> default_value, Range range = {});

  // A whole number in [min, max]; "2.5", "1e3" and "abc" are rejected.
  std::int64_t integer(const std::string& key, std::int64_t default_value, std::int64_t min, std::int64_t max);
  // Exactly true or false (YAML 1.1 yes/no/on/off are rejected as ambiguous).
  bool flag(const std::string& key, bool default_value);
  // One of `allowed` (case sensitive); the error lists them and suggests the nearest.
  std::string choice(const std::string& key, const std::string& default_value, const std::vector<std::string>& allowed);
  // Any scalar, as written.
  std::string text(const std::string& key, const std::string& default_value);

  // A sequence of exactly 3 quantities: [0, 0, 1.5] or ["1 m", "20 cm", 0]; absent as quantity().
  std::array<double, 3> vector3(const std::string& key, Dimension dim, std::optional<std::array<double, 3>> default_value);
  // A sequence of any length; absent -> empty.
  std::vector<double> quantity_list(const std::string& key, Dimension dim);

  // Nested mapping. Absent or empty ("key:" with nothing under it) -> an empty section whose
  // getters all return their defaults. Present but not a mapping -> InputError.
  Section child(const std::string& key);
  // Sequence of mappings, with paths key[0], key[1], ... Absent -> empty vector.
  std::vector<Section> children(const std::string& key);
  // Whether child(key) would find a mapping the user wrote; throws if key holds a
  // non-mapping, which would otherwise be silently ignored. Counts as a read.
  bool has_child(const std::string& key) const;

  // Throws InputError for the first key of this mapping, in file order, that was never read
  // (suggesting the nearest key that was read or asked for), or that appears twice.
  // Does not descend into children: finish each child yourself.
  void finish() const;

  // Command-line override "key.path=value" (e.g. "bodies[0].spacing=4 mm"), root section
  // only, before reading. The value is parsed as YAML (a scalar or a [a, b, c] list) and
  // replaces or creates that key; missing intermediate mappings are created. The value "~" (or
  // "null") removes the key instead, if it exists (nothing is created). Errors on the
  // value later name "--set key.path=value" instead of a file line. A malformed assignment
  // throws InputError with file "--set" and line 0.
  void apply_override(const std::string& assignment);

  // An InputError located at `key` of this section (the value's line if present), for checks
  // that span several keys, e.g. "horizon must exceed spacing". Does not count as a read.
  [[nodiscard]] InputError error(const std::string& key, const std::string& message) const;

  const std::string& file() const;
  // Dotted path of this section: "" for the root, "solver", "bodies[1]".
  const std::string& path() const { return path_; }

 private:
  struct Document;
  struct Entry;

  Section(std::shared_ptr<Document> doc, YAML::Node node, std::string path, int line);

  std::string key_path(const std::string& key) const;
  bool find(const std::string& key, Entry& out) const;
  bool lookup(const std::string& key, Entry& out) const;  // find(), recording the key as read
  InputError error_at(const std::string& full_key, int line, const std::string& message) const;
  double to_quantity(const YAML::Node& value, const std::string& full_key, int line, Dimension dim, const Range& range) const;
  std::vector<double> to_list(const Entry& entry, const std::string& full_key, Dimension dim, std::size_t expected_size) const;

  std::shared_ptr<Document> doc_;
  YAML::Node node_;   // the mapping; anything else means an empty section
  std::string path_;  // dotted path of this mapping
  int line_;          // line where this section starts (0 if unknown), for "missing key"
};

}  // namespace periship::scene
