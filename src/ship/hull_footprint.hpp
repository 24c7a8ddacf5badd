#pragma once
// Where the hull is near enough to wake a sleeping floe: the part of the hull at
// the height of the ice, seen from above in the ship's body frame and grown by the
// activation distance, on a grid of square cells.
//
// Conservative by construction: a triangle marks every cell its xy bounding box touches if
// its height range meets the ice's slab grown by the distance, and the grid is grown by the
// distance plus a cell's diagonal. So a point within the distance of the hull (3-D) always
// tests near; some farther points do too, which only wakes a floe early.
#include <cmath>
#include <cstdint>
#include <vector>

#include "ship/hull_mesh.hpp"
#include "ship/hydrostatics.hpp"

namespace periship::ship {

class HullFootprint {
 public:
  // body_mesh: the hull in the body frame. z_low, z_high: the heights (body frame) the ice
  // can be at. distance: the activation distance, m; cell: the grid's cell size, m.
  HullFootprint(const ship::HullMesh& body_mesh, double z_low, double z_high, double distance, double cell);

  // Whether the world point (x, y, z) is near the hull at `pose` (world from body).
  bool near(const ship::Pose& pose, double x, double y, double z) const {
    const ship::Vec3 q = pose.rotation.transpose() * (ship::Vec3(x, y, z) - pose.translation);
    const long i = static_cast<long>(std::floor((q.x() - x0_) / cell_));
    const long j = static_cast<long>(std::floor((q.y() - y0_) / cell_));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return false;
    return near_[static_cast<std::size_t>(j * nx_ + i)] != 0;
  }

 private:
  double cell_;
  double x0_ = 0.0, y0_ = 0.0;
  long nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> near_;
};

}  // namespace periship::ship
