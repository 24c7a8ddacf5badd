#pragma once
// Uniform grid of cells (side >= search radius) over a point cloud, so that a point's
// neighbours within the radius lie in its own cell and the 26 around it (paper section 4.4).
#include <cstdint>
#include <span>
#include <vector>

namespace periship::peri {

class CellList {
 public:
  CellList(std::span<const double> x, std::span<const double> y, std::span<const double> z,
           double cell_side);

  // Calls visit(j) for every point j in the 27 cells around (px, py, pz), in ascending cell
  // order and, within a cell, ascending point index (so results are deterministic).
  template <class Visit>
  void for_each_candidate(double px, double py, double pz, Visit visit) const {
    const long ci = cell_coord(px, 0), cj = cell_coord(py, 1), ck = cell_coord(pz, 2);
    for (long k = std::max(ck - 1, 0L); k <= std::min(ck + 1, dims_[2] - 1); ++k)
      for (long j = std::max(cj - 1, 0L); j <= std::min(cj + 1, dims_[1] - 1); ++j)
        for (long i = std::max(ci - 1, 0L); i <= std::min(ci + 1, dims_[0] - 1); ++i) {
          const long cell = (k * dims_[1] + j) * dims_[0] + i;
          for (std::int64_t s = start_[cell]; s < start_[cell + 1]; ++s) visit(sorted_[s]);
        }
  }

 private:
  long cell_coord(double v, int axis) const {
    const long c = static_cast<long>((v - origin_[axis]) / side_);
    return std::min(std::max(c, 0L), dims_[axis] - 1);
  }
  double side_;
  double origin_[3];
  long dims_[3];
  std::vector<std::int64_t> start_;   // CSR offsets into sorted_, one per cell (+1)
  std::vector<std::int32_t> sorted_;  // point indices grouped by cell
};

}  // namespace periship::peri
