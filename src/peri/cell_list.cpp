#include "peri/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace periship::peri {
void CellList::build(std::span<const double> x, std::span<const double> y, std::span<const double> z, double cell_side) {
  if (!(cell_side > 0.0)) throw std::invalid_argument("cell side must be > 0");
  side_ = cell_side * (1.0 + 1e-12);  // a hair wider: two points one side apart, rounded, stay in adjacent cells
  const std::size_t n = x.size();
  // 8 n buckets must fit the 32-bit bucket indices too.
  if (n >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 8))
    throw std::invalid_argument("cell list: too many points for 32-bit indices");
  const std::span<const double> c[3] = {x, y, z};
  double cells[3];
  for (int a = 0; a < 3; ++a) {
    // Branch-free, so it vectorises (minmax_element did not); NaNs are passed over.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const double v : c[a]) {
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
    if (!(lo <= hi)) lo = hi = 0.0;  // no points, or no number among them
    origin_[a] = lo;
    cells[a] = std::isfinite(hi - lo) ? std::min(std::floor((hi - lo) / side_) + 1.0, 1e15) : 1.0;
    dims_[a] = static_cast<long>(cells[a]);
    fold_[a] = dims_[a];
  }
  // At most 8 buckets a point (and 4096 for small clouds): fold the vertical down to 8
  // layers, then the two horizontal axes, the shorter one no further than the square root.
  const double budget = std::max(8.0 * static_cast<double>(n), 4096.0);
  if (cells[0] * cells[1] * cells[2] > budget) {
    fold_[2] = std::min(dims_[2], 8L);
    const double per_layer = budget / static_cast<double>(fold_[2]);
    if (cells[0] * cells[1] > per_layer) {
      const int s = cells[0] <= cells[1] ? 0 : 1, l = 1 - s;  // the shorter axis first
      fold_[s] = std::min(dims_[s], std::max(3L, static_cast<long>(std::sqrt(per_layer))));
      fold_[l] = std::min(dims_[l], std::max(3L, static_cast<long>(per_layer / static_cast<double>(fold_[s]))));
    }
  }
  const long buckets = fold_[0] * fold_[1] * fold_[2];
  bucket_of_.resize(n);
  // The buckets in parallel (three floors and divisions a point: most of a build); the
  // counting sort after it in order, so the grid is the same for any thread count.
  const auto points = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < points; ++i)
    bucket_of_[i] = static_cast<std::int32_t>((bucket_coord(z[i], 2) * fold_[1] + bucket_coord(y[i], 1)) * fold_[0] +
                                              bucket_coord(x[i], 0));
  // Counting sort in start_ itself: the counts at b, summed into each bucket's end; filling
  // from the last point down, start_[b] steps back through bucket b (so ascending point index
  // within a bucket) and ends at the bucket's start. No pass to shift the array afterwards:
  // the sort runs on one thread, and with up to 8 n buckets each pass over them counts.
  start_.assign(static_cast<std::size_t>(buckets) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start_[static_cast<std::size_t>(bucket_of_[i])];
  for (long b = 1; b <= buckets; ++b) start_[b] += start_[b - 1];
  sorted_.resize(n);
  for (std::size_t i = n; i-- > 0;) sorted_[--start_[static_cast<std::size_t>(bucket_of_[i])]] = static_cast<std::int32_t>(i);
}

}  // namespace periship::peri
