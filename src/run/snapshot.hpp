#pragma once
// One particle snapshot into results.h5: positions, displacements from the reference,
// velocities, damage, and with a ship its hull at its pose and the hull's contact force on
// each point.
#include <cstdint>
#include <span>
#include <vector>

#include "coupling/hull_contact.hpp"
#include "io/results_file.hpp"
#include "peri/solid.hpp"
#include "ship/hull_mesh.hpp"

namespace periship::run {

// The points' positions and velocities, one per point each.
struct PointMotion {
  std::span<const double> x, y, z, vx, vy, vz;
};

// The ship beside the ice at one time: its hull in the body frame (the frame the hull contact
// works in, origin at the centre of mass), the pose of that frame, and the contacts of the
// contact pass made at that pose (coupling::HullContact::contacts()).
struct ShipAtSnapshot {
  const ship::HullMesh* body_mesh = nullptr;       // borrowed from the ship, which outlives the run
  ship::Vec3 centre_of_mass = ship::Vec3::Zero();  // in the hull's own frame (the case's)
  ship::Pose pose;
  std::vector<coupling::HullContactPoint> contacts;
};

// The points with the given motion (e.g. a saved good state); with a ship, its hull too
// (the mesh goes into /hull with the first such snapshot).
void write_snapshot(io::ResultsFile& out, const peri::Solid& solid, const PointMotion& at, const ShipAtSnapshot* ship, double t,
                    std::int64_t step);
// The points as they are now.
inline void write_snapshot(io::ResultsFile& out, const peri::Solid& solid, const ShipAtSnapshot* ship, double t,
                           std::int64_t step) {
  const peri::Particles& p = solid.points;
  write_snapshot(out, solid, {p.x, p.y, p.z, p.vx, p.vy, p.vz}, ship, t, step);
}

// output.snapshots over a run of `steps` steps: the first at step 0 and the last at the end are
// written by the run itself; this says whether `step` holds one of the others, spread evenly
// (snapshot k of n at the step nearest k steps / (n - 1)).
inline bool interior_snapshot_at(std::int64_t step, std::int64_t steps, std::int64_t snapshots) {
  if (snapshots < 3 || step <= 0 || step >= steps) return false;
  const double per = static_cast<double>(steps) / static_cast<double>(snapshots - 1);
  const auto k = static_cast<std::int64_t>(static_cast<double>(step) / per + 0.5);
  return k >= 1 && k <= snapshots - 2 && step == static_cast<std::int64_t>(static_cast<double>(k) * per + 0.5);
}

}  // namespace periship::run
