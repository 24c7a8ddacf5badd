#pragma once
// Checks a hull mesh before it is used: finite coordinates, no degenerate triangles, a closed
// surface (every edge shared by exactly two triangles), consistent orientation (each shared
// edge run in opposite directions by its two triangles) and outward normals (positive volume).
#include <stdexcept>
#include <string>

#include "ship/hull_mesh.hpp"

namespace periship::ship {

// A broken mesh or mesh file. what() names the source, and where known the line, the
// triangle and the vertex: "hull.stl:40: triangle 12 has zero area (...)".
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws MeshError for the first problem found, in the order listed above. `source` names
// the mesh in messages (a file name, or "container hull").
void validate_mesh(const HullMesh& mesh, const std::string& source);

}  // namespace periship::ship
