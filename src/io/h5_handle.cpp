#include "io/h5_handle.hpp"

#include <stdexcept>
#include <string>

namespace periship::io {

H5Handle& H5Handle::operator=(H5Handle&& other) noexcept {
  if (this != &other) {
    reset();
    close_ = other.close_;
    id_ = other.release();
  }
  return *this;
}

void H5Handle::reset() noexcept {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

namespace {

// H5Ewalk2 visits the innermost (most specific) error first with H5E_WALK_UPWARD.
herr_t take_first_message(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err && err->desc) *static_cast<std::string*>(out) = err->desc;
  return 0;
}

}  // namespace

void throw_h5_error(std::string_view operation, const std::filesystem::path& file) {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_first_message, &detail);
  H5Eclear2(H5E_DEFAULT);
  std::string msg = "HDF5 " + std::string(operation) + " failed for '" + file.string() + "'";
  if (!detail.empty()) msg += ": " + detail;
  throw std::runtime_error(msg);
}

}  // namespace periship::io
