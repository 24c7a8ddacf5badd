#include "coupling/hull_broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periship::coupling {

using ship::Vec3;

namespace {

constexpr std::int32_t kOutside = -1;
constexpr std::int32_t kNotFinite = -2;
// Margin, in cells, between the filter's arithmetic and the exact search's (the same
// transform, rounded differently by at most ~1e-13 m on a 100 m hull, against 1-m cells).
constexpr double kMargin = 1e-6;
constexpr std::int64_t kBlock = 256;
// Cell flags: holds a triangle; is next to (or is) a cell that does.
constexpr std::uint8_t kHolds = 1, kNextToOne = 2;

}  // namespace

HullBroadPhase::HullBroadPhase(const ship::Vec3& grid_min, double cell, const std::array<long, 3>& dims,
                               const std::vector<std::int64_t>& cell_start)
    : inv_cell_(1.0 / cell) {
  for (int d = 0; d < 3; ++d) {
    min_[d] = grid_min[d];
    dims_[d] = dims[d];
  }
  near_.assign(static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]), 0);
  auto index = [&](long i, long j, long k) { return static_cast<std::size_t>((k * dims_[1] + j) * dims_[0] + i); };
  for (long k = 0; k < dims_[2]; ++k)
    for (long j = 0; j < dims_[1]; ++j)
      for (long i = 0; i < dims_[0]; ++i) {
        const std::size_t c = index(i, j, k);
        if (cell_start[c + 1] == cell_start[c]) continue;
        near_[c] |= kHolds;
        for (long c2 = std::max(k - 1, 0L); c2 <= std::min(k + 1, dims_[2] - 1); ++c2)
          for (long c1 = std::max(j - 1, 0L); c1 <= std::min(j + 1, dims_[1] - 1); ++c1)
            for (long c0 = std::max(i - 1, 0L); c0 <= std::min(i + 1, dims_[0] - 1); ++c0) near_[index(c0, c1, c2)] |= kNextToOne;
      }
  holding_sum_.assign(static_cast<std::size_t>((dims_[0] + 1) * (dims_[1] + 1) * (dims_[2] + 1)), 0);
  auto sum = [&](long i, long j, long k) -> std::int32_t& { return holding_sum_[sum_index(i, j, k)]; };
  for (long k = 1; k <= dims_[2]; ++k)
    for (long j = 1; j <= dims_[1]; ++j)
      for (long i = 1; i <= dims_[0]; ++i)
        sum(i, j, k) = static_cast<std::int32_t>((near_[index(i - 1, j - 1, k - 1)] & kHolds) != 0) + sum(i - 1, j, k) +
                       sum(i, j - 1, k) + sum(i, j, k - 1) - sum(i - 1, j - 1, k) - sum(i - 1, j, k - 1) - sum(i, j - 1, k - 1) +
                       sum(i - 1, j - 1, k - 1);
}

bool HullBroadPhase::any_holds(const long lo[3], const long hi[3]) const {
  long a[3], b[3];  // half-open [a, b) in table coordinates
  for (int d = 0; d < 3; ++d) {
    a[d] = std::clamp(lo[d], 0L, dims_[d]);
    b[d] = std::clamp(hi[d] + 1, 0L, dims_[d]);
    if (a[d] >= b[d]) return false;
  }
  auto sum = [&](long i, long j, long k) { return holding_sum_[sum_index(i, j, k)]; };
  return sum(b[0], b[1], b[2]) - sum(a[0], b[1], b[2]) - sum(b[0], a[1], b[2]) - sum(b[0], b[1], a[2]) + sum(a[0], a[1], b[2]) +
             sum(a[0], b[1], a[2]) + sum(b[0], a[1], a[2]) - sum(a[0], a[1], a[2]) >
         0;
}

bool HullBroadPhase::block_far(const double* x, const double* y, const double* z, std::int64_t first, std::int64_t len,
                               const ship::Pose& pose) const {
  // The block's world bounds, and whether a coordinate is NaN (it would pass the bounds by).
  double lo[3] = {x[first], y[first], z[first]}, hi[3] = {lo[0], lo[1], lo[2]};
  int nan = 0;
  for (std::int64_t k = first; k < first + len; ++k) {
    nan |= (x[k] != x[k]) | (y[k] != y[k]) | (z[k] != z[k]);
    lo[0] = x[k] < lo[0] ? x[k] : lo[0];
    hi[0] = x[k] > hi[0] ? x[k] : hi[0];
    lo[1] = y[k] < lo[1] ? y[k] : lo[1];
    hi[1] = y[k] > hi[1] ? y[k] : hi[1];
    lo[2] = z[k] < lo[2] ? z[k] : lo[2];
    hi[2] = z[k] > hi[2] ? z[k] : hi[2];
  }
  if (nan) return false;
  // Body-frame cell coordinates of the world box's eight corners: by linearity every point of
  // the box lies in their bounds (up to rounding, far inside the margin).
  constexpr double inf = std::numeric_limits<double>::infinity();
  double ulo[3] = {inf, inf, inf}, uhi[3] = {-inf, -inf, -inf};
  const Eigen::Matrix3d r = pose.rotation.transpose();
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 w((corner & 1 ? hi : lo)[0], (corner & 2 ? hi : lo)[1], (corner & 4 ? hi : lo)[2]);
    const Vec3 q = r * (w - pose.translation);
    for (int d = 0; d < 3; ++d) {
      const double u = (q[d] - min_[d]) * inv_cell_;
      ulo[d] = std::min(ulo[d], u);
      uhi[d] = std::max(uhi[d], u);
    }
  }
  long clo[3], chi[3];
  for (int d = 0; d < 3; ++d) {
    // Not finite (a NaN or infinite point, or a box beyond any real grid): leave it to the points.
    if (!(std::abs(ulo[d]) < 1e15 && std::abs(uhi[d]) < 1e15)) return false;
    // Grown by the margin, then by one cell: a kept point is in a cell holding triangles, or
    // within the margin of a face of a cell next to one.
    clo[d] = static_cast<long>(std::floor(ulo[d] - kMargin)) - 1;
    chi[d] = static_cast<long>(std::floor(uhi[d] + kMargin)) + 1;
  }
  return !any_holds(clo, chi);
}

void HullBroadPhase::keep(const peri::Particles& p, std::int64_t first, std::int64_t last, const ship::Pose& pose,
                          std::vector<std::int32_t>& kept) const {
  const Eigen::Matrix3d r = pose.rotation.transpose();
  const double r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2), r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2), r20 = r(2, 0),
               r21 = r(2, 1), r22 = r(2, 2);
  const double tx = pose.translation.x(), ty = pose.translation.y(), tz = pose.translation.z();
  const double inv = inv_cell_, m0 = min_[0], m1 = min_[1], m2 = min_[2];
  const double top0 = static_cast<double>(dims_[0]), top1 = static_cast<double>(dims_[1]), top2 = static_cast<double>(dims_[2]);
  const long d0 = dims_[0], d1 = dims_[1];
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  std::int32_t code[kBlock];
  for (std::int64_t b = first; b < last; b += kBlock) {
    const std::int64_t len = std::min(kBlock, last - b);
    if (block_far(x, y, z, b, len, pose)) continue;
      // Vectorised: the body-frame cell of each point, or why it has none.
#pragma omp simd
    for (std::int64_t k = 0; k < len; ++k) {
      const double wx = x[b + k] - tx, wy = y[b + k] - ty, wz = z[b + k] - tz;
      const double u0 = (r00 * wx + r01 * wy + r02 * wz - m0) * inv;
      const double u1 = (r10 * wx + r11 * wy + r12 * wz - m1) * inv;
      const double u2 = (r20 * wx + r21 * wy + r22 * wz - m2) * inv;
      // Clamped into the grid (a point within the margin of a face takes the face's cell);
      // NaN clamps to 0 and is flagged below.
      const double c0 = std::floor(u0 > 0.0 ? (u0 < top0 - 1.0 ? u0 : top0 - 1.0) : 0.0);
      const double c1 = std::floor(u1 > 0.0 ? (u1 < top1 - 1.0 ? u1 : top1 - 1.0) : 0.0);
      const double c2 = std::floor(u2 > 0.0 ? (u2 < top2 - 1.0 ? u2 : top2 - 1.0) : 0.0);
      // Bitwise | rather than ||: no branches, so the loop vectorises.
      const int nan = (u0 != u0) | (u1 != u1) | (u2 != u2);  // infinities are outside
      const int outside = (u0 < -kMargin) | (u0 >= top0 + kMargin) | (u1 < -kMargin) | (u1 >= top1 + kMargin) | (u2 < -kMargin) |
                          (u2 >= top2 + kMargin);
      // Within the margin of a cell face, the exact search may see the neighbouring cell.
      const double f0 = u0 - c0, f1 = u1 - c1, f2 = u2 - c2;
      const int edge = (f0 < kMargin) | (f0 > 1.0 - kMargin) | (f1 < kMargin) | (f1 > 1.0 - kMargin) | (f2 < kMargin) |
                       (f2 > 1.0 - kMargin);
      const int cell = static_cast<int>((c2 * static_cast<double>(d1) + c1) * static_cast<double>(d0) + c0);
      code[k] = nan ? kNotFinite : (outside ? kOutside : 2 * cell + edge);
    }
    for (std::int64_t k = 0; k < len; ++k)
      if (code[k] == kNotFinite ||
          (code[k] >= 0 && (near_[static_cast<std::size_t>(code[k] / 2)] & ((code[k] & 1) ? kNextToOne : kHolds))))
        kept.push_back(static_cast<std::int32_t>(b + k));
  }
}

}  // namespace periship::coupling
