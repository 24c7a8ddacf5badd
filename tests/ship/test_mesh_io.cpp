// Hull files: a round trip of the parametric hull through STL (ASCII and binary) and OBJ keeps
// its hydrostatics, and broken files are refused with a message that says what and where.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mesh_error_of.hpp"
#include "ship/hydrostatics.hpp"
#include "ship/mesh_io_obj.hpp"
#include "ship/mesh_io_stl.hpp"
#include "ship/mesh_validation.hpp"
#include "ship/parametric_hull.hpp"
#include "tolerance.hpp"
#include "temp_files.hpp"

using namespace periship::ship;
using periship::test::near_rel;
namespace fs = std::filesystem;

namespace {

fs::path temp(const std::string& name) { return periship::test::temp_path("periship_mesh_", name); }

Hydrostatics level(const HullMesh& m, double draft) {
  Pose p;
  p.translation = Vec3(0, 0, -draft);
  return hydrostatics(m, p);
}

std::string error_of(const fs::path& file) { return periship::test::mesh_error_of(file); }

// A unit tetrahedron, outward, as OBJ text, with `faces` replacing its face lines.
std::string tetra_obj(const std::string& faces) { return "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n" + faces; }
const std::string kGoodFaces = "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = temp(name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(MeshIo, RoundTripKeepsHydrostatics) {
  const ContainerHullParams p = ContainerHullParams::table1(4.3671, 0.05);
  const HullMesh hull = container_hull(p);
  const Hydrostatics ref = level(hull, p.draft);
  write_stl_ascii(hull, temp("hull_ascii.stl"));
  write_stl_binary(hull, temp("hull_binary.stl"));
  write_obj(hull, temp("hull.obj"));
  struct Case {
    HullMesh mesh;
    double tol;
  };
  // ASCII and OBJ carry 17 digits, which give each double back exactly: measured 0; 1e-14
  // allows a different order of the sums only. Binary STL stores float32 (6e-8 relative per
  // coordinate): measured 2.6e-7 at most (the LCB, a small difference of coordinates of ~2 m); 1e-6.
  const Case cases[] = {{read_stl(temp("hull_ascii.stl")), 1e-14},
                        {read_stl(temp("hull_binary.stl")), 1e-6},
                        {read_obj(temp("hull.obj")), 1e-14}};
  for (const Case& c : cases) {
    ASSERT_NO_THROW(validate_mesh(c.mesh, "round trip"));
    EXPECT_EQ(c.mesh.triangles.size(), hull.triangles.size());
    EXPECT_EQ(c.mesh.vertices.size(), hull.vertices.size());  // STL corners welded back
    const Hydrostatics h = level(c.mesh, p.draft);
    EXPECT_TRUE(near_rel(h.volume, ref.volume, c.tol));
    EXPECT_TRUE(near_rel(h.centre_of_buoyancy.x(), ref.centre_of_buoyancy.x(), c.tol));
    EXPECT_TRUE(near_rel(h.centre_of_buoyancy.z(), ref.centre_of_buoyancy.z(), c.tol));
    EXPECT_TRUE(near_rel(h.waterplane_area, ref.waterplane_area, c.tol));
    EXPECT_TRUE(near_rel(h.wetted_area, ref.wetted_area, c.tol));
  }
}

TEST(MeshIo, GoodTetrahedronIsAccepted) { EXPECT_EQ(error_of(write("good.obj", tetra_obj(kGoodFaces))), "(no MeshError)"); }

TEST(MeshIo, HoleIsReported) {
  // A square pyramid (base in two triangles) with one side missing.
  const std::string e = error_of(write("hole.obj",
                                       "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                                       "f 1 3 2\nf 1 4 3\nf 1 2 5\nf 2 3 5\nf 3 4 5\n"));
  EXPECT_NE(e.find("hole.obj:"), std::string::npos) << e;
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
}

TEST(MeshIo, FlippedTriangleIsReportedWithItsLine) {
  // The fourth face (line 8) runs its edges the wrong way.
  const std::string e = error_of(write("flip.obj", tetra_obj("f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 3 4\n")));
  EXPECT_NE(e.find("flip.obj:8: triangle 3"), std::string::npos) << e;
  EXPECT_NE(e.find("not consistently oriented"), std::string::npos) << e;
}

TEST(MeshIo, InwardNormalsAreReported) {
  const std::string e = error_of(write("inward.obj", tetra_obj("f 1 2 3\nf 1 4 2\nf 2 4 3\nf 1 3 4\n")));
  EXPECT_NE(e.find("normals point inwards"), std::string::npos) << e;
}

TEST(MeshIo, DegenerateTriangleIsReported) {
  // A fifth vertex on the edge 1-2 makes a zero-area sliver.
  const std::string e = error_of(write("degenerate.obj",
                                       "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0.5 0 0\n"
                                       "f 1 3 2\nf 1 5 4\nf 5 2 4\nf 2 3 4\nf 1 4 3\nf 1 2 5\n"));
  EXPECT_NE(e.find("degenerate.obj:11: triangle 5 is degenerate"), std::string::npos) << e;
}

TEST(MeshIo, NonFiniteAndMalformedNumbersAreReported) {
  EXPECT_NE(error_of(write("nan.obj", "v 0 0 0\nv nan 0 0\n")).find("nan.obj:2: coordinate 'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(write("bad.obj", "v 0 0 0\nv 1 x 0\n")).find("bad.obj:2: 'x' is not a number"), std::string::npos);
  EXPECT_NE(error_of(write("index.obj", tetra_obj("f 1 3 9\n"))).find("index.obj:5: face index 9 refers to a vertex not defined"),
            std::string::npos);
  const std::string stl =
      "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 inf\n  vertex 0 1 0\n "
      "endloop\nendfacet\nendsolid\n";
  EXPECT_NE(error_of(write("inf.stl", stl)).find("inf.stl:5: coordinate 'inf' is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(write("junk.stl", "hello\n")).find("junk.stl:1: not an STL file"), std::string::npos);
  const std::string two =
      "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n endloop\nendfacet\nendsolid\n";
  EXPECT_NE(error_of(write("two.stl", two)).find("two.stl:7: a facet needs exactly 3 vertices"), std::string::npos);
}

TEST(MeshIo, StlHoleNamesTheFacetLine) {
  // The container hull as ASCII STL without its last facet: the hole is reported with a line.
  HullMesh hull = container_hull(ContainerHullParams::table1(4.3671, 0.2));
  hull.triangles.pop_back();
  write_stl_ascii(hull, temp("holed.stl"));
  const std::string e = error_of(temp("holed.stl"));
  EXPECT_NE(e.find("holed.stl:"), std::string::npos) << e;
  EXPECT_NE(e.find("not closed (a hole)"), std::string::npos) << e;
}
