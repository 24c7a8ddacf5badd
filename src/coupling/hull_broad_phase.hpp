#pragma once
// Broad phase of the ship-ice contact: which ice points can touch the hull this step.
//
// HullContact's exact search transforms a point to the body frame, finds its cell in the
// triangle grid and returns at once when the cell is outside the grid or empty; on the paper's
// field that is over 90 % of the points. This filter makes the same decision for whole blocks
// of points in one vectorised pass, conservatively: it keeps every point whose cell holds
// triangles, judged from its own arithmetic, and, when the point is within a margin of 1e-6
// cells of a cell face (where the exact search's rounding may put it in the neighbour), every
// point next to such a cell. So a point it drops is one the exact search would have dropped;
// a kept point still gets the exact search. Points with a non-finite coordinate are kept, so
// the exact search sees them as before.
//
// Before that, whole blocks of 256 points (consecutive indices: pieces of one floe, close
// together) are dropped when the body-frame box around the block's points, grown by one cell,
// holds no cell with triangles: then no point of it could be kept. That needs only the
// block's bounds, so most of a field far from the hull costs one min/max pass.
#include <array>
#include <cstdint>
#include <vector>

#include "peri/particles.hpp"
#include "ship/hydrostatics.hpp"

namespace periship::coupling {

class HullBroadPhase {
 public:
  HullBroadPhase() = default;
  // The triangle grid: its corner (body frame), cell side, cells per axis, and the number of
  // triangles in each cell (x fastest).
  HullBroadPhase(const ship::Vec3& grid_min, double cell, const std::array<long, 3>& dims,
                 const std::vector<std::int64_t>& cell_start);

  // Appends to `kept`, in ascending order, the points of [first, last) that may touch the
  // hull at `pose` (body frame = pose.rotation^T (world - pose.translation)).
  void keep(const peri::Particles& p, std::int64_t first, std::int64_t last, const ship::Pose& pose,
            std::vector<std::int32_t>& kept) const;

 private:
  double min_[3] = {0, 0, 0};
  double inv_cell_ = 1.0;
  long dims_[3] = {1, 1, 1};
  // Per cell: bit 1 when it holds a triangle, bit 2 when it or one of its 26 neighbours does.
  std::vector<std::uint8_t> near_;
  // Summed-volume table of the cells holding triangles: entry (i, j, k) of a (dims + 1)^3
  // array counts them over cells [0, i) x [0, j) x [0, k), so any box of cells is 8 reads.
  std::vector<std::int32_t> holding_sum_;
  std::size_t sum_index(long i, long j, long k) const {
    return static_cast<std::size_t>((k * (dims_[1] + 1) + j) * (dims_[0] + 1) + i);
  }
  // Whether cells [lo, hi] (inclusive, per axis, clamped to the grid) hold any triangle.
  bool any_holds(const long lo[3], const long hi[3]) const;
  // Whether no point of x, y, z [first, first + len) can be kept (see above).
  bool block_far(const double* x, const double* y, const double* z, std::int64_t first, std::int64_t len,
                 const ship::Pose& pose) const;
};

}  // namespace periship::coupling
