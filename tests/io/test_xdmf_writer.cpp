#include "io/xdmf_writer.hpp"

#include "io/io_test_support.hpp"

#include <gtest/gtest.h>

namespace io = periship::io;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

}  // namespace

TEST(Xdmf, TemporalCollectionOfPolyvertexGrids) {
  const std::vector<io::SnapshotInfo> snaps = {
      {"/snapshots/000000", 0.0, 10, "/xdmf/polyvertex_10"},
      {"/snapshots/000001", 0.1, 10, "/xdmf/polyvertex_10"},
  };
  const std::string x = io::xdmf_for_snapshots("results.h5", snaps);
  EXPECT_NE(x.find("<Xdmf Version=\"3.0\""), std::string::npos);
  EXPECT_NE(x.find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(count(x, "GridType=\"Uniform\""), 2u);
  EXPECT_EQ(count(x, "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"10\" NodesPerElement=\"1\">"), 2u);
  EXPECT_EQ(count(x, "GeometryType=\"XYZ\""), 2u);
  EXPECT_NE(x.find("<Grid Name=\"000001\" GridType=\"Uniform\">"), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"0.10000000000000001\"/>"), std::string::npos);  // exact time
  EXPECT_NE(x.find("<DataItem Dimensions=\"10 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                   "results.h5:/snapshots/000001/position</DataItem>"),
            std::string::npos);
  EXPECT_NE(x.find("<DataItem Dimensions=\"10\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
                   "results.h5:/xdmf/polyvertex_10</DataItem>"),
            std::string::npos);
  EXPECT_NE(x.find("<Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">"), std::string::npos);
  EXPECT_NE(x.find("results.h5:/snapshots/000000/displacement"), std::string::npos);
  EXPECT_NE(x.find("<Attribute Name=\"damage\" AttributeType=\"Scalar\" Center=\"Node\">"), std::string::npos);
  EXPECT_NE(x.find("<DataItem Dimensions=\"10\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                   "results.h5:/snapshots/000000/damage</DataItem>"),
            std::string::npos);
  // Balanced elements (a cheap well-formedness check without an XML parser).
  EXPECT_EQ(count(x, "<Grid "), count(x, "</Grid>"));
  EXPECT_EQ(count(x, "<DataItem "), count(x, "</DataItem>"));
  EXPECT_EQ(count(x, "<Attribute "), count(x, "</Attribute>"));
}

TEST(Xdmf, NoConnectivityGivesSelfClosingTopologyAndNamesAreEscaped) {
  const std::string x = io::xdmf_for_snapshots("a&b.h5", {{"/snapshots/000000", 2.5, 3, ""}});
  EXPECT_NE(x.find("NodesPerElement=\"1\"/>"), std::string::npos);
  EXPECT_NE(x.find("a&amp;b.h5:/snapshots/000000/position"), std::string::npos);
  EXPECT_EQ(x.find("a&b.h5"), std::string::npos);
}

TEST(Xdmf, EmptyListIsStillAValidDocument) {
  const std::string x = io::xdmf_for_snapshots("results.h5", {});
  EXPECT_NE(x.find("CollectionType=\"Temporal\">\n    </Grid>"), std::string::npos);
  EXPECT_NE(x.find("</Xdmf>"), std::string::npos);
}

TEST(Xdmf, WrittenAtomically) {
  io::test::ScratchDir dir;
  io::write_xdmf_for_snapshots(dir / "results.xdmf", "results.h5", {{"/snapshots/000000", 0.0, 1, ""}});
  EXPECT_EQ(io::test::read_text(dir / "results.xdmf"), io::xdmf_for_snapshots("results.h5", {{"/snapshots/000000", 0.0, 1, ""}}));
  EXPECT_FALSE(std::filesystem::exists(dir / "results.xdmf.tmp"));
}

// With a hull each time step is a spatial collection of the ice points and the hull; the
// ice grid carries velocity and the hull's contact force beside displacement and damage.
TEST(Xdmf, WithAHullEachTimeStepIsASpatialCollectionOfTheIceAndTheHull) {
  io::SnapshotInfo s0{"/snapshots/000000", 0.0, 10, "/xdmf/polyvertex_10"},
      s1{"/snapshots/000001", 0.25, 10, "/xdmf/polyvertex_10"};
  for (io::SnapshotInfo* s : {&s0, &s1}) {
    s->velocity = true;
    s->hull_vertices = 7;
    s->hull_triangles = 12;
  }
  const std::string x = io::xdmf_for_snapshots("results.h5", {s0, s1});
  EXPECT_EQ(count(x, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count(x,
                  "<Grid Name=\"000001\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
                  "        <Time Value=\"0.25\"/>\n"
                  "        <Grid Name=\"ice\" GridType=\"Uniform\">\n"
                  "          <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"10\" NodesPerElement=\"1\">\n"),
            1u);
  EXPECT_EQ(count(x, "<Time "), 2u);  // one per time step, on the collection
  EXPECT_EQ(count(x, "<Grid Name=\"ice\" GridType=\"Uniform\">"), 2u);
  EXPECT_EQ(count(x, "<Grid Name=\"hull\" GridType=\"Uniform\">"), 2u);
  EXPECT_EQ(count(x,
                  "<Topology TopologyType=\"Triangle\" NumberOfElements=\"12\">\n"
                  "            <DataItem Dimensions=\"12 3\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
                  "results.h5:/hull/triangles</DataItem>"),
            2u);
  EXPECT_EQ(count(x,
                  "<DataItem Dimensions=\"7 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                  "results.h5:/snapshots/000001/hull_position</DataItem>"),
            1u);
  EXPECT_EQ(count(x,
                  "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
                  "            <DataItem Dimensions=\"10 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                  "results.h5:/snapshots/000000/velocity</DataItem>"),
            1u);
  EXPECT_EQ(count(x,
                  "<Attribute Name=\"hull_contact_force\" AttributeType=\"Vector\" Center=\"Node\">\n"
                  "            <DataItem Dimensions=\"10 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                  "results.h5:/snapshots/000001/hull_contact_force</DataItem>"),
            1u);
  EXPECT_EQ(count(x, "<Grid "), count(x, "</Grid>"));
  EXPECT_EQ(count(x, "<DataItem "), count(x, "</DataItem>"));
  EXPECT_EQ(count(x, "<Attribute "), count(x, "</Attribute>"));
  EXPECT_EQ(count(x, "<Topology "), count(x, "</Topology>"));
}

// Without a hull a time step stays one Uniform grid; velocity only where the snapshot has it.
TEST(Xdmf, WithoutAHullATimeStepStaysOnePointGrid) {
  io::SnapshotInfo s{"/snapshots/000000", 0.0, 3, "/xdmf/polyvertex_3"};
  EXPECT_EQ(count(io::xdmf_for_snapshots("results.h5", {s}), "velocity"), 0u);
  s.velocity = true;
  const std::string x = io::xdmf_for_snapshots("results.h5", {s});
  EXPECT_EQ(count(x, "<Grid Name=\"000000\" GridType=\"Uniform\">\n        <Time Value=\"0\"/>"), 1u);
  EXPECT_EQ(count(x, "results.h5:/snapshots/000000/velocity"), 1u);
  EXPECT_EQ(count(x, "Spatial"), 0u);
  EXPECT_EQ(count(x, "hull"), 0u);
}
