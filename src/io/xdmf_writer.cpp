#include "io/xdmf_writer.hpp"

#include "io/text_file.hpp"

#include <charconv>

namespace periship::io {

namespace {

// File and group names go inside XML text and attribute values.
std::string xml_escaped(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// <tag attributes>, a data item, </tag>.
void append_element(std::string& out, const std::string& indent, const std::string& tag, const std::string& attributes,
                    const std::string& dims, const char* number_type, const std::string& ref) {
  out += indent + "<" + tag + " " + attributes + ">\n";
  out += indent + "  <DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type + "\" Precision=\"8\" Format=\"HDF\">" +
         ref + "</DataItem>\n";
  out += indent + "</" + tag + ">\n";
}

void append_attribute(std::string& out, const std::string& indent, const char* name, bool vector, const std::string& n,
                      const std::string& ref) {
  const std::string type = vector ? "Vector" : "Scalar";
  append_element(out, indent, "Attribute", "Name=\"" + std::string(name) + "\" AttributeType=\"" + type + "\" Center=\"Node\"",
                 vector ? n + " 3" : n, "Float", ref);
}

// The ice points of one snapshot as a Uniform Polyvertex grid; `indent` is the grid's own.
void append_points_grid(std::string& out, const std::string& indent, const std::string& name, const std::string& time,
                        const std::string& file, const SnapshotInfo& s) {
  const std::string group = file + ":" + xml_escaped(s.group);
  const std::string in = indent + "  ";
  const std::string n = std::to_string(s.points);
  out += indent + "<Grid Name=\"" + name + "\" GridType=\"Uniform\">\n";
  if (!time.empty()) out += in + "<Time Value=\"" + time + "\"/>\n";
  const std::string topology = "TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\" NodesPerElement=\"1\"";
  if (s.connectivity.empty())
    out += in + "<Topology " + topology + "/>\n";
  else
    append_element(out, in, "Topology", topology, n, "Int", file + ":" + xml_escaped(s.connectivity));
  append_element(out, in, "Geometry", "GeometryType=\"XYZ\"", n + " 3", "Float", group + "/position");
  append_attribute(out, in, "displacement", true, n, group + "/displacement");
  if (s.velocity) append_attribute(out, in, "velocity", true, n, group + "/velocity");
  append_attribute(out, in, "damage", false, n, group + "/damage");
  if (s.hull_vertices > 0) append_attribute(out, in, "hull_contact_force", true, n, group + "/hull_contact_force");
  out += indent + "</Grid>\n";
}

// The hull at its pose in one snapshot as a Uniform Triangle grid.
void append_hull_grid(std::string& out, const std::string& indent, const std::string& file, const SnapshotInfo& s) {
  const std::string in = indent + "  ";
  const std::string t = std::to_string(s.hull_triangles);
  out += indent + "<Grid Name=\"hull\" GridType=\"Uniform\">\n";
  append_element(out, in, "Topology", "TopologyType=\"Triangle\" NumberOfElements=\"" + t + "\"", t + " 3", "Int",
                 file + ":/hull/triangles");
  append_element(out, in, "Geometry", "GeometryType=\"XYZ\"", std::to_string(s.hull_vertices) + " 3", "Float",
                 file + ":" + xml_escaped(s.group) + "/hull_position");
  out += indent + "</Grid>\n";
}

}  // namespace

std::string xdmf_for_snapshots(const std::string& h5_file_name, const std::vector<SnapshotInfo>& snaps) {
  const std::string file = xml_escaped(h5_file_name);
  std::string out =
      "<?xml version=\"1.0\" ?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const std::string indent = "      ";
  for (const auto& s : snaps) {
    const std::string name = xml_escaped(s.group.substr(s.group.find_last_of('/') + 1));
    // 17 significant digits so the time ParaView shows is the double that was written.
    char digits[32];
    const std::string time(digits, std::to_chars(digits, digits + sizeof digits, s.time, std::chars_format::general, 17).ptr);
    if (s.hull_vertices == 0) {
      append_points_grid(out, indent, name, time, file, s);
      continue;
    }
    // ParaView's Xdmf3ReaderT reads the two as the blocks "ice" and "hull", Xdmf3ReaderS as
    // two pieces of one dataset.
    out += indent + "<Grid Name=\"" + name + "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
    out += indent + "  <Time Value=\"" + time + "\"/>\n";
    append_points_grid(out, indent + "  ", "ice", "", file, s);
    append_hull_grid(out, indent + "  ", file, s);
    out += indent + "</Grid>\n";
  }
  out +=
      "    </Grid>\n"
      "  </Domain>\n"
      "</Xdmf>\n";
  return out;
}

void write_xdmf_for_snapshots(const std::filesystem::path& xdmf_path, const std::string& h5_file_name,
                              const std::vector<SnapshotInfo>& snaps) {
  write_text_file_atomically(xdmf_path, xdmf_for_snapshots(h5_file_name, snaps));
}

}  // namespace periship::io
