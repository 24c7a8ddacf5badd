#pragma once
// A minimal, write-only, ordered JSON value for summary.json and the resolved case.
// Keys keep insertion order so the files read in the order they were built and diff cleanly.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <list>
#include <string>
#include <utility>
#include <vector>

namespace periship::io {

class Json {
 public:
  Json() = default;  // null
  Json(std::nullptr_t) {}
  Json(bool value);
  Json(int value);
  Json(unsigned int value);
  Json(std::int64_t value);
  Json(std::size_t value);  // above INT64_MAX it is stored as a double
  Json(double value);       // NaN and infinities are written as null (JSON has no such numbers)
  Json(const char* value);
  Json(std::string value);

  static Json object();
  static Json array();

  // Object member, created (as null) if missing; a null value becomes an empty object first, so
  // j["a"]["b"] = 1 builds the nesting. Throws std::logic_error on a non-object value.
  Json& operator[](const std::string& key);
  // Array append; a null value becomes an empty array first. Throws std::logic_error otherwise.
  void push_back(Json value);

  // indent < 0: one line; indent >= 0: one item per line, indented by `indent` spaces per level.
  std::string dump(int indent = 2) const;

 private:
  enum class Kind { Null, Bool, Integer, Number, String, Array, Object };
  void dump_to(std::string& out, int indent, int depth) const;

  Kind kind_ = Kind::Null;
  bool bool_ = false;
  std::int64_t int_ = 0;
  double number_ = 0.0;
  std::string string_;
  std::vector<Json> items_;
  // std::list, not vector: a reference returned by operator[] must stay valid when later keys
  // are added (j["a"] then j["b"] would otherwise invalidate the first reference).
  std::list<std::pair<std::string, Json>> members_;
};

// Writes `text` to path + ".tmp", then renames it over `path`, so a reader (or a killed run)
// never sees a half-written file. Throws std::runtime_error naming the path on failure.
void write_text_file_atomically(const std::filesystem::path& path, const std::string& text);
// The whole file as text; empty when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace periship::io
