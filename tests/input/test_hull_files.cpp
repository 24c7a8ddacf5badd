// Broken hull files, one test per kind: truncated, non-finite, not closed, inverted, empty and
// huge. Each is refused with a MeshError naming the file (and its line or triangle); through
// `periship check` the same files give exit code 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run/cli_support.hpp"
#include "ship/mesh_error_of.hpp"
#include "ship/mesh_io_obj.hpp"
#include "ship/mesh_io_stl.hpp"
#include "ship/mesh_limits.hpp"
#include "ship/mesh_validation.hpp"
#include "ship/wigley_hull.hpp"
#include "temp_files.hpp"

using namespace periship::ship;
namespace fs = std::filesystem;

namespace {

fs::path temp(const std::string& name) { return periship::test::temp_path("periship_hull_", name); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path p = temp(name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string error_of(const fs::path& file) { return periship::test::mesh_error_of(file); }
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const HullMesh& wigley() {
  static const HullMesh m = wigley_hull({1.0, 0.1, 0.0625, 0.09375, 0.05});
  return m;
}
std::string binary_wigley() {
  write_stl_binary(wigley(), temp("w.stl"));
  return slurp(temp("w.stl"));
}
std::string ascii_wigley() {
  write_stl_ascii(wigley(), temp("w_ascii.stl"));
  return slurp(temp("w_ascii.stl"));
}

}  // namespace

TEST(HullFiles, TruncatedBinaryStl) {
  std::string b = binary_wigley();
  const std::size_t n = wigley().triangles.size();
  b.resize(b.size() - 30);  // cut inside the last record
  std::string e = error_of(write("cut.stl", b));
  EXPECT_TRUE(has(e, "cut.stl: truncated binary STL: its header says " + std::to_string(n) + " triangles")) << e;
  EXPECT_TRUE(has(e, std::to_string(n - 1) + " whole triangles")) << e;
  // Many exporters start the binary header with "solid": still read as binary, not as text.
  std::memcpy(b.data(), "solid exported", 14);
  e = error_of(write("cut_solid.stl", b));
  EXPECT_TRUE(has(e, "truncated binary STL")) << e;
  // Cut inside the 84-byte header.
  e = error_of(write("header.stl", binary_wigley().substr(0, 60)));
  EXPECT_TRUE(has(e, "header.stl: truncated binary STL: 60 bytes")) << e;
}

TEST(HullFiles, TruncatedAsciiStl) {
  const std::string a = ascii_wigley();
  // Cut in the middle of a facet: the facet's line is named.
  std::string e = error_of(write("mid.stl", a.substr(0, a.find("endfacet", a.size() / 2))));
  EXPECT_TRUE(has(e, "mid.stl:")) << e;
  EXPECT_TRUE(has(e, "facet never closed (missing 'endfacet'): the file is truncated")) << e;
  // Cut in the middle of a vertex line.
  const std::size_t v = a.find("vertex", a.size() / 2);
  e = error_of(write("vertex.stl", a.substr(0, v + 12)));
  EXPECT_TRUE(has(e, "vertex.stl:")) << e;
  EXPECT_TRUE(has(e, "a vertex needs three coordinates") || has(e, "facet never closed")) << e;
  // Cut right after a facet: no 'endsolid'.
  const std::size_t end = a.find("endfacet\n", a.size() / 2) + 9;
  e = error_of(write("between.stl", a.substr(0, end)));
  EXPECT_TRUE(has(e, "the file ends without 'endsolid' after")) << e;
}

TEST(HullFiles, NonFiniteCoordinates) {
  std::string b = binary_wigley();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(b.data() + 84 + 50 * 7 + 12 + 4, &nan, 4);  // triangle 7, first corner, y
  std::string e = error_of(write("nan_b.stl", b));
  EXPECT_TRUE(has(e, "nan_b.stl: triangle 7 (binary record 7) has a coordinate that is not a finite number")) << e;
  const float huge = 3e38f;  // finite, but a float overflow in all but name
  b = binary_wigley();
  std::memcpy(b.data() + 84 + 12, &huge, 4);
  e = error_of(write("huge_b.stl", b));
  EXPECT_TRUE(has(e, "has a coordinate beyond 1e9 in magnitude")) << e;
  std::string a = ascii_wigley();
  a.replace(a.find("vertex ", a.size() / 2) + 7, 1, "inf ");
  e = error_of(write("inf_a.stl", a));
  EXPECT_TRUE(has(e, "coordinate 'inf")) << e;
  e = error_of(write("nan.obj", "v 0 0 0\nv 1 nan 0\n"));
  EXPECT_TRUE(has(e, "nan.obj:2: coordinate 'nan' is not a finite number")) << e;
}

TEST(HullFiles, NotClosed) {
  HullMesh m = wigley();
  m.triangles.erase(m.triangles.begin() + 10);  // one triangle missing
  write_obj(m, temp("hole.obj"));
  std::string e = error_of(temp("hole.obj"));
  EXPECT_TRUE(has(e, "hole.obj:")) << e;
  EXPECT_TRUE(has(e, "the surface is not closed (a hole)")) << e;
  write_stl_binary(m, temp("hole.stl"));
  e = error_of(temp("hole.stl"));
  EXPECT_TRUE(has(e, "hole.stl: triangle")) << e;
  EXPECT_TRUE(has(e, "not closed")) << e;
}

TEST(HullFiles, InvertedIsRefusedNotFlipped) {
  // Every triangle reversed: consistently oriented, closed, but inward. Refused (not flipped
  // silently): a file with inward normals was exported with the wrong handedness or mirrored,
  // and the user should know which.
  HullMesh m = wigley();
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  write_stl_ascii(m, temp("inward.stl"));
  const std::string e = error_of(temp("inward.stl"));
  EXPECT_TRUE(has(e, "inward.stl: the normals point inwards")) << e;
  EXPECT_TRUE(has(e, "reverse the vertex order of every triangle")) << e;
}

TEST(HullFiles, Empty) {
  EXPECT_TRUE(has(error_of(write("empty.stl", "")), "empty.stl: the file is empty"));
  EXPECT_TRUE(has(error_of(write("empty.obj", "")), "empty.obj: the file is empty"));
  EXPECT_TRUE(has(error_of(write("blank.stl", "\n  \n")), "blank.stl: holds no STL data"));
  EXPECT_TRUE(has(error_of(write("solid.stl", "solid x\nendsolid x\n")), "solid.stl: the mesh holds no triangle"));
  EXPECT_TRUE(has(error_of(write("comments.obj", "# nothing\nv 0 0 0\n")), "comments.obj: holds no face"));
  std::string zero(84, '\0');  // a binary header with a count of 0
  EXPECT_TRUE(has(error_of(write("zero.stl", zero)), "zero.stl: the mesh holds no triangle"));
}

TEST(HullFiles, HugeTriangleCountIsRefusedBeforeAllocating) {
  std::string b = binary_wigley();
  const std::uint32_t billions = 4'000'000'000u;
  std::memcpy(b.data() + 80, &billions, 4);
  const std::string e = error_of(write("huge.stl", b));
  EXPECT_TRUE(has(e, "huge.stl: the binary STL header claims 4000000000 triangles; periship reads at most 2000000")) << e;
  // A count within the limit that the file cannot hold is truncation.
  const std::uint32_t million = 1'000'000u;
  std::memcpy(b.data() + 80, &million, 4);
  EXPECT_TRUE(has(error_of(write("short.stl", b)), "truncated binary STL"));
  // The OBJ and ASCII readers stop at the same limit (checked as they go).
  static_assert(kMaxHullTriangles == 2'000'000);
}

TEST(HullFiles, StructureErrorsInAsciiStl) {
  const std::string nested = "solid t\nfacet normal 0 0 1\n outer loop\nfacet normal 0 0 1\n";
  EXPECT_TRUE(has(error_of(write("nested.stl", nested)), "nested.stl:4: 'facet' inside the facet of line 2"));
  const std::string four =
      "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n  vertex 1 1 0\n";
  EXPECT_TRUE(has(error_of(write("four.stl", four)), "four.stl:7: a facet needs exactly 3 vertices, found a fourth"));
  EXPECT_TRUE(has(error_of(write("after.stl", "solid t\nendsolid t\nfacet\n")), "after.stl:3: 'facet' after 'endsolid'"));
}

// Through the command line: the case names its hull key, the message the mesh file, exit 2.
TEST(HullFiles, CheckGivesExitCode2AndNamesTheKeyAndTheFile) {
  std::string b = binary_wigley();
  b.resize(b.size() - 50);
  const fs::path dir = temp("case_dir");
  fs::create_directories(dir);
  std::ofstream(dir / "hull.stl", std::ios::binary) << b;
  std::ofstream(dir / "case.yaml") << "name: hull\nship:\n  hull: {kind: file, path: hull.stl}\n  draft: 0.05 m\n  speed: 1 m/s\n"
                                      "solver: {end_time: 1 s}\n";
  const auto o = periship::test::run_periship("check " + (dir / "case.yaml").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_TRUE(has(o.output, "case.yaml:3: key 'ship.hull.path': bad hull mesh: hull.stl: truncated binary STL")) << o.output;
  // A file in millimetres without a scale.
  HullMesh mm = wigley();
  for (auto& v : mm.vertices) v *= 1e6;
  write_stl_binary(mm, dir / "hull_um.stl");
  std::ofstream(dir / "case_um.yaml")
      << "name: hull\nship:\n  hull: {kind: file, path: hull_um.stl}\n  draft: 0.05 m\n  speed: 1 m/s\n"
         "solver: {end_time: 1 s}\n";
  const auto u = periship::test::run_periship("check " + (dir / "case_um.yaml").string());
  EXPECT_EQ(u.exit_code, 2) << u.output;
  EXPECT_TRUE(has(u.output, "key 'ship.hull.scale': the hull is 1e+06 m long after scale 1")) << u.output;
}
