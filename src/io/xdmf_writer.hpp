#pragma once
// The XDMF 3 "light data" that lets ParaView (Xdmf3 reader) animate the particle snapshots
// stored in results.h5. Pure text generation; the heavy data stays in the HDF5 file.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace periship::io {

struct SnapshotInfo {
  std::string group;  // HDF5 group of the snapshot, e.g. "/snapshots/000003"
  double time = 0.0;
  std::size_t points = 0;
  // HDF5 path of an int64 dataset holding 0..points-1. Optional, but ParaView's Xdmf3 reader
  // builds no cells (so draws nothing) for a Polyvertex topology without connectivity.
  std::string connectivity;
  bool velocity = false;  // <group>/velocity is there (none in the results.h5 of older builds)
  // A ship's hull beside the points (hull_vertices > 0): <group>/hull_position (V x 3) with
  // the triangles of /hull/triangles (T x 3), and <group>/hull_contact_force on the points.
  std::size_t hull_vertices = 0, hull_triangles = 0;
};

// A temporal collection with one grid per snapshot: a Uniform Polyvertex grid, geometry from
// <group>/position (N x 3), node attributes displacement and velocity (vectors) and damage
// (scalar); with a hull, a Spatial collection of that grid ("ice", with the vector
// hull_contact_force too) and a Uniform Triangle grid of the hull at its pose ("hull").
// `h5_file_name` is written as given: pass a name relative to the .xdmf file's folder.
std::string xdmf_for_snapshots(const std::string& h5_file_name, const std::vector<SnapshotInfo>& snaps);

// Writes xdmf_for_snapshots(...) to `xdmf_path` atomically (see write_text_file_atomically).
void write_xdmf_for_snapshots(const std::filesystem::path& xdmf_path, const std::string& h5_file_name,
                              const std::vector<SnapshotInfo>& snaps);

}  // namespace periship::io
