#pragma once
// An error in a case file, located precisely enough that the user can go straight to it.

#include <stdexcept>
#include <string>
#include <utility>

namespace periship::scene {

class InputError : public std::runtime_error {
 public:
  // file: case file name, or "--set ..." for a value given on the command line.
  // line: 1-based; 0 when unknown (then omitted from what()).
  // key: dotted path such as "solver.safety_factor" or "bodies[0].size"; may be empty for
  //      errors about the whole file (then omitted from what()).
  InputError(std::string file, int line, std::string key, std::string message)
      : std::runtime_error(format(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)),
        message_(std::move(message)) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& message() const noexcept { return message_; }

  // "FILE:LINE: key 'KEY': MESSAGE", the compiler-style form editors can jump to.
  static std::string format(const std::string& file, int line, const std::string& key, const std::string& message) {
    // append() rather than operator+: GCC 12 raises a false -Wrestrict on "x" + string.
    std::string out = file;
    if (line > 0) out.append(":").append(std::to_string(line));
    out.append(": ");
    if (!key.empty()) out.append("key '").append(key).append("': ");
    return out.append(message);
  }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

}  // namespace periship::scene
