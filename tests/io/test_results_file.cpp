#include "io/results_file.hpp"

#include "io/io_test_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>

namespace io = periship::io;
using io::test::read_doubles;
using io::test::ScratchDir;

namespace {

// Distinct, non-trivial values per row and column, so a misplaced row or column shows up.
std::array<double, 3> history_row(int i) { return {i * 1e-3, std::sin(0.01 * i) * 1e6, 1.0 / (i + 3)}; }

struct Points {
  std::vector<double> x, y, z, ux, uy, uz, damage, vx, vy, vz;
  io::SnapshotFields fields() const { return {x, y, z, ux, uy, uz, damage, vx, vy, vz}; }
};

Points make_points(std::size_t n, double shift) {
  Points p;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) + shift;
    p.x.push_back(s / 3.0);
    p.y.push_back(-s * 0.7);
    p.z.push_back(1e-9 * s);
    p.ux.push_back(0.1 * s);
    p.uy.push_back(-0.2 * s);
    p.uz.push_back(0.3 / (s + 1));
    p.damage.push_back(s / (static_cast<double>(n) + shift));
    p.vx.push_back(-2.5 * s);
    p.vy.push_back(s * s);
    p.vz.push_back(1.0 / (s + 2));
  }
  return p;
}

void expect_snapshot(hid_t file, const std::string& group, const Points& p, double time, std::int64_t step) {
  std::vector<hsize_t> dims;
  const auto pos = read_doubles(file, group + "/position", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{p.x.size(), 3}));
  const auto disp = read_doubles(file, group + "/displacement", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{p.x.size(), 3}));
  const auto vel = read_doubles(file, group + "/velocity", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{p.x.size(), 3}));
  const auto dmg = read_doubles(file, group + "/damage", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{p.x.size()}));
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    EXPECT_EQ(pos[3 * i], p.x[i]);
    EXPECT_EQ(pos[3 * i + 1], p.y[i]);
    EXPECT_EQ(pos[3 * i + 2], p.z[i]);
    EXPECT_EQ(disp[3 * i], p.ux[i]);
    EXPECT_EQ(disp[3 * i + 1], p.uy[i]);
    EXPECT_EQ(disp[3 * i + 2], p.uz[i]);
    EXPECT_EQ(vel[3 * i], p.vx[i]);
    EXPECT_EQ(vel[3 * i + 1], p.vy[i]);
    EXPECT_EQ(vel[3 * i + 2], p.vz[i]);
    EXPECT_EQ(dmg[i], p.damage[i]);
  }
  EXPECT_EQ(io::test::read_scalar_attribute<double>(file, group, "time", H5T_NATIVE_DOUBLE), time);
  EXPECT_EQ(io::test::read_scalar_attribute<std::int64_t>(file, group, "step", H5T_NATIVE_INT64), step);
}

}  // namespace

TEST(ResultsFile, HistorySnapshotsAndAttributesReadBackExactly) {
  ScratchDir dir;
  const auto h5 = dir / "results.h5";
  const Points a = make_points(7, 0.0), b = make_points(7, 0.5);
  const std::vector<int> body = {0, 0, 1, 1, 1, 2, 2};
  constexpr int kRows = 3000;  // almost three 1024-row chunks
  {
    io::ResultsFile f(h5);
    f.define_history("ice_force", {"t", "fx", "fy"});
    f.define_history("empty", {"only"});
    for (int i = 0; i < kRows; ++i) {
      const auto r = history_row(i);
      f.append_history("ice_force", r);
      if (i == 1500) f.write_snapshot(0.25, 1500, a.fields());
    }
    f.write_point_field_static("body", body);
    f.write_snapshot(0.5, 3000, b.fields());
    f.set_attribute("dt", 1e-7);
    f.set_attribute("case", std::string("ridge \"A\""));
    f.set_attribute("dt", 2e-7);  // replaces
  }
  const io::H5Handle file = io::test::open_readonly(h5);
  std::vector<hsize_t> dims;
  for (int c = 0; c < 3; ++c) {
    const char* names[] = {"t", "fx", "fy"};
    const auto col = read_doubles(file.get(), std::string("/history/ice_force/") + names[c], dims);
    ASSERT_EQ(dims, (std::vector<hsize_t>{kRows})) << names[c];
    for (int i = 0; i < kRows; ++i) ASSERT_EQ(col[i], history_row(i)[c]) << names[c] << " row " << i;
  }
  EXPECT_EQ(io::test::read_string_attribute(file.get(), "/history/ice_force", "columns"),
            (std::vector<std::string>{"t", "fx", "fy"}));
  EXPECT_TRUE(read_doubles(file.get(), "/history/empty/only", dims).empty());
  EXPECT_EQ(dims, (std::vector<hsize_t>{0}));

  expect_snapshot(file.get(), "/snapshots/000000", a, 0.25, 1500);
  expect_snapshot(file.get(), "/snapshots/000001", b, 0.5, 3000);
  EXPECT_EQ(io::test::read_dataset<int>(file.get(), "/points/body", H5T_NATIVE_INT, dims), body);
  EXPECT_EQ(io::test::read_dataset<std::int64_t>(file.get(), "/xdmf/polyvertex_7", H5T_NATIVE_INT64, dims),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6}));

  EXPECT_EQ(io::test::read_scalar_attribute<double>(file.get(), "/", "dt", H5T_NATIVE_DOUBLE), 2e-7);
  EXPECT_EQ(io::test::read_string_attribute(file.get(), "/", "case"), (std::vector<std::string>{"ridge \"A\""}));
}

TEST(ResultsFile, WritesXdmfBesideTheFile) {
  ScratchDir dir;
  const Points p = make_points(4, 0.0);
  {
    io::ResultsFile f(dir / "results.h5");
    f.write_snapshot(0.0, 0, p.fields());
    EXPECT_TRUE(std::filesystem::exists(dir / "results.xdmf"));  // already after a snapshot
    f.write_snapshot(1.0, 10, p.fields());
  }
  const std::string xdmf = io::test::read_text(dir / "results.xdmf");
  for (const char* s : {"results.h5:/snapshots/000000/position", "results.h5:/snapshots/000001/position",
                        "results.h5:/snapshots/000001/displacement", "results.h5:/snapshots/000001/damage",
                        "results.h5:/xdmf/polyvertex_4", "<Time Value=\"1\"/>", "NumberOfElements=\"4\""})
    EXPECT_NE(xdmf.find(s), std::string::npos) << s;
  EXPECT_FALSE(std::filesystem::exists(dir / "results.xdmf.tmp"));
}

TEST(ResultsFile, RefusesAnExistingFileAndNamesIt) {
  ScratchDir dir;
  const auto h5 = dir / "results.h5";
  { io::ResultsFile first(h5); }
  try {
    io::ResultsFile second(h5);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(h5.string()), std::string::npos) << e.what();
  }
  const auto missing = dir / "no_such_folder" / "results.h5";
  try {
    io::ResultsFile third(missing);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

TEST(ResultsFile, BadArgumentsThrow) {
  ScratchDir dir;
  io::ResultsFile f(dir / "results.h5");
  f.define_history("h", {"a", "b"});
  const std::array<double, 3> three{1, 2, 3};
  EXPECT_THROW(f.append_history("h", three), std::invalid_argument);
  EXPECT_THROW(f.append_history("nope", std::span(three).first(2)), std::invalid_argument);
  EXPECT_THROW(f.define_history("h", {"a"}), std::invalid_argument);
  EXPECT_THROW(f.define_history("x/y", {"a"}), std::invalid_argument);
  const std::vector<int> ids{1, 2};
  f.write_point_field_static("body", ids);
  EXPECT_THROW(f.write_point_field_static("body", ids), std::invalid_argument);
  Points p = make_points(3, 0.0);
  p.damage.pop_back();
  EXPECT_THROW(f.write_snapshot(0.0, 0, p.fields()), std::invalid_argument);
  f.close();
  EXPECT_THROW(f.flush(), std::logic_error);
}

TEST(ResultsFile, MillionAppendsAreBufferedAndComplete) {
  ScratchDir dir;
  constexpr int kRows = 1'000'000;
  {
    io::ResultsFile f(dir / "results.h5");
    f.define_history("h", {"i", "half"});
    for (int i = 0; i < kRows; ++i) {
      const std::array<double, 2> row{double(i), 0.5 * i};
      f.append_history("h", row);
    }
  }
  const io::H5Handle file = io::test::open_readonly(dir / "results.h5");
  std::vector<hsize_t> dims;
  const auto i_col = read_doubles(file.get(), "/history/h/i", dims);
  const auto half = read_doubles(file.get(), "/history/h/half", dims);
  ASSERT_EQ(i_col.size(), std::size_t(kRows));
  for (int i = 0; i < kRows; ++i) {
    ASSERT_EQ(i_col[i], double(i));
    ASSERT_EQ(half[i], 0.5 * i);
  }
}

// A run killed after flush(): the child writes, flushes, appends more rows that are never
// flushed, and leaves via _exit (no destructors, no H5Fclose). The file must open and hold
// exactly what was flushed.
TEST(ResultsFile, ReadableUpToLastFlushWhenNeverClosed) {
  ScratchDir dir;
  const auto h5 = dir / "results.h5";
  const Points p = make_points(5, 0.25);
  constexpr int kFlushed = 2500;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      auto* f = new io::ResultsFile(h5);  // leaked on purpose: its destructor must not run
      f->define_history("ice_force", {"t", "fx", "fy"});
      for (int i = 0; i < kFlushed; ++i) f->append_history("ice_force", history_row(i));
      f->write_snapshot(0.125, 42, p.fields());  // flushes
      for (int i = kFlushed; i < kFlushed + 100; ++i) f->append_history("ice_force", history_row(i));
      _exit(0);
    } catch (...) {
      _exit(1);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child failed";

  const io::H5Handle file = io::test::open_readonly(h5);
  std::vector<hsize_t> dims;
  const auto fx = read_doubles(file.get(), "/history/ice_force/fx", dims);
  ASSERT_EQ(fx.size(), std::size_t(kFlushed));
  for (int i = 0; i < kFlushed; ++i) ASSERT_EQ(fx[i], history_row(i)[1]) << "row " << i;
  expect_snapshot(file.get(), "/snapshots/000000", p, 0.125, 42);
  EXPECT_NE(io::test::read_text(dir / "results.xdmf").find("results.h5:/snapshots/000000/position"), std::string::npos);
}

// history_column reads back every row written and buffered, in order, also after a reopen and a
// truncate (what a resumed run's statistics are taken from).
TEST(ResultsFile, HistoryColumnReadsEveryRowSoFarAlsoAfterReopenAndTruncate) {
  ScratchDir dir;
  constexpr int kRows = 2500;  // two full chunks written and a partial one still buffered
  {
    io::ResultsFile f(dir / "results.h5");
    f.define_history("h", {"t", "s", "r"});
    for (int i = 0; i < kRows; ++i) f.append_history("h", history_row(i));
    const std::vector<double> s = f.history_column("h", 1);
    ASSERT_EQ(s.size(), std::size_t(kRows));
    for (int i = 0; i < kRows; ++i) ASSERT_EQ(s[i], history_row(i)[1]) << i;
    EXPECT_THROW(f.history_column("h", 3), std::invalid_argument);
    EXPECT_THROW(f.history_column("nope", 0), std::invalid_argument);
  }
  io::ResultsFile f = io::ResultsFile::reopen(dir / "results.h5");
  f.define_history("h", {"t", "s", "r"});
  f.truncate({{"h", 1000}}, 0);
  f.append_history("h", history_row(7));
  const std::vector<double> r = f.history_column("h", 2);
  ASSERT_EQ(r.size(), 1001u);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(r[i], history_row(i)[2]) << i;
  EXPECT_EQ(r[1000], history_row(7)[2]);
}

namespace {

// A tetrahedron as the hull mesh, and a pose moving it.
struct Hull {
  std::vector<double> vertices{0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 0.5};
  std::vector<std::int64_t> triangles{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::array<double, 3> centre_of_mass{4.0, 0.0, 1.5};
};

struct HullAt {
  std::vector<double> world, fx, fy, fz;
  io::SnapshotHull hull;
  HullAt(const Hull& h, std::size_t points, double shift) {
    hull.translation = {10.0 + shift, -1.0, 0.25};
    hull.rotation = {0, -1, 0, 1, 0, 0, 0, 0, 1};  // a quarter turn about z
    for (std::size_t v = 0; v < h.vertices.size() / 3; ++v)
      for (int r = 0; r < 3; ++r) {
        double w = hull.translation[r];
        for (int c = 0; c < 3; ++c) w += hull.rotation[3 * r + c] * h.vertices[3 * v + c];
        world.push_back(w);
      }
    for (std::size_t i = 0; i < points; ++i) {
      fx.push_back(i == 1 ? -3.5e4 * (1 + shift) : 0.0);
      fy.push_back(i == 1 ? 120.0 : 0.0);
      fz.push_back(i == 1 ? 7.0 : 0.0);
    }
    hull.vertices = world;
    hull.fx = fx;
    hull.fy = fy;
    hull.fz = fz;
  }
};

}  // namespace

TEST(ResultsFile, TheHullMeshOnceAndItsPoseAndContactForcesPerSnapshotReadBackExactly) {
  ScratchDir dir;
  const Hull h;
  const Points p = make_points(4, 0.0);
  const HullAt a(h, 4, 0.0), b(h, 4, 0.5);
  {
    io::ResultsFile f(dir / "results.h5");
    EXPECT_FALSE(f.has_hull_mesh());
    EXPECT_THROW(f.write_snapshot(0.0, 0, p.fields(), &a.hull), std::invalid_argument);  // no mesh yet
    f.write_hull_mesh(h.vertices, h.triangles, h.centre_of_mass);
    EXPECT_TRUE(f.has_hull_mesh());
    EXPECT_THROW(f.write_hull_mesh(h.vertices, h.triangles, h.centre_of_mass), std::invalid_argument);
    f.write_snapshot(0.0, 0, p.fields(), &a.hull);
    f.write_snapshot(0.5, 20, p.fields(), &b.hull);
  }
  const io::H5Handle file = io::test::open_readonly(dir / "results.h5");
  std::vector<hsize_t> dims;
  EXPECT_EQ(read_doubles(file.get(), "/hull/vertices", dims), h.vertices);
  EXPECT_EQ(dims, (std::vector<hsize_t>{4, 3}));
  EXPECT_EQ(io::test::read_dataset<std::int64_t>(file.get(), "/hull/triangles", H5T_NATIVE_INT64, dims), h.triangles);
  EXPECT_EQ(dims, (std::vector<hsize_t>{4, 3}));
  const std::vector<double> com = read_doubles(file.get(), "/hull/centre_of_mass", dims);
  EXPECT_EQ(com, std::vector<double>(h.centre_of_mass.begin(), h.centre_of_mass.end()));
  for (const auto& [group, at] : {std::pair{"/snapshots/000000", &a}, std::pair{"/snapshots/000001", &b}}) {
    const std::string g = group;
    expect_snapshot(file.get(), g, p, g.back() == '0' ? 0.0 : 0.5, g.back() == '0' ? 0 : 20);
    EXPECT_EQ(read_doubles(file.get(), g + "/hull_position", dims), at->world);
    EXPECT_EQ(dims, (std::vector<hsize_t>{4, 3}));
    EXPECT_EQ(read_doubles(file.get(), g + "/hull_translation", dims),
              std::vector<double>(at->hull.translation.begin(), at->hull.translation.end()));
    EXPECT_EQ(read_doubles(file.get(), g + "/hull_rotation", dims),
              std::vector<double>(at->hull.rotation.begin(), at->hull.rotation.end()));
    EXPECT_EQ(dims, (std::vector<hsize_t>{3, 3}));
    const std::vector<double> force = read_doubles(file.get(), g + "/hull_contact_force", dims);
    ASSERT_EQ(dims, (std::vector<hsize_t>{4, 3}));
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(force[3 * i], at->fx[i]);
      EXPECT_EQ(force[3 * i + 1], at->fy[i]);
      EXPECT_EQ(force[3 * i + 2], at->fz[i]);
    }
  }
  const std::string xdmf = io::test::read_text(dir / "results.xdmf");
  for (const char* s : {"CollectionType=\"Spatial\"", "results.h5:/hull/triangles", "results.h5:/snapshots/000001/hull_position",
                        "results.h5:/snapshots/000001/hull_contact_force", "results.h5:/snapshots/000001/velocity",
                        "<Topology TopologyType=\"Triangle\" NumberOfElements=\"4\">"})
    EXPECT_NE(xdmf.find(s), std::string::npos) << s;
}

// A reopened file (a resumed run) knows the hull and which snapshots have it: truncating
// to the first snapshot rewrites results.xdmf as it was after that snapshot.
TEST(ResultsFile, AReopenedFileKeepsTheHullInResultsXdmfAndTruncatesItsSnapshots) {
  ScratchDir dir;
  const Hull h;
  const Points p = make_points(4, 0.0);
  const HullAt a(h, 4, 0.0), b(h, 4, 0.5);
  std::string after_first;
  {
    io::ResultsFile f(dir / "results.h5");
    f.write_hull_mesh(h.vertices, h.triangles, h.centre_of_mass);
    f.write_snapshot(0.0, 0, p.fields(), &a.hull);
    after_first = io::test::read_text(dir / "results.xdmf");
    f.write_snapshot(0.5, 20, p.fields(), &b.hull);
  }
  io::ResultsFile f = io::ResultsFile::reopen(dir / "results.h5");
  EXPECT_TRUE(f.has_hull_mesh());
  EXPECT_THROW(f.write_hull_mesh(h.vertices, h.triangles, h.centre_of_mass), std::invalid_argument);
  f.truncate({}, 1);
  EXPECT_EQ(io::test::read_text(dir / "results.xdmf"), after_first);
  f.write_snapshot(0.5, 20, p.fields(), &b.hull);
  f.close();
  const io::H5Handle file = io::test::open_readonly(dir / "results.h5");
  std::vector<hsize_t> dims;
  EXPECT_EQ(read_doubles(file.get(), "/snapshots/000001/hull_position", dims), b.world);
}

TEST(ResultsFile, ABadHullThrows) {
  ScratchDir dir;
  io::ResultsFile f(dir / "results.h5");
  const Hull h;
  const std::vector<std::int64_t> outside{0, 1, 4};
  EXPECT_THROW(f.write_hull_mesh(h.vertices, outside, h.centre_of_mass), std::invalid_argument);
  EXPECT_THROW(f.write_hull_mesh(std::span(h.vertices).first(10), h.triangles, h.centre_of_mass), std::invalid_argument);
  EXPECT_FALSE(f.has_hull_mesh());
  f.write_hull_mesh(h.vertices, h.triangles, h.centre_of_mass);
  const Points p = make_points(4, 0.0);
  HullAt a(h, 4, 0.0);
  a.hull.vertices = std::span(a.world).first(9);  // three vertices of four
  EXPECT_THROW(f.write_snapshot(0.0, 0, p.fields(), &a.hull), std::invalid_argument);
  HullAt b(h, 3, 0.0);  // forces for three points of four
  EXPECT_THROW(f.write_snapshot(0.0, 0, p.fields(), &b.hull), std::invalid_argument);
  Points no_velocity = make_points(4, 0.0);
  no_velocity.vz.clear();
  EXPECT_THROW(f.write_snapshot(0.0, 0, no_velocity.fields()), std::invalid_argument);
}
