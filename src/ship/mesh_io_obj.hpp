#pragma once
// Wavefront OBJ hull files: 'v x y z' and 'f a b c ...' (1-based or negative indices,
// a/b/c forms; polygons are split into a fan). Other records are ignored.
#include <filesystem>
#include <string>

#include "ship/hull_mesh.hpp"

namespace periship::ship {

// Throws MeshError naming the file and line (empty file, malformed or non-finite numbers,
// face indices to undefined vertices, more than kMaxHullTriangles triangles or vertices).
// Does not validate the surface.
HullMesh read_obj(const std::filesystem::path& path);
// The same from the file's text; `name` stands for the file in messages.
HullMesh parse_obj(const std::string& text, const std::string& name);
void write_obj(const HullMesh& mesh, const std::filesystem::path& path);

}  // namespace periship::ship
