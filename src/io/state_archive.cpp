#include "io/state_archive.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <stdexcept>

#include "io/h5_handle.hpp"
#include "io/h5_write.hpp"

namespace periship::io {
namespace fs = std::filesystem;

struct StateWriter::Impl {
  fs::path final_path, tmp_path;
  H5Handle file;
  bool committed = false;
  template <class T>
  void write(const std::string& name, hid_t type, std::span<const T> v) {
    write_dataset(file.get(), name, type, {v.size()}, v.data(), tmp_path);
  }
};

StateWriter::StateWriter(fs::path final_path) : impl_(std::make_unique<Impl>()) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  impl_->final_path = std::move(final_path);
  impl_->tmp_path = impl_->final_path;
  impl_->tmp_path += ".tmp";
  std::error_code ec;
  fs::remove(impl_->tmp_path, ec);  // a half-written one from a killed run
  impl_->file = h5_own(H5Fcreate(impl_->tmp_path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "H5Fcreate",
                       impl_->tmp_path);
}

StateWriter::~StateWriter() {
  if (!impl_ || impl_->committed) return;
  impl_->file.reset();
  std::error_code ec;
  fs::remove(impl_->tmp_path, ec);
}

void StateWriter::put(const std::string& name, std::span<const double> v) { impl_->write(name, H5T_NATIVE_DOUBLE, v); }
void StateWriter::put(const std::string& name, std::span<const float> v) { impl_->write(name, H5T_NATIVE_FLOAT, v); }
void StateWriter::put(const std::string& name, std::span<const std::int64_t> v) { impl_->write(name, H5T_NATIVE_INT64, v); }
// A byte dataset, not an attribute: attributes are limited to 64 KiB.
void StateWriter::put_text(const std::string& name, const std::string& text) {
  impl_->write(name, H5T_NATIVE_UCHAR, std::span<const char>(text));
}

void StateWriter::commit() {
  Impl& m = *impl_;
  h5_check(H5Fclose(m.file.release()), "H5Fclose", m.tmp_path);
  // The data must be on disk before the rename makes it the checkpoint.
  const int fd = ::open(m.tmp_path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot sync checkpoint '" + m.tmp_path.string() + "'");
  }
  ::close(fd);
  fs::rename(m.tmp_path, m.final_path);
  m.committed = true;
}

struct StateReader::Impl {
  fs::path path;
  H5Handle file;
};

StateReader::StateReader(const fs::path& path) : impl_(std::make_unique<Impl>()) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  impl_->path = path;
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw std::runtime_error("cannot open checkpoint '" + path.string() + "'");
  impl_->file = H5Handle(id, H5Fclose);
}
StateReader::~StateReader() = default;

bool StateReader::has(const std::string& name) const { return h5_exists(impl_->file.get(), name, impl_->path); }

namespace {
template <class T>
std::vector<T> read_array(hid_t file, const std::string& name, hid_t type, std::int64_t expected, const fs::path& path) {
  if (!h5_exists(file, name, path)) throw std::runtime_error("checkpoint '" + path.string() + "' has no '" + name + "'");
  const H5Handle dset = h5_own(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2 " + name, path);
  const H5Handle ftype = h5_own(H5Dget_type(dset.get()), H5Tclose, "H5Dget_type " + name, path);
  if (H5Tequal(ftype.get(), type) <= 0)
    throw std::runtime_error("checkpoint '" + path.string() + "': '" + name + "' has another type");
  const H5Handle space = h5_own(H5Dget_space(dset.get()), H5Sclose, "H5Dget_space " + name, path);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (expected >= 0 && n != expected)
    throw std::runtime_error("checkpoint '" + path.string() + "': '" + name + "' has " + std::to_string(n) +
                             " values, the case needs " + std::to_string(expected));
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0) h5_check(H5Dread(dset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "H5Dread " + name, path);
  return out;
}
}  // namespace

std::vector<double> StateReader::doubles(const std::string& name, std::int64_t expected) const {
  return read_array<double>(impl_->file.get(), name, H5T_NATIVE_DOUBLE, expected, impl_->path);
}
std::vector<float> StateReader::floats(const std::string& name, std::int64_t expected) const {
  return read_array<float>(impl_->file.get(), name, H5T_NATIVE_FLOAT, expected, impl_->path);
}
std::vector<std::int64_t> StateReader::int64s(const std::string& name, std::int64_t expected) const {
  return read_array<std::int64_t>(impl_->file.get(), name, H5T_NATIVE_INT64, expected, impl_->path);
}

std::string StateReader::text(const std::string& name) const {
  const auto bytes = read_array<unsigned char>(impl_->file.get(), name, H5T_NATIVE_UCHAR, -1, impl_->path);
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace periship::io
