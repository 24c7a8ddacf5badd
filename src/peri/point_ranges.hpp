#pragma once
// Ranges [first, last) of consecutive point indices, and passes over them in parallel: how
// the passes that follow only the awake points (sleeping floes) visit them.
#include <omp.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace periship::peri {

using PointRanges = std::vector<std::pair<std::int32_t, std::int32_t>>;

// Ranges that together hold exactly the ascending list `sorted`, each at most max_length long.
inline PointRanges ranges_of(const std::vector<std::int32_t>& sorted, std::int32_t max_length) {
  PointRanges r;
  for (const std::int32_t i : sorted) {
    if (!r.empty() && r.back().second == i && i - r.back().first < max_length)
      r.back().second = i + 1;
    else
      r.emplace_back(i, i + 1);
  }
  return r;
}

// Calls pass(first, last) in parallel on each of `ranges`, or, when ranges is null, on
// [0, n) cut into one even share per thread.
template <class Pass>
void for_each_range(std::int64_t n, const PointRanges* ranges, Pass pass) {
  if (!ranges) {
    const int threads = omp_get_max_threads();
#pragma omp parallel for schedule(static)
    for (int t = 0; t < threads; ++t) pass(n * t / threads, n * (t + 1) / threads);
    return;
  }
  const auto count = static_cast<std::int64_t>(ranges->size());
#pragma omp parallel for schedule(static)
  for (std::int64_t r = 0; r < count; ++r) pass((*ranges)[r].first, (*ranges)[r].second);
}

}  // namespace periship::peri
