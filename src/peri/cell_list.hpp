#pragma once
// Grid of cells (side >= search radius) over a point cloud, so that a point's neighbours
// within the radius lie in its own cell and the 26 around it (paper section 4.4).
//
// The grid's bucket count is bounded by the number of points: where the cloud's box would
// need more cells than that (late in a ship run the bow drives floes far under and aside:
// docs/performance.md), the grid is folded, cell k of an axis sharing a bucket with cells
// k + F, k + 2F, ... (the vertical first, down to 8 layers, then the horizontal). A folded
// bucket also holds points of far cells; they are visited too and fail the caller's distance
// test, so the answer does not change.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace periship::peri {

class CellList {
 public:
  CellList(std::span<const double> x, std::span<const double> y, std::span<const double> z, double cell_side) {
    build(x, y, z, cell_side);
  }
  CellList() = default;
  // (Re)builds the grid over these points, keeping the arrays' memory (fresh megabyte arrays
  // would cost their page faults at every build).
  void build(std::span<const double> x, std::span<const double> y, std::span<const double> z, double cell_side);

  // Calls visit(j) once for every point j in the buckets of the 27 cells around (px, py, pz)
  // (a superset of the points of those cells), in a fixed order that depends only on the
  // positions (ascending point index within a bucket), so results are deterministic.
  template <class Visit>
  void for_each_candidate(double px, double py, double pz, Visit visit) const {
    for_each_candidate_range(px, py, pz, [&](std::int32_t first, std::int32_t last) {
      for (std::int32_t s = first; s < last; ++s) visit(sorted_[s]);
    });
  }

  // The same candidates as ranges [first, last) of sorted(): the buckets of the three cells
  // along x of one row are adjacent in sorted() (x is the fastest bucket coordinate), so the
  // 27 cells are at most 9 ranges (18 where the x axis folds), and a caller holding the
  // points' data in sorted() order reads each range contiguously.
  template <class Visit>
  void for_each_candidate_range(double px, double py, double pz, Visit visit) const {
    long b[3][3];
    int nb[3];
    const double p[3] = {px, py, pz};
    for (int a = 0; a < 3; ++a) nb[a] = around(p[a], a, b[a]);
    for (int k = 0; k < nb[2]; ++k)
      for (int j = 0; j < nb[1]; ++j) {
        const long row = (b[2][k] * fold_[1] + b[1][j]) * fold_[0];
        for (int i = 0; i < nb[0];) {  // runs of consecutive x buckets
          const long lo = b[0][i];
          long hi = lo;
          for (++i; i < nb[0] && b[0][i] == hi + 1; ++i) ++hi;
          visit(start_[row + lo], start_[row + hi + 1]);
        }
      }
  }

  // Point indices grouped by bucket (ascending within one): the order of the ranges above.
  std::span<const std::int32_t> sorted() const { return sorted_; }

  // Buckets held: at most max(8 n, 4096) for n points, however far the cloud spreads.
  std::size_t buckets() const { return start_.empty() ? 0 : start_.size() - 1; }

 private:
  // The cell of v along an axis, saturated far outside any real box (a NaN gives cell 0).
  long cell_of(double v, int axis) const {
    const double c = std::floor((v - origin_[axis]) / side_);
    return c > -1e15 && c < 1e15 ? static_cast<long>(c) : 0;
  }
  // Cell c folded into [0, fold).
  static long folded(long c, long fold) {
    const long r = c % fold;
    return r < 0 ? r + fold : r;
  }
  // The bucket coordinate of value v along an axis: its cell, folded if the axis is.
  long bucket_coord(double v, int axis) const {
    const long c = cell_of(v, axis);
    return fold_[axis] == dims_[axis] ? std::clamp(c, 0L, dims_[axis] - 1) : folded(c, fold_[axis]);
  }
  // The distinct bucket coordinates of the cells c - 1, c, c + 1 along an axis around v, in
  // ascending cell order; returns how many (an unfolded axis drops cells outside the box, as
  // the box's edge holds no points beyond it). Inline: it runs three times per query.
  int around(double v, int axis, long out[3]) const {
    const long c = cell_of(v, axis);
    const long dims = dims_[axis], fold = fold_[axis];
    if (fold == dims) {
      const long cc = std::clamp(c, 0L, dims - 1);
      int n = 0;
      if (cc > 0) out[n++] = cc - 1;
      out[n++] = cc;
      if (cc + 1 < dims) out[n++] = cc + 1;
      return n;
    }
    const long f = folded(c, fold);  // one division; the neighbours wrap (fold >= 3: distinct)
    out[0] = f == 0 ? fold - 1 : f - 1;
    out[1] = f;
    out[2] = f + 1 == fold ? 0 : f + 1;
    return 3;
  }

  double side_ = 1.0;
  double origin_[3] = {0, 0, 0};
  long dims_[3] = {1, 1, 1};             // cells the box needs along each axis
  long fold_[3] = {1, 1, 1};             // buckets along each axis (= dims_ if not folded, else >= 3)
  std::vector<std::int32_t> start_;      // CSR offsets into sorted_, one per bucket (+1)
  std::vector<std::int32_t> sorted_;     // point indices grouped by bucket, ascending within one
  std::vector<std::int32_t> bucket_of_;  // per point: its bucket (kept for the next build)
};

}  // namespace periship::peri
