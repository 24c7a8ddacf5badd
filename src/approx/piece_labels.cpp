#include "approx/piece_labels.hpp"

#include <algorithm>
#include <numeric>

namespace periship::approx {

std::vector<std::int32_t> pieces_of(const peri::Bonds& b) {
  const auto n = static_cast<std::int32_t>(b.points());
  std::vector<std::int32_t> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  // Both halves of each bond: an intact half joins, as in PieceLabels::update's search (the
  // bond loop breaks both halves in the same pass, so they agree unless a stretch sits on
  // the limit to the last bit).
  for (std::int32_t i = 0; i < n; ++i)
    for (const std::int64_t k : b.of(i)) {
      if (!b.intact(k)) continue;
      const std::int32_t ri = find(i), rj = find(b.neighbour[k]);
      if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);  // a root is its set's least index
    }
  for (std::int32_t i = 0; i < n; ++i) parent[i] = find(i);
  return parent;
}

void PieceLabels::reset(const peri::Bonds& b) {
  label_ = pieces_of(b);
  seen_ = b.break_count;
  last_searched_ = label_.size();
}

const std::vector<std::int32_t>& PieceLabels::update(const peri::Bonds& b) {
  const std::size_t n = b.points();
  if (label_.size() != n || b.break_count.size() != n || seen_.size() != n) {
    reset(b);
    return label_;
  }
  // The pieces that may have split: those with a point whose bonds broke since the last update.
  std::vector<std::uint8_t> cracked(n, 0);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i)
    if (b.break_count[i] != seen_[i]) {
      cracked[static_cast<std::size_t>(label_[i])] = 1;
      seen_[i] = b.break_count[i];
      any = true;
    }
  last_searched_ = 0;
  if (!any) return label_;
  // Their points, unlabelled; an intact bond never leaves its old piece, so a search from each
  // unlabelled point in ascending order finds a new piece, and its start is the least index.
  std::vector<std::int32_t> stack;
  for (std::size_t i = 0; i < n; ++i)
    if (cracked[static_cast<std::size_t>(label_[i])]) {
      label_[i] = -1;
      ++last_searched_;
    }
  for (std::size_t start = 0; start < n; ++start) {
    if (label_[start] >= 0) continue;
    const auto l = static_cast<std::int32_t>(start);
    label_[start] = l;
    stack.assign(1, l);
    while (!stack.empty()) {
      const std::int32_t i = stack.back();
      stack.pop_back();
      for (const std::int64_t k : b.of(i)) {
        const std::int32_t j = b.neighbour[k];
        if (label_[j] < 0 && b.intact(k)) {
          label_[j] = l;
          stack.push_back(j);
        }
      }
    }
  }
  return label_;
}

}  // namespace periship::approx
