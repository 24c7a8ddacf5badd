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

// 17 significant digits so the time ParaView shows is the double that was written.
std::string number_text(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

void append_data_item(std::string& out, const std::string& dims, const char* number_type,
                      const std::string& ref) {
  out += "          <DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type +
         "\" Precision=\"8\" Format=\"HDF\">" + ref + "</DataItem>\n";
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
  for (const auto& s : snaps) {
    const std::string group = xml_escaped(s.group);
    const std::string name = xml_escaped(s.group.substr(s.group.find_last_of('/') + 1));
    const std::string n = std::to_string(s.points);
    out += "      <Grid Name=\"" + name + "\" GridType=\"Uniform\">\n";
    out += "        <Time Value=\"" + number_text(s.time) + "\"/>\n";
    out += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
           "\" NodesPerElement=\"1\"";
    if (s.connectivity.empty()) {
      out += "/>\n";
    } else {
      out += ">\n";
      append_data_item(out, n, "Int", file + ":" + xml_escaped(s.connectivity));
      out += "        </Topology>\n";
    }
    out += "        <Geometry GeometryType=\"XYZ\">\n";
    append_data_item(out, n + " 3", "Float", file + ":" + group + "/position");
    out += "        </Geometry>\n";
    out += "        <Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">\n";
    append_data_item(out, n + " 3", "Float", file + ":" + group + "/displacement");
    out += "        </Attribute>\n";
    out += "        <Attribute Name=\"damage\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    append_data_item(out, n, "Float", file + ":" + group + "/damage");
    out += "        </Attribute>\n";
    out += "      </Grid>\n";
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
