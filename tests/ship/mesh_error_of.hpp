#pragma once
// The MeshError a hull file gives when read (by its extension) and validated, or
// "(no MeshError)": for the tests of refused hull files.
#include <filesystem>
#include <string>

#include "ship/mesh_io_obj.hpp"
#include "ship/mesh_io_stl.hpp"
#include "ship/mesh_validation.hpp"

namespace periship::test {

inline std::string mesh_error_of(const std::filesystem::path& file) {
  try {
    const ship::HullMesh m = file.extension() == ".obj" ? ship::read_obj(file) : ship::read_stl(file);
    ship::validate_mesh(m, file.filename().string());
  } catch (const ship::MeshError& e) {
    return e.what();
  }
  return "(no MeshError)";
}

}  // namespace periship::test
