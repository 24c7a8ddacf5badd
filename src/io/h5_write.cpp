#include "io/h5_write.hpp"

#include <algorithm>

namespace periship::io {

bool h5_exists(hid_t loc, const std::string& name, const std::filesystem::path& file) {
  return h5_check(H5Lexists(loc, name.c_str(), H5P_DEFAULT), "H5Lexists " + name, file) > 0;
}

H5Handle open_or_create_group(hid_t loc, const std::string& name, const std::filesystem::path& file) {
  if (h5_exists(loc, name, file)) return h5_own(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, "H5Gopen2 " + name, file);
  return h5_own(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "H5Gcreate2 " + name, file);
}

void write_dataset(hid_t loc, const std::string& name, hid_t type, std::initializer_list<hsize_t> dims, const void* data,
                   const std::filesystem::path& file) {
  const H5Handle space = h5_own(H5Screate_simple(static_cast<int>(dims.size()), dims.begin(), nullptr), H5Sclose,
                                "H5Screate_simple " + name, file);
  const H5Handle dset = h5_own(H5Dcreate2(loc, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                               "H5Dcreate2 " + name, file);
  hsize_t count = 1;
  for (const hsize_t d : dims) count *= d;
  // An empty dataset needs no write (and H5Dwrite may refuse the null pointer of an empty vector).
  if (count > 0) h5_check(H5Dwrite(dset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite " + name, file);
}

namespace {

void write_attribute_raw(hid_t loc, const std::string& name, hid_t type, hid_t space, const void* data,
                         const std::filesystem::path& file) {
  if (h5_check(H5Aexists(loc, name.c_str()), "H5Aexists " + name, file) > 0)
    h5_check(H5Adelete(loc, name.c_str()), "H5Adelete " + name, file);
  const H5Handle attr = h5_own(H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                               "H5Acreate2 " + name, file);
  h5_check(H5Awrite(attr.get(), type, data), "H5Awrite " + name, file);
}

void write_scalar_attribute(hid_t loc, const std::string& name, hid_t type, const void* data, const std::filesystem::path& file) {
  const H5Handle space = h5_own(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate attribute " + name, file);
  write_attribute_raw(loc, name, type, space.get(), data, file);
}

// Fixed-length C string type of `size` bytes (>= 1; HDF5 rejects size 0).
H5Handle string_type(std::size_t size, const std::string& name, const std::filesystem::path& file) {
  H5Handle type = h5_own(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy attribute " + name, file);
  h5_check(H5Tset_size(type.get(), std::max<std::size_t>(size, 1)), "H5Tset_size " + name, file);
  h5_check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "H5Tset_strpad " + name, file);
  return type;
}

}  // namespace

void write_attribute(hid_t loc, const std::string& name, double value, const std::filesystem::path& file) {
  write_scalar_attribute(loc, name, H5T_NATIVE_DOUBLE, &value, file);
}

void write_attribute(hid_t loc, const std::string& name, std::int64_t value, const std::filesystem::path& file) {
  write_scalar_attribute(loc, name, H5T_NATIVE_INT64, &value, file);
}

void write_attribute(hid_t loc, const std::string& name, const std::string& value, const std::filesystem::path& file) {
  const H5Handle type = string_type(value.size(), name, file);
  write_scalar_attribute(loc, name, type.get(), value.c_str(), file);  // an empty one: its 1-byte NUL
}

void write_attribute(hid_t loc, const std::string& name, const std::vector<std::string>& values,
                     const std::filesystem::path& file) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::string buffer(values.size() * width, '\0');  // NUL-padded, row after row
  for (std::size_t i = 0; i < values.size(); ++i) buffer.replace(i * width, values[i].size(), values[i]);
  const hsize_t n = values.size();
  const H5Handle space = h5_own(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple " + name, file);
  const H5Handle type = string_type(width, name, file);
  write_attribute_raw(loc, name, type.get(), space.get(), buffer.data(), file);
}

}  // namespace periship::io
