#pragma once
// STL hull files, ASCII and binary. Reading welds vertices with identical coordinates (STL
// stores every triangle's corners separately) and records each ASCII facet's line.
#include <filesystem>

#include "ship/hull_mesh.hpp"

namespace periship::ship {

// Binary when the size is exactly 84 + 50 n for the n in its header, ASCII otherwise.
// Throws MeshError naming the file (and line, for ASCII) when the file cannot be parsed.
// Does not validate the surface: call validate_mesh.
HullMesh read_stl(const std::filesystem::path& path);
void write_stl_ascii(const HullMesh& mesh, const std::filesystem::path& path);
void write_stl_binary(const HullMesh& mesh, const std::filesystem::path& path);

}  // namespace periship::ship
