#pragma once
// DIR/results.h5: time histories under /history/<table>/<column>, per-point constants under
// /points, particle snapshots under /snapshots/NNNNNN (with the ship's hull at its pose when
// the run has one, its mesh once under /hull), and results.xdmf beside it for ParaView.
// The HDF5 details live in the .cpp (pimpl), so including this header does not pull in hdf5.h.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace periship::io {

// One snapshot's point data as struct-of-arrays; every span has the same length N.
struct SnapshotFields {
  std::span<const double> x, y, z, ux, uy, uz, damage, vx, vy, vz;
};

// A ship's hull beside the points in one snapshot: the pose of the frame of the /hull mesh,
// the mesh's vertices at that pose and the force the hull puts on each point.
struct SnapshotHull {
  std::array<double, 3> translation{};  // of the mesh's origin, world, m
  std::array<double, 9> rotation{};     // mesh frame -> world, row-major
  std::span<const double> vertices;     // V x 3 row-major, world, m: rotation * v + translation
  std::span<const double> fx, fy, fz;   // N each (zero off contact), world, N
};

// Call order: construct, define_history (per table), then any mix of append_history /
// write_point_field_static / write_snapshot / set_attribute / flush, then close() or destruction.
// HDF5 failures throw std::runtime_error naming the operation and the file; bad arguments
// (unknown table, wrong sizes, names with '/') throw std::invalid_argument.
class ResultsFile {
 public:
  // Creates the file; throws if it already exists (never overwrites a run) or cannot be created.
  explicit ResultsFile(const std::filesystem::path& h5_path);
  // Reopens an earlier run's file to continue it (periship run --resume): define_history then
  // opens a table that is already there (it must have the same columns) instead of creating
  // it, and truncate() drops what was written after the checkpoint.
  static ResultsFile reopen(const std::filesystem::path& h5_path);
  // Same as close(), but errors are reported on stderr instead of thrown.
  ~ResultsFile();
  ResultsFile(ResultsFile&&) noexcept;
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  // Group /history/<table> with one extendable, chunked 1-D double dataset per column, empty,
  // plus a "columns" attribute recording the column order.
  void define_history(const std::string& table, const std::vector<std::string>& columns);
  // One value per column, buffered in memory and written in blocks (one chunk at a time).
  void append_history(const std::string& table, std::span<const double> row);
  // /points/<name> (e.g. body id), written once.
  void write_point_field_static(const std::string& name, std::span<const int> values);
  // /snapshots/NNNNNN (running index) with attributes time and step and datasets position
  // (N x 3), displacement (N x 3), velocity (N x 3), damage (N); with a hull also
  // hull_contact_force (N x 3), hull_translation (3), hull_rotation (3 x 3) and hull_position
  // (V x 3), after write_hull_mesh. Then flush() and rewrite results.xdmf, so the snapshots so
  // far stay viewable even if the run is killed.
  void write_snapshot(double time, std::int64_t step, const SnapshotFields& f, const SnapshotHull* hull = nullptr);
  // /hull/vertices (V x 3, m, in the frame the snapshots' poses move) and /hull/triangles
  // (T x 3 vertex indices), and /hull/centre_of_mass (3): where that frame's origin lies in
  // the frame the hull was given in. Once: a second call throws.
  void write_hull_mesh(std::span<const double> vertices, std::span<const std::int64_t> triangles,
                       const std::array<double, 3>& centre_of_mass);
  // Whether /hull is there (written by this run, or by the run a reopened file belongs to).
  bool has_hull_mesh();
  // Attributes on the root group; an existing attribute of that name is replaced.
  void set_attribute(const std::string& name, double value);
  void set_attribute(const std::string& name, const std::string& value);
  // Rows of a history table so far (written and buffered), and snapshots so far.
  std::int64_t history_rows(const std::string& table);
  // Every row so far of column `column` (0-based, in define_history's order) of a table: the
  // statistics of a run are taken from its history, so a resumed run gets the same figures.
  std::vector<double> history_column(const std::string& table, std::size_t column);
  std::int64_t snapshot_count();
  // Cuts every history table back to rows[table] rows and removes the snapshots from index
  // `snapshots` on (their groups are unlinked; HDF5 does not reclaim the space).
  void truncate(const std::vector<std::pair<std::string, std::int64_t>>& rows, std::int64_t snapshots);
  // Writes the buffered history rows and flushes HDF5 to disk: after it returns the file is
  // readable up to this point even if the process dies without running destructors.
  void flush();
  // Flushes, closes the file and writes results.xdmf (same stem as the .h5). Idempotent; any
  // other call after close() throws std::logic_error.
  void close();

 private:
  struct Impl;
  Impl& impl();
  ResultsFile() = default;
  std::filesystem::path path_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periship::io
