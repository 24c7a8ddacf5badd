#include "io/results_file.hpp"

#include "io/h5_handle.hpp"
#include "io/h5_write.hpp"
#include "io/xdmf_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace periship::io {

namespace {

// One chunk per block write: a million appends cost ~1000 HDF5 writes per column, and each
// write fills exactly one chunk.
constexpr hsize_t kHistoryChunk = 1024;

// Names become HDF5 link names; '/' would silently create nested groups.
void check_name(const std::string& name, const char* what) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw std::invalid_argument(std::string("ResultsFile: invalid ") + what + " name '" + name +
                                "' (must be non-empty and contain no '/')");
}

struct HistoryTable {
  std::vector<H5Handle> columns;             // one extendable dataset per column
  std::vector<std::vector<double>> pending;  // rows not yet written, per column
  hsize_t written = 0;                       // rows already in the file
};

}  // namespace

struct ResultsFile::Impl {
  Impl(const std::filesystem::path& p, bool reopened) : path(p), reopened(reopened) {
    // Errors become exceptions with messages; HDF5's own stack dump on stderr would only confuse.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  std::filesystem::path path;
  H5Handle file;
  std::map<std::string, HistoryTable> tables;
  std::vector<SnapshotInfo> snapshots;
  std::map<std::size_t, std::string> connectivity;    // point count -> /xdmf index dataset
  std::size_t hull_vertices = 0, hull_triangles = 0;  // of /hull, once written (0: none)
  bool reopened;                                      // define_history opens existing tables

  HistoryTable& table(const std::string& name) {
    const auto it = tables.find(name);
    if (it == tables.end()) throw std::invalid_argument("ResultsFile: history table '" + name + "' was never defined");
    return it->second;
  }

  void write_xdmf() {
    std::filesystem::path xdmf = path;
    write_xdmf_for_snapshots(xdmf.replace_extension(".xdmf"), path.filename().string(), snapshots);
  }

  // Elements of dataset `d`.
  std::size_t size_of(const H5Handle& d, const std::string& name) {
    const H5Handle sp = h5_own(H5Dget_space(d.get()), H5Sclose, "H5Dget_space " + name, path);
    return static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp.get()));
  }
  std::size_t size_of(hid_t loc, const std::string& name) {
    return size_of(h5_own(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2 " + name, path), name);
  }

  // The results.xdmf entry of snapshot `name` with n points (and the hull at its pose when `hull`).
  SnapshotInfo info(const char* name, double time, std::size_t n, bool velocity, bool hull) {
    SnapshotInfo s{std::string("/snapshots/") + name, time, n, n > 0 ? connectivity_for(n) : std::string(), velocity};
    if (hull) std::tie(s.hull_vertices, s.hull_triangles) = std::tie(hull_vertices, hull_triangles);
    return s;
  }

  void write_pending(HistoryTable& t) {
    const hsize_t n = t.pending.front().size();
    if (n == 0) return;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const hid_t dset = t.columns[c].get();
      const hsize_t new_size = t.written + n;
      h5_check(H5Dset_extent(dset, &new_size), "H5Dset_extent (history)", path);
      const H5Handle fspace = h5_own(H5Dget_space(dset), H5Sclose, "H5Dget_space (history)", path);
      const hsize_t start = t.written;
      h5_check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, &start, nullptr, &n, nullptr), "H5Sselect_hyperslab (history)",
               path);
      const H5Handle mspace = h5_own(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple (history)", path);
      h5_check(H5Dwrite(dset, H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, t.pending[c].data()),
               "H5Dwrite (history)", path);
      t.pending[c].clear();
    }
    t.written += n;
  }

  // The Xdmf3 reader needs explicit Polyvertex connectivity 0..N-1; written once per point count.
  const std::string& connectivity_for(std::size_t n) {
    auto it = connectivity.find(n);
    if (it != connectivity.end()) return it->second;
    const std::string name = "polyvertex_" + std::to_string(n);
    const H5Handle group = open_or_create_group(file.get(), "xdmf", path);
    if (h5_exists(group.get(), name, path)) return connectivity.emplace(n, "/xdmf/" + name).first->second;  // reopened
    std::vector<std::int64_t> index(n);
    std::iota(index.begin(), index.end(), std::int64_t{0});
    write_dataset(group.get(), name, H5T_NATIVE_INT64, {n}, index.data(), path);
    return connectivity.emplace(n, "/xdmf/" + name).first->second;
  }
};

ResultsFile::ResultsFile(const std::filesystem::path& h5_path) : path_(h5_path), impl_(std::make_unique<Impl>(h5_path, false)) {
  if (std::filesystem::exists(h5_path))
    throw std::runtime_error("results file '" + h5_path.string() +
                             "' already exists; refusing to overwrite it (choose another --out)");
  impl_->file = h5_own(H5Fcreate(h5_path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "H5Fcreate", h5_path);
}

ResultsFile ResultsFile::reopen(const std::filesystem::path& h5_path) {
  ResultsFile r;
  r.path_ = h5_path;
  r.impl_ = std::make_unique<Impl>(h5_path, true);
  Impl& m = *r.impl_;
  const hid_t id = H5Fopen(h5_path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (id < 0) throw std::runtime_error("cannot reopen results file '" + h5_path.string() + "' to resume the run");
  m.file = H5Handle(id, H5Fclose);
  if (h5_exists(m.file.get(), "hull", m.path)) {
    const H5Handle hull = open_or_create_group(m.file.get(), "hull", m.path);
    m.hull_vertices = m.size_of(hull.get(), "vertices") / 3;  // V x 3 and T x 3
    m.hull_triangles = m.size_of(hull.get(), "triangles") / 3;
  }
  // The snapshots already there, in index order, for results.xdmf.
  if (h5_exists(m.file.get(), "snapshots", m.path)) {
    const H5Handle snaps = open_or_create_group(m.file.get(), "snapshots", m.path);
    for (std::size_t k = 0;; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "%06zu", k);
      if (!h5_exists(snaps.get(), name, m.path)) break;
      const H5Handle g = open_or_create_group(snaps.get(), name, m.path);
      if (!h5_exists(g.get(), "damage", m.path)) {  // the killed run was writing it (damage is last): drop it
        h5_check(H5Ldelete(snaps.get(), name, H5P_DEFAULT), "H5Ldelete snapshot", m.path);
        break;
      }
      double time = 0.0;
      const H5Handle a = h5_own(H5Aopen(g.get(), "time", H5P_DEFAULT), H5Aclose, "H5Aopen time", m.path);
      h5_check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &time), "H5Aread time", m.path);
      const std::size_t n = m.size_of(g.get(), "damage");
      m.snapshots.push_back(
          m.info(name, time, n, h5_exists(g.get(), "velocity", m.path), h5_exists(g.get(), "hull_position", m.path)));
    }
  }
  return r;
}

std::int64_t ResultsFile::history_rows(const std::string& table) {
  const HistoryTable& t = impl().table(table);
  return static_cast<std::int64_t>(t.written + t.pending.front().size());
}

std::vector<double> ResultsFile::history_column(const std::string& table, std::size_t column) {
  Impl& m = impl();
  HistoryTable& t = m.table(table);
  if (column >= t.columns.size())
    throw std::invalid_argument("ResultsFile: history table '" + table + "' has no column " + std::to_string(column));
  m.write_pending(t);
  std::vector<double> out(t.written);
  if (!out.empty())
    h5_check(H5Dread(t.columns[column].get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "H5Dread (history)",
             m.path);
  return out;
}

std::int64_t ResultsFile::snapshot_count() { return static_cast<std::int64_t>(impl().snapshots.size()); }

void ResultsFile::truncate(const std::vector<std::pair<std::string, std::int64_t>>& rows, std::int64_t snapshots) {
  Impl& m = impl();
  for (auto& [name, t] : m.tables) m.write_pending(t);
  for (const auto& [table, n] : rows) {
    HistoryTable& t = m.table(table);
    const auto keep = static_cast<hsize_t>(n);
    if (keep > t.written)
      throw std::runtime_error("results file '" + m.path.string() + "' holds " + std::to_string(t.written) + " rows of '" +
                               table + "', fewer than the checkpoint's " + std::to_string(n));
    for (const H5Handle& c : t.columns) h5_check(H5Dset_extent(c.get(), &keep), "H5Dset_extent (truncate)", m.path);
    t.written = keep;
  }
  if (snapshots < static_cast<std::int64_t>(m.snapshots.size())) {
    for (std::size_t k = static_cast<std::size_t>(snapshots); k < m.snapshots.size(); ++k)
      h5_check(H5Ldelete(m.file.get(), m.snapshots[k].group.c_str(), H5P_DEFAULT), "H5Ldelete snapshot", m.path);
    m.snapshots.resize(static_cast<std::size_t>(snapshots));
  }
  flush();
  m.write_xdmf();
}

ResultsFile::~ResultsFile() {
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "periship: warning: closing '" << path_.string() << "' failed: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "periship: warning: closing '" << path_.string() << "' failed\n";
  }
}

ResultsFile::ResultsFile(ResultsFile&&) noexcept = default;

ResultsFile::Impl& ResultsFile::impl() {
  if (!impl_) throw std::logic_error("ResultsFile '" + path_.string() + "' used after close()");
  return *impl_;
}

void ResultsFile::define_history(const std::string& table, const std::vector<std::string>& columns) {
  Impl& m = impl();
  check_name(table, "history table");
  if (columns.empty()) throw std::invalid_argument("ResultsFile: history table '" + table + "' has no columns");
  if (m.tables.count(table)) throw std::invalid_argument("ResultsFile: history table '" + table + "' defined twice");
  for (const auto& c : columns) check_name(c, "history column");

  const H5Handle history = open_or_create_group(m.file.get(), "history", m.path);
  const bool existing = m.reopened && h5_exists(history.get(), table, m.path);
  const H5Handle group = open_or_create_group(history.get(), table, m.path);
  HistoryTable t;
  t.pending.resize(columns.size());
  for (auto& p : t.pending) p.reserve(kHistoryChunk);
  if (existing) {
    for (const auto& c : columns) {
      if (!h5_exists(group.get(), c, m.path))
        throw std::runtime_error("results file '" + m.path.string() + "': table '" + table + "' has no column '" + c +
                                 "' (written by another version of the case?)");
      t.columns.push_back(h5_own(H5Dopen2(group.get(), c.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2 " + c, m.path));
      const hsize_t n = m.size_of(t.columns.back(), c);
      t.written = t.columns.size() == 1 ? n : std::min(t.written, n);  // a kill between columns: the shortest
    }
  } else {
    write_attribute(group.get(), "columns", columns, m.path);
    const hsize_t initial = 0, unlimited = H5S_UNLIMITED;
    const H5Handle space = h5_own(H5Screate_simple(1, &initial, &unlimited), H5Sclose, "H5Screate_simple (history)", m.path);
    const H5Handle dcpl = h5_own(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "H5Pcreate", m.path);
    h5_check(H5Pset_chunk(dcpl.get(), 1, &kHistoryChunk), "H5Pset_chunk", m.path);
    for (const auto& c : columns)
      t.columns.push_back(
          h5_own(H5Dcreate2(group.get(), c.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                 H5Dclose, "H5Dcreate2 /history/" + table + "/" + c, m.path));
  }
  m.tables.emplace(table, std::move(t));
}

void ResultsFile::append_history(const std::string& table, std::span<const double> row) {
  Impl& m = impl();
  HistoryTable& t = m.table(table);
  if (row.size() != t.columns.size())
    throw std::invalid_argument("ResultsFile: history table '" + table + "' has " + std::to_string(t.columns.size()) +
                                " columns, row has " + std::to_string(row.size()) + " values");
  for (std::size_t c = 0; c < row.size(); ++c) t.pending[c].push_back(row[c]);
  if (t.pending.front().size() >= kHistoryChunk) m.write_pending(t);
}

void ResultsFile::write_point_field_static(const std::string& name, std::span<const int> values) {
  Impl& m = impl();
  check_name(name, "point field");
  const H5Handle points = open_or_create_group(m.file.get(), "points", m.path);
  if (h5_exists(points.get(), name, m.path))
    throw std::invalid_argument("ResultsFile: point field '/points/" + name + "' written twice");
  write_dataset(points.get(), name, H5T_NATIVE_INT, {values.size()}, values.data(), m.path);
}

void ResultsFile::write_snapshot(double time, std::int64_t step, const SnapshotFields& f, const SnapshotHull* hull) {
  Impl& m = impl();
  const std::size_t n = f.x.size();
  const auto check_length = [n](std::span<const double> s) {
    if (s.size() != n)
      throw std::invalid_argument("ResultsFile: snapshot fields differ in length (x has " + std::to_string(n) + ", another has " +
                                  std::to_string(s.size()) + ")");
  };
  for (const auto& s : {f.y, f.z, f.ux, f.uy, f.uz, f.damage, f.vx, f.vy, f.vz}) check_length(s);
  if (hull) {
    if (m.hull_vertices == 0) throw std::invalid_argument("ResultsFile: a snapshot with a hull before write_hull_mesh");
    if (hull->vertices.size() != 3 * m.hull_vertices)
      throw std::invalid_argument("ResultsFile: the snapshot's hull has " + std::to_string(hull->vertices.size()) +
                                  " coordinates, the mesh " + std::to_string(m.hull_vertices) + " vertices");
    for (const auto& s : {hull->fx, hull->fy, hull->fz}) check_length(s);
  }

  char name[32];
  std::snprintf(name, sizeof name, "%06zu", m.snapshots.size());
  const H5Handle snaps = open_or_create_group(m.file.get(), "snapshots", m.path);
  const H5Handle group = h5_own(H5Gcreate2(snaps.get(), name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                                std::string("H5Gcreate2 /snapshots/") + name, m.path);
  write_attribute(group.get(), "time", time, m.path);
  write_attribute(group.get(), "step", step, m.path);

  // Interleave to N x 3 row-major, the layout XDMF's XYZ geometry and vector attributes expect.
  std::vector<double> buf(3 * n);
  const auto write_vectors = [&](const char* dataset, std::span<const double> a, std::span<const double> b,
                                 std::span<const double> c) {
    for (std::size_t i = 0; i < n; ++i) {
      buf[3 * i] = a[i];
      buf[3 * i + 1] = b[i];
      buf[3 * i + 2] = c[i];
    }
    write_dataset(group.get(), dataset, H5T_NATIVE_DOUBLE, {n, 3}, buf.data(), m.path);
  };
  write_vectors("position", f.x, f.y, f.z);
  write_vectors("displacement", f.ux, f.uy, f.uz);
  write_vectors("velocity", f.vx, f.vy, f.vz);
  SnapshotInfo info = m.info(name, time, n, true, hull != nullptr);
  if (hull) {
    write_vectors("hull_contact_force", hull->fx, hull->fy, hull->fz);
    write_dataset(group.get(), "hull_translation", H5T_NATIVE_DOUBLE, {3}, hull->translation.data(), m.path);
    write_dataset(group.get(), "hull_rotation", H5T_NATIVE_DOUBLE, {3, 3}, hull->rotation.data(), m.path);
    write_dataset(group.get(), "hull_position", H5T_NATIVE_DOUBLE, {m.hull_vertices, 3}, hull->vertices.data(), m.path);
  }
  // Last: reopen() takes a snapshot with damage for a whole one.
  write_dataset(group.get(), "damage", H5T_NATIVE_DOUBLE, {n}, f.damage.data(), m.path);

  m.snapshots.push_back(std::move(info));
  flush();
  m.write_xdmf();
}

void ResultsFile::write_hull_mesh(std::span<const double> vertices, std::span<const std::int64_t> triangles,
                                  const std::array<double, 3>& centre_of_mass) {
  Impl& m = impl();
  if (vertices.empty() || vertices.size() % 3 != 0 || triangles.empty() || triangles.size() % 3 != 0)
    throw std::invalid_argument("ResultsFile: a hull mesh needs 3 coordinates per vertex and 3 indices per triangle (got " +
                                std::to_string(vertices.size()) + " and " + std::to_string(triangles.size()) + ")");
  const std::size_t v = vertices.size() / 3;
  for (const std::int64_t k : triangles)
    if (k < 0 || static_cast<std::size_t>(k) >= v)
      throw std::invalid_argument("ResultsFile: hull triangle index " + std::to_string(k) + " outside the " + std::to_string(v) +
                                  " vertices");
  if (h5_exists(m.file.get(), "hull", m.path)) throw std::invalid_argument("ResultsFile: /hull written twice");
  const H5Handle group = open_or_create_group(m.file.get(), "hull", m.path);
  write_dataset(group.get(), "vertices", H5T_NATIVE_DOUBLE, {v, 3}, vertices.data(), m.path);
  write_dataset(group.get(), "triangles", H5T_NATIVE_INT64, {triangles.size() / 3, 3}, triangles.data(), m.path);
  write_dataset(group.get(), "centre_of_mass", H5T_NATIVE_DOUBLE, {3}, centre_of_mass.data(), m.path);
  m.hull_vertices = v;
  m.hull_triangles = triangles.size() / 3;
}

bool ResultsFile::has_hull_mesh() { return impl().hull_vertices > 0; }

void ResultsFile::set_attribute(const std::string& name, double value) {
  check_name(name, "attribute");
  write_attribute(impl().file.get(), name, value, impl().path);
}

void ResultsFile::set_attribute(const std::string& name, const std::string& value) {
  check_name(name, "attribute");
  write_attribute(impl().file.get(), name, value, impl().path);
}

void ResultsFile::flush() {
  Impl& m = impl();
  for (auto& [name, t] : m.tables) m.write_pending(t);
  h5_check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), "H5Fflush", m.path);
}

void ResultsFile::close() {
  if (!impl_) return;
  // Take ownership first: whatever fails below, the handles are released and close() is done.
  std::unique_ptr<Impl> m = std::move(impl_);
  std::exception_ptr first_error;
  const auto attempt = [&first_error](auto&& f) {
    try {
      f();
    } catch (...) {
      if (!first_error) first_error = std::current_exception();
    }
  };
  attempt([&] {
    for (auto& [name, t] : m->tables) m->write_pending(t);
  });
  m->tables.clear();  // closes the datasets before the file
  attempt([&] {
    if (H5Fclose(m->file.release()) < 0) throw_h5_error("H5Fclose", m->path);
  });
  attempt([&] { m->write_xdmf(); });  // the .xdmf is still useful if only the last history block was lost
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace periship::io
