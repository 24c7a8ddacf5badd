#pragma once
// A field that never ends: the floes a ship has left behind come back in ahead of it. A floe
// whose points all lie behind a line aft of the hull is put back whole, at rest and in its
// undeformed shape, one period (the channel's length) farther along x than where it last
// started. The channel's field so repeats along the track, with its concentration, floe areas
// and thickness, and the point count never changes: bonds, contact lists, history, snapshots
// and checkpoints keep their sizes, and a transit of any length costs the live points of one
// channel.
//
// Its new place is one period on from where it last started, or as many periods as put it
// wholly ahead of a line forward of the bow (a floe the bow carried forward). It waits, and is
// tried again at the next check, while a point of another floe (or of a floe placed at the
// same check) lies within `clearance` of that place: the front of the field may have been
// pushed on.
#include <cstdint>
#include <vector>

#include "peri/bonds.hpp"
#include "peri/lattice.hpp"
#include "peri/solid.hpp"
#include "peri/stage.hpp"

namespace periship::field {

class FloeRecycler {
 public:
  // floes: the bodies first_body .. first_body + floes - 1 of ice (one rubble field, each
  // floe's points consecutive); period: how far a floe moves each time, m (> 0); clearance:
  // the least distance from its new place to any other floe's point, m.
  FloeRecycler(const peri::Solid& ice, std::int32_t first_body, std::size_t floes, double period, double clearance);

  // The floes, by index, wholly at x < behind whose new place lies wholly at x > ahead and is
  // clear of the other floes' points now. The new place is one period on from the last, or as
  // many periods as put it ahead (a floe carried forward by the bow).
  std::vector<std::size_t> ready(const peri::Solid& ice, double behind, double ahead);
  // Puts each floe ready() returned in its new place: x0 and x there, at rest and free of
  // force, its bonds as built (stiffness and 1/L, nothing released), and bumps the solid's
  // break counts and sleeper moves so that caches of the bonds and the contact list look
  // again. Returns the sum of V f over the points, N: the force the next half kick would have
  // given them (the reactions of their last contacts stay in the other floes' forces), which
  // the caller books with the momentum the floes take out.
  peri::Vec3 recycle(peri::Solid& ice, const std::vector<std::size_t>& floes);

  std::size_t floes() const { return first_point_.size() - 1; }
  std::int32_t body(std::size_t floe) const { return first_body_ + static_cast<std::int32_t>(floe); }
  // The points of a floe: [first, last).
  std::size_t first_point(std::size_t floe) const { return first_point_[floe]; }
  std::size_t last_point(std::size_t floe) const { return first_point_[floe + 1]; }
  double period() const { return period_; }
  std::int64_t recycled() const { return recycled_; }  // floes put back so far
  std::int64_t waits() const { return waits_; }        // checks at which a floe behind the line had to wait

  // For checkpoints: how often each floe has been put back, and the counts; restore() puts
  // the reference positions back where those moves left them (the positions and bonds are the
  // integrator's and the bonds' own state).
  void save(peri::StateOut& out) const;
  void restore(const peri::StateIn& in, peri::Solid& ice);

 private:
  void place(peri::Solid& ice, std::size_t floe) const;  // x0 of the floe's points from its moves
  double built_x0(std::size_t point) const { return built_x0_[point - first_point_.front()]; }

  std::int32_t first_body_;
  double period_, clearance_;
  std::vector<std::size_t> first_point_;  // per floe, then the end
  std::vector<std::int64_t> moves_;       // per floe: times put back
  std::vector<double> built_x0_;          // per point of the field: x0 as built
  std::vector<double> built_lo_;          // per floe: its least x0 as built
  std::vector<std::int64_t> target_;      // per floe: the moves the last ready() gave it (0: not ready)
  // Per point of the field, its bonds as built, in b.of(i) order from bond_start_[i - first].
  std::vector<std::size_t> bond_start_;
  std::vector<peri::BondStiffness> built_stiffness_;
  std::vector<double> built_inverse_length_;
  std::int64_t recycled_ = 0, waits_ = 0;
};

}  // namespace periship::field
