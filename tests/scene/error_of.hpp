#pragma once
// what() of the InputError that fn throws, or a marker that makes the comparison fail.
#include <functional>
#include <string>

#include "scene/input_error.hpp"

namespace periship::scene {
inline std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}
}  // namespace periship::scene
