#pragma once
// STL hull files, ASCII and binary. Reading welds vertices with identical coordinates (STL
// stores every triangle's corners separately) and records each ASCII facet's line.
#include <filesystem>
#include <string>

#include "ship/hull_mesh.hpp"

namespace periship::ship {

// Binary when the size is exactly 84 + 50 n for the n in its header, or when the bytes are not
// text (then a size that does not match is truncation); ASCII otherwise. Throws MeshError naming
// the file (and line, for ASCII) when the file cannot be parsed: empty, truncated (a binary
// file shorter than its count, an ASCII one cut inside a facet or without 'endsolid'), a
// coordinate that is not a finite number, or more than kMaxHullTriangles (mesh_limits.hpp,
// checked before allocating). Does not validate the surface: call validate_mesh.
HullMesh read_stl(const std::filesystem::path& path);
// The same from the file's bytes; `name` stands for the file in messages.
HullMesh parse_stl(const std::string& bytes, const std::string& name);
// A hull file's bytes; MeshError if it is empty, larger than kMaxHullFileBytes or unreadable.
std::string read_hull_file_bytes(const std::filesystem::path& path);
void write_stl_ascii(const HullMesh& mesh, const std::filesystem::path& path);
void write_stl_binary(const HullMesh& mesh, const std::filesystem::path& path);

}  // namespace periship::ship
