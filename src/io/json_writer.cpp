#include "io/json_writer.hpp"

#include <unistd.h>  // fsync

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace periship::io {

Json::Json(bool value) : kind_(Kind::Bool), bool_(value) {}
Json::Json(int value) : kind_(Kind::Integer), int_(value) {}
Json::Json(unsigned int value) : kind_(Kind::Integer), int_(value) {}
Json::Json(std::int64_t value) : kind_(Kind::Integer), int_(value) {}
Json::Json(std::size_t value) {
  if (value <= static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max())) {
    kind_ = Kind::Integer;
    int_ = static_cast<std::int64_t>(value);
  } else {
    kind_ = Kind::Number;
    number_ = static_cast<double>(value);
  }
}
Json::Json(double value) : kind_(Kind::Number), number_(value) {}
Json::Json(const char* value) : kind_(Kind::String), string_(value ? value : "") {}
Json::Json(std::string value) : kind_(Kind::String), string_(std::move(value)) {}

Json Json::object() {
  Json j;
  j.kind_ = Kind::Object;
  return j;
}

Json Json::array() {
  Json j;
  j.kind_ = Kind::Array;
  return j;
}

Json& Json::operator[](const std::string& key) {
  if (kind_ == Kind::Null) kind_ = Kind::Object;
  if (kind_ != Kind::Object) throw std::logic_error("Json: operator[](\"" + key + "\") on a non-object");
  // Linear search: the objects written here have tens of keys, and order must be kept anyway.
  for (auto& [k, v] : members_)
    if (k == key) return v;
  return members_.emplace_back(key, Json{}).second;
}

void Json::push_back(Json value) {
  if (kind_ == Kind::Null) kind_ = Kind::Array;
  if (kind_ != Kind::Array) throw std::logic_error("Json: push_back on a non-array");
  items_.push_back(std::move(value));
}

namespace {

void append_escaped(std::string& out, const std::string& s) {
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {  // other control characters have no short escape
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += ch;  // UTF-8 bytes pass through unchanged
        }
    }
  }
  out += '"';
}

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  // Same text as "%.17g" (17 significant digits always round-trip a double), but to_chars
  // ignores the C locale, so a decimal comma can never appear.
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  out.append(buf, res.ptr);
}

void newline(std::string& out, int indent, int depth) {
  if (indent < 0) return;
  out += '\n';
  out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(depth), ' ');
}

}  // namespace

void Json::dump_to(std::string& out, int indent, int depth) const {
  switch (kind_) {
    case Kind::Null: out += "null"; return;
    case Kind::Bool: out += bool_ ? "true" : "false"; return;
    case Kind::Integer: out += std::to_string(int_); return;
    case Kind::Number: append_number(out, number_); return;
    case Kind::String: append_escaped(out, string_); return;
    case Kind::Array: {
      if (items_.empty()) { out += "[]"; return; }
      out += '[';
      bool first = true;
      for (const auto& item : items_) {
        if (!first) out += ',';
        first = false;
        newline(out, indent, depth + 1);
        item.dump_to(out, indent, depth + 1);
      }
      newline(out, indent, depth);
      out += ']';
      return;
    }
    case Kind::Object: {
      if (members_.empty()) { out += "{}"; return; }
      out += '{';
      bool first = true;
      for (const auto& [key, value] : members_) {
        if (!first) out += ',';
        first = false;
        newline(out, indent, depth + 1);
        append_escaped(out, key);
        out += indent < 0 ? ":" : ": ";
        value.dump_to(out, indent, depth + 1);
      }
      newline(out, indent, depth);
      out += '}';
      return;
    }
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

void write_text_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  const auto fail = [&](const std::string& what, int err) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot write '" + path.string() + "': " + what + ": " +
                             std::strerror(err));
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail("cannot create '" + tmp.string() + "'", errno);
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  // fsync before rename, or a crash could leave the new name pointing at an empty file.
  const bool synced = written && std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !synced || !closed) fail("write failed", err ? err : errno);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail("rename from '" + tmp.string() + "' failed", ec.value());
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace periship::io
