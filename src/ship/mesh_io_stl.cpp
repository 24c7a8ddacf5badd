#include "ship/mesh_io_stl.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ship/mesh_limits.hpp"
#include "ship/mesh_validation.hpp"
#include "ship/mesh_weld.hpp"

namespace periship::ship {
namespace fs = std::filesystem;
namespace {

// True when the bytes hold only text: a binary STL's float32 records almost always hold a zero
// or another control byte, so this tells a binary file whose 80-byte header happens to start
// with "solid" (many exporters write that) from an ASCII one.
bool looks_like_text(const std::string& b) {
  for (const char ch : b) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 9 || (c > 13 && c < 32) || c == 127) return false;
  }
  return true;
}

std::uint32_t header_count(const std::string& b) {
  std::uint32_t n = 0;
  std::memcpy(&n, b.data() + 80, 4);
  return n;
}

HullMesh parse_binary(const std::string& b, const std::string& name) {
  const std::uint32_t n = header_count(b);
  const std::size_t expected = 84 + 50 * static_cast<std::size_t>(n);
  // Refused before anything is allocated: a corrupt count may claim billions of triangles.
  if (n > kMaxHullTriangles)
    throw MeshError(name + ": the binary STL header claims " + std::to_string(n) + " triangles; periship reads at most " +
                    std::to_string(kMaxHullTriangles) + " (a corrupt header, or a mesh far finer than a hull needs)");
  if (b.size() < expected)
    throw MeshError(name + ": truncated binary STL: its header says " + std::to_string(n) + " triangles (" +
                    std::to_string(expected) + " bytes), but the file has " + std::to_string(b.size()) + " bytes (" +
                    std::to_string((b.size() - 84) / 50) + " whole triangles)");
  if (b.size() > expected)
    throw MeshError(name + ": binary STL with " + std::to_string(b.size() - expected) + " bytes after its " + std::to_string(n) +
                    " triangles: the header's count is wrong or the file is damaged");
  HullMesh mesh;
  mesh.triangles.reserve(n);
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
  return mesh;
}

HullMesh parse_ascii(const std::string& text, const std::string& name) {
  HullMesh mesh;
  VertexWelder weld(mesh);
  std::istringstream in(text);
  std::string line;
  int line_no = 0, facet_line = 0;
  std::vector<Vec3> corners;
  bool in_facet = false, saw_solid = false, saw_end = false;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    auto fail = [&](const std::string& what) { return MeshError(name + ":" + std::to_string(line_no) + ": " + what); };
    if (word == "solid") {
      if (saw_solid && !saw_end) throw fail("a second 'solid' before 'endsolid'");
      saw_solid = true;
      saw_end = false;
      continue;
    }
    if (!saw_solid) throw fail("not an STL file: an ASCII STL starts with 'solid' (and a binary one has 84 + 50 n bytes)");
    if (saw_end) throw fail("'" + word + "' after 'endsolid'");
    if (word == "facet") {
      if (in_facet) throw fail("'facet' inside the facet of line " + std::to_string(facet_line) + " (missing 'endfacet')");
      if (mesh.triangles.size() >= kMaxHullTriangles)
        throw fail("more than " + std::to_string(kMaxHullTriangles) + " triangles; periship reads at most that many");
      in_facet = true;
      facet_line = line_no;
      corners.clear();
    } else if (word == "vertex") {
      if (!in_facet) throw fail("'vertex' outside a facet");
      if (corners.size() == 3) throw fail("a facet needs exactly 3 vertices, found a fourth");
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
      if (!in_facet) throw fail("'endfacet' without its 'facet'");
      if (corners.size() != 3) throw fail("a facet needs exactly 3 vertices, found " + std::to_string(corners.size()));
      mesh.triangles.push_back({weld.index(corners[0]), weld.index(corners[1]), weld.index(corners[2])});
      mesh.source_lines.push_back(facet_line);
      in_facet = false;
    } else if (word == "endsolid") {
      if (in_facet) throw fail("'endsolid' inside the facet of line " + std::to_string(facet_line) + " (missing 'endfacet')");
      saw_end = true;
    } else if (word != "outer" && word != "endloop") {
      throw fail("unexpected '" + word + "'");
    }
  }
  if (in_facet)
    throw MeshError(name + ":" + std::to_string(facet_line) + ": facet never closed (missing 'endfacet'): the file is truncated");
  if (!saw_solid) throw MeshError(name + ": holds no STL data (only blank lines)");
  if (!saw_end)
    throw MeshError(name + ":" + std::to_string(line_no) + ": the file ends without 'endsolid' after " +
                    std::to_string(mesh.triangles.size()) + " facets: it is truncated");
  return mesh;
}

}  // namespace

std::string read_hull_file_bytes(const fs::path& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw MeshError(path.string() + ": cannot read the file (" + ec.message() + ")");
  if (size == 0) throw MeshError(path.filename().string() + ": the file is empty");
  if (size > kMaxHullFileBytes)
    throw MeshError(path.filename().string() + ": " + std::to_string(size) + " bytes; periship reads hull files of at most " +
                    std::to_string(kMaxHullFileBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError(path.string() + ": cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw MeshError(path.string() + ": cannot read the file (I/O error)");
  return ss.str();
}

HullMesh parse_stl(const std::string& b, const std::string& name) {
  if (b.empty()) throw MeshError(name + ": the file is empty");
  // Binary: the exact size for the header's count, or any file that is not text (then a size
  // that does not match is reported as truncation, not as a puzzling ASCII error).
  if (b.size() >= 84 && (b.size() == 84 + 50 * static_cast<std::size_t>(header_count(b)) || !looks_like_text(b)))
    return parse_binary(b, name);
  if (b.size() < 84 && !looks_like_text(b))
    throw MeshError(name + ": truncated binary STL: " + std::to_string(b.size()) + " bytes, less than its 84-byte header");
  return parse_ascii(b, name);
}

HullMesh read_stl(const fs::path& path) { return parse_stl(read_hull_file_bytes(path), path.filename().string()); }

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
