#pragma once
// Wavefront OBJ hull files: 'v x y z' and 'f a b c ...' (1-based or negative indices,
// a/b/c forms; polygons are split into a fan). Other records are ignored.
#include <filesystem>

#include "ship/hull_mesh.hpp"

namespace periship::ship {

// Throws MeshError naming the file and line. Does not validate the surface.
HullMesh read_obj(const std::filesystem::path& path);
void write_obj(const HullMesh& mesh, const std::filesystem::path& path);

}  // namespace periship::ship
