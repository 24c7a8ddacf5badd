#include "peri/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace periship::peri {

CellList::CellList(std::span<const double> x, std::span<const double> y,
                   std::span<const double> z, double cell_side)
    : side_(cell_side) {
  if (!(cell_side > 0.0)) throw std::invalid_argument("cell side must be > 0");
  const std::size_t n = x.size();
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  if (n > 0) {
    const std::span<const double> c[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
      const auto [mn, mx] = std::minmax_element(c[a].begin(), c[a].end());
      lo[a] = *mn;
      hi[a] = *mx;
    }
  }
  for (int a = 0; a < 3; ++a) {
    origin_[a] = lo[a];
    const double cells = std::floor((hi[a] - lo[a]) / side_) + 1.0;
    if (cells > 1e6) throw std::invalid_argument("cell list: domain too large for the cell side");
    dims_[a] = static_cast<long>(cells);
  }
  const long ncell = dims_[0] * dims_[1] * dims_[2];
  std::vector<long> cell_of(n);
  std::vector<std::int64_t> count(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = (cell_coord(z[i], 2) * dims_[1] + cell_coord(y[i], 1)) * dims_[0] +
                 cell_coord(x[i], 0);
    ++count[cell_of[i] + 1];
  }
  for (long c = 0; c < ncell; ++c) count[c + 1] += count[c];
  start_ = count;
  sorted_.resize(n);
  // Counting sort: ascending point index within each cell.
  for (std::size_t i = 0; i < n; ++i) sorted_[count[cell_of[i]]++] = static_cast<std::int32_t>(i);
}

}  // namespace periship::peri
