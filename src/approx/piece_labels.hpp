#pragma once
// Pieces of ice: the connected components of the intact bonds (a floe, or a fragment of one
// once cracks cut it through), as a label per point, the smallest point index of its piece.
#include <cstdint>
#include <vector>

#include "peri/bonds.hpp"

namespace periship::approx {

// From scratch: union-find with path halving over every intact bond.
std::vector<std::int32_t> pieces_of(const peri::Bonds& b);

// The same labels, kept up to date as bonds break. Bonds never mend (waking a floe resets
// lengths, not stiffnesses), so a piece can only split, and only a piece holding a point
// whose break count moved can have split. Those pieces alone are searched again; the rest
// keep their labels. A decision of the sleeping floes then costs the cracked floes' bonds,
// not all the bonds of the field.
class PieceLabels {
 public:
  PieceLabels() = default;
  explicit PieceLabels(const peri::Bonds& b) { reset(b); }
  // Labels from scratch (also after a checkpoint restores the bonds).
  void reset(const peri::Bonds& b);
  // Brings the labels up to date with b's intact bonds and returns them. Bonds without break
  // counts are searched in full every time.
  const std::vector<std::int32_t>& update(const peri::Bonds& b);
  const std::vector<std::int32_t>& labels() const { return label_; }
  // Points searched again by the last update (a measure of its cost).
  std::size_t last_searched() const { return last_searched_; }

 private:
  std::vector<std::int32_t> label_;
  std::vector<std::uint32_t> seen_;  // each point's break count at the last update
  std::size_t last_searched_ = 0;
};

}  // namespace periship::approx
