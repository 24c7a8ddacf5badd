#pragma once
// Grid of cells (side >= search radius) over a point cloud, so that a point's neighbours
// within the radius lie in its own cell and the 26 around it (paper section 4.4).
//
// The grid's bucket count is bounded by the number of points: where the cloud's box would
// need more cells than that, the grid is folded, cell k of an axis sharing a bucket with
// cells k + F, k + 2F, ... (the vertical first, down to 8 layers, then the horizontal). Late
// in a ship run the bow drives floes 10 m under the waterline and spreads them sideways; the
// unfolded box of contact-sized cells then held 2.3 million cells for 51,200 points, and
// allocating and summing them made a build of the ice-ice pair list about 17x slower than at
// the start (127-143 against 7-8 ms, docs/performance.md). A folded bucket also holds points of far cells; they are
// visited too and fail the caller's distance test, so the answer does not change.
#include <cstdint>
#include <span>
#include <vector>

namespace periship::peri {

class CellList {
 public:
  CellList(std::span<const double> x, std::span<const double> y, std::span<const double> z,
           double cell_side);

  // Calls visit(j) once for every point j in the buckets of the 27 cells around (px, py, pz)
  // (a superset of the points of those cells), in a fixed order that depends only on the
  // positions (ascending point index within a bucket), so results are deterministic.
  template <class Visit>
  void for_each_candidate(double px, double py, double pz, Visit visit) const {
    long b[3][3];
    int nb[3];
    const double p[3] = {px, py, pz};
    for (int a = 0; a < 3; ++a) nb[a] = around(p[a], a, b[a]);
    for (int k = 0; k < nb[2]; ++k)
      for (int j = 0; j < nb[1]; ++j)
        for (int i = 0; i < nb[0]; ++i) {
          const long cell = (b[2][k] * fold_[1] + b[1][j]) * fold_[0] + b[0][i];
          for (std::int32_t s = start_[cell]; s < start_[cell + 1]; ++s) visit(sorted_[s]);
        }
  }

  // Buckets held: at most max(8 n, 4096) for n points, however far the cloud spreads.
  std::size_t buckets() const { return start_.size() - 1; }

 private:
  // The bucket coordinate of value v along an axis: its cell, folded if the axis is.
  long bucket_coord(double v, int axis) const;
  // The distinct bucket coordinates of the cells c - 1, c, c + 1 along an axis around v;
  // returns how many (an unfolded axis drops cells outside the box, as the box's edge holds
  // no points beyond it).
  int around(double v, int axis, long out[3]) const;

  double side_;
  double origin_[3];
  long dims_[3];  // cells the box needs along each axis
  long fold_[3];  // buckets along each axis (= dims_ if not folded, else >= 3)
  std::vector<std::int32_t> start_;   // CSR offsets into sorted_, one per bucket (+1)
  std::vector<std::int32_t> sorted_;  // point indices grouped by bucket, ascending within one
};

}  // namespace periship::peri
