#include "ship/mesh_io_obj.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "ship/mesh_io_stl.hpp"
#include "ship/mesh_limits.hpp"
#include "ship/mesh_validation.hpp"

namespace periship::ship {
namespace fs = std::filesystem;

HullMesh read_obj(const fs::path& path) { return parse_obj(read_hull_file_bytes(path), path.filename().string()); }

HullMesh parse_obj(const std::string& text, const std::string& name) {
  if (text.empty()) throw MeshError(name + ": the file is empty");
  std::istringstream in(text);
  HullMesh mesh;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word) || word[0] == '#') continue;
    auto fail = [&](const std::string& what) { return MeshError(name + ":" + std::to_string(line_no) + ": " + what); };
    if (word == "v") {
      if (mesh.vertices.size() >= kMaxHullTriangles)
        throw fail("more than " + std::to_string(kMaxHullTriangles) + " vertices; periship reads at most that many");
      Vec3 p;
      for (int c = 0; c < 3; ++c) {
        std::string s;
        if (!(ls >> s)) throw fail("a vertex needs three coordinates");
        char* end = nullptr;
        p[c] = std::strtod(s.c_str(), &end);
        if (*end != '\0') throw fail("'" + s + "' is not a number");
        if (!std::isfinite(p[c])) throw fail("coordinate '" + s + "' is not a finite number");
      }
      mesh.vertices.push_back(p);
    } else if (word == "f") {
      std::vector<int> idx;
      std::string s;
      while (ls >> s) {
        char* end = nullptr;
        const long i = std::strtol(s.c_str(), &end, 10);  // "7/2/5" -> 7
        if (end == s.c_str() || (*end != '\0' && *end != '/') || i == 0) throw fail("bad face index '" + s + "'");
        const long n = static_cast<long>(mesh.vertices.size());
        const long zero_based = i > 0 ? i - 1 : n + i;  // negative: relative to the last vertex
        if (zero_based < 0 || zero_based >= n)
          throw fail("face index " + s + " refers to a vertex not defined before this line (" + std::to_string(n) + " so far)");
        idx.push_back(static_cast<int>(zero_based));
      }
      if (idx.size() < 3) throw fail("a face needs at least 3 vertices");
      if (mesh.triangles.size() + idx.size() - 2 > kMaxHullTriangles)
        throw fail("more than " + std::to_string(kMaxHullTriangles) + " triangles; periship reads at most that many");
      for (std::size_t k = 1; k + 1 < idx.size(); ++k) {
        mesh.triangles.push_back({idx[0], idx[k], idx[k + 1]});
        mesh.source_lines.push_back(line_no);
      }
    }
  }
  if (mesh.triangles.empty())
    throw MeshError(name + ": holds no face ('f' line)" + (mesh.vertices.empty() ? " and no vertex ('v' line)" : ""));
  return mesh;
}

void write_obj(const HullMesh& mesh, const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw MeshError(path.string() + ": cannot write the file");
  out.precision(17);
  out << "# periship hull\n";
  for (const Vec3& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

}  // namespace periship::ship
