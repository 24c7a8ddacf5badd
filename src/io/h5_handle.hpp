#pragma once
// RAII ownership of HDF5 identifiers and the one place where an HDF5 failure becomes an
// exception. Internal to src/io (and its tests): the rest of periship never sees hdf5.h.

#include <hdf5.h>

#include <filesystem>
#include <string_view>
#include <utility>

namespace periship::io {

// Owns one hid_t and closes it with the matching H5?close (file, group, dataset, space, type,
// attribute, property list), so an exception half-way through a write leaks nothing.
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  H5Handle() noexcept = default;
  H5Handle(hid_t id, Closer close) noexcept : id_(id), close_(close) {}
  ~H5Handle() { reset(); }
  H5Handle(H5Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  H5Handle& operator=(H5Handle&& other) noexcept;
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;

  hid_t get() const noexcept { return id_; }
  hid_t release() noexcept { return std::exchange(id_, -1); }  // gives up ownership (to close it with a checked call)
  void reset() noexcept;                                       // closes now; errors are ignored (used on unwinding)

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

// Throws std::runtime_error("HDF5 <operation> failed for '<file>': <innermost HDF5 message>").
[[noreturn]] void throw_h5_error(std::string_view operation, const std::filesystem::path& file);

// HDF5 signals failure with a negative herr_t / hid_t / htri_t; turn that into an exception.
template <class T>
T h5_check(T result, std::string_view operation, const std::filesystem::path& file) {
  if (result < 0) throw_h5_error(operation, file);
  return result;
}

// Checks `id` and takes ownership of it.
inline H5Handle h5_own(hid_t id, H5Handle::Closer close, std::string_view operation, const std::filesystem::path& file) {
  return H5Handle(h5_check(id, operation, file), close);
}

}  // namespace periship::io
