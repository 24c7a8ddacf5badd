#include "ship/mesh_io_stl.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ship/mesh_validation.hpp"
#include "ship/mesh_weld.hpp"

namespace periship::ship {
namespace fs = std::filesystem;
namespace {

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError(path.string() + ": cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

HullMesh parse_binary(const std::string& b, const std::string& name) {
  std::uint32_t n = 0;
  std::memcpy(&n, b.data() + 80, 4);
  HullMesh mesh;
  VertexWelder weld(mesh);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = b.data() + 84 + 50 * static_cast<std::size_t>(t);
    std::array<int, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * c, 12);  // after the 12-byte facet normal
      const Vec3 p(xyz[0], xyz[1], xyz[2]);
      if (!p.allFinite())
        throw MeshError(name + ": triangle " + std::to_string(t) + " (binary record " + std::to_string(t) +
                        ") has a coordinate that is not a finite number");
      tri[c] = weld.index(p);
    }
    mesh.triangles.push_back(tri);
  }
  (void)name;
  return mesh;
}

HullMesh parse_ascii(const std::string& text, const std::string& name) {
  HullMesh mesh;
  VertexWelder weld(mesh);
  std::istringstream in(text);
  std::string line;
  int line_no = 0, facet_line = 0;
  std::vector<Vec3> corners;
  bool in_facet = false, saw_solid = false;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    auto fail = [&](const std::string& what) { return MeshError(name + ":" + std::to_string(line_no) + ": " + what); };
    if (word == "solid") { saw_solid = true; continue; }
    if (!saw_solid) throw fail("not an STL file: an ASCII STL starts with 'solid' (and a binary one has 84 + 50 n bytes)");
    if (word == "facet") { in_facet = true; facet_line = line_no; corners.clear(); }
    else if (word == "vertex") {
      if (!in_facet) throw fail("'vertex' outside a facet");
      std::string sx, sy, sz;
      if (!(ls >> sx >> sy >> sz)) throw fail("a vertex needs three coordinates");
      Vec3 p;
      const std::string* s[3] = {&sx, &sy, &sz};
      for (int c = 0; c < 3; ++c) {
        char* end = nullptr;
        p[c] = std::strtod(s[c]->c_str(), &end);
        if (*end != '\0') throw fail("'" + *s[c] + "' is not a number");
        if (!std::isfinite(p[c])) throw fail("coordinate '" + *s[c] + "' is not a finite number");
      }
      corners.push_back(p);
    } else if (word == "endfacet") {
      if (corners.size() != 3) throw fail("a facet needs exactly 3 vertices, found " + std::to_string(corners.size()));
      mesh.triangles.push_back({weld.index(corners[0]), weld.index(corners[1]), weld.index(corners[2])});
      mesh.source_lines.push_back(facet_line);
      in_facet = false;
    } else if (word == "outer" || word == "endloop" || word == "endsolid") {
    } else {
      throw fail("unexpected '" + word + "'");
    }
  }
  if (in_facet) throw MeshError(name + ":" + std::to_string(facet_line) + ": facet never closed (missing 'endfacet')");
  return mesh;
}

}  // namespace

HullMesh read_stl(const fs::path& path) {
  const std::string b = bytes_of(path);
  const std::string name = path.filename().string();
  if (b.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, b.data() + 80, 4);
    if (b.size() == 84 + 50 * static_cast<std::size_t>(n)) return parse_binary(b, name);
  }
  return parse_ascii(b, name);
}

void write_stl_ascii(const HullMesh& mesh, const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw MeshError(path.string() + ": cannot write the file");
  out.precision(17);
  out << "solid hull\n";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3 n = mesh.area_vector(t).normalized();
    out << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n outer loop\n";
    for (const int v : mesh.triangles[t])
      out << "  vertex " << mesh.vertices[v].x() << " " << mesh.vertices[v].y() << " " << mesh.vertices[v].z() << "\n";
    out << " endloop\nendfacet\n";
  }
  out << "endsolid hull\n";
}

void write_stl_binary(const HullMesh& mesh, const fs::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw MeshError(path.string() + ": cannot write the file");
  char header[80] = "periship hull (binary STL, float32 coordinates)";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    float rec[12];
    const Vec3 nrm = mesh.area_vector(t).normalized();
    for (int c = 0; c < 3; ++c) rec[c] = static_cast<float>(nrm[c]);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = static_cast<float>(mesh.vertices[mesh.triangles[t][k]][c]);
    out.write(reinterpret_cast<const char*>(rec), 48);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

}  // namespace periship::ship
