#pragma once
// A checkpoint on disk: named flat arrays (double, float, int64) and text in one HDF5 file.
// StateWriter writes to "<final>.tmp" and commit() renames it into place, so a reader only
// ever sees a whole checkpoint: a kill -9 during the write leaves the previous one intact.
// The HDF5 details live in the .cpp; callers never see hdf5.h.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace periship::io {

class StateWriter {
 public:
  explicit StateWriter(std::filesystem::path final_path);
  ~StateWriter();  // an uncommitted writer removes its temporary file
  StateWriter(const StateWriter&) = delete;
  StateWriter& operator=(const StateWriter&) = delete;

  void put(const std::string& name, std::span<const double> values);
  void put(const std::string& name, std::span<const float> values);
  void put(const std::string& name, std::span<const std::int64_t> values);
  void put(const std::string& name, double value) { put(name, std::span<const double>(&value, 1)); }
  void put_text(const std::string& name, const std::string& text);
  // Closes the file, syncs it to disk and renames it over the final path.
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class StateReader {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened.
  explicit StateReader(const std::filesystem::path& path);
  ~StateReader();
  StateReader(const StateReader&) = delete;
  StateReader& operator=(const StateReader&) = delete;

  // Each throws std::runtime_error naming the entry and the file when it is missing, of another
  // type, or (with `expected` >= 0) of another length.
  std::vector<double> doubles(const std::string& name, std::int64_t expected = -1) const;
  std::vector<float> floats(const std::string& name, std::int64_t expected = -1) const;
  std::vector<std::int64_t> int64s(const std::string& name, std::int64_t expected = -1) const;
  double scalar(const std::string& name) const { return doubles(name, 1)[0]; }
  std::string text(const std::string& name) const;
  bool has(const std::string& name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periship::io
