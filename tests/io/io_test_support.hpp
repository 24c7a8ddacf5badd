#pragma once
// Test-only helpers: a self-removing scratch folder and plain HDF5 C API readers, so the tests
// check what is really in the file rather than trusting the writer's own bookkeeping.

#include "io/h5_handle.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace periship::io::test {

class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("periship_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline H5Handle open_readonly(const std::filesystem::path& p) {
  return h5_own(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "H5Fopen", p);
}

// Reads a whole dataset of `mem_type`; `dims` receives its shape.
template <class T>
std::vector<T> read_dataset(hid_t file, const std::string& path, hid_t mem_type, std::vector<hsize_t>& dims) {
  const H5Handle d = h5_own(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2 " + path, "");
  const H5Handle s = h5_own(H5Dget_space(d.get()), H5Sclose, "H5Dget_space", "");
  dims.assign(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s.get())), 0);
  H5Sget_simple_extent_dims(s.get(), dims.data(), nullptr);
  hsize_t n = 1;
  for (auto v : dims) n *= v;
  std::vector<T> out(n);
  if (n > 0) h5_check(H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "H5Dread", "");
  return out;
}

inline std::vector<double> read_doubles(hid_t file, const std::string& path, std::vector<hsize_t>& dims) {
  return read_dataset<double>(file, path, H5T_NATIVE_DOUBLE, dims);
}

template <class T>
T read_scalar_attribute(hid_t file, const std::string& object, const std::string& name, hid_t mem_type) {
  const H5Handle a = h5_own(H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                            "H5Aopen_by_name " + name, "");
  T value{};
  h5_check(H5Aread(a.get(), mem_type, &value), "H5Aread", "");
  return value;
}

// Fixed-length string attribute (scalar or 1-D), NUL padding stripped.
inline std::vector<std::string> read_string_attribute(hid_t file, const std::string& object, const std::string& name) {
  const H5Handle a = h5_own(H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                            "H5Aopen_by_name " + name, "");
  const H5Handle t = h5_own(H5Aget_type(a.get()), H5Tclose, "H5Aget_type", "");
  const H5Handle s = h5_own(H5Aget_space(a.get()), H5Sclose, "H5Aget_space", "");
  const std::size_t width = H5Tget_size(t.get());
  const auto count = static_cast<std::size_t>(H5Sget_simple_extent_npoints(s.get()));
  std::string buf(width * count, '\0');
  h5_check(H5Aread(a.get(), t.get(), buf.data()), "H5Aread", "");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    std::string v = buf.substr(i * width, width);
    v.resize(v.find('\0') == std::string::npos ? v.size() : v.find('\0'));
    out.push_back(v);
  }
  return out;
}

}  // namespace periship::io::test
