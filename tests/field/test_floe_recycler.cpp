// The field that never ends: a floe wholly behind the line comes back one period on, whole, at
// rest and in its built state, bit for bit; it waits while its new place is taken; one the bow
// carried forward skips the places already passed; a checkpoint puts the places back.
#include <gtest/gtest.h>

#include "field/floe_recycler.hpp"
#include "memory_state.hpp"
#include "peri/lattice.hpp"
#include "peri/measures.hpp"

using namespace periship;

namespace {

// Three floes 1 m x 1 m x 0.5 m (bodies 0-2) along x: [0, 1], [2, 3] and one at `third`.
peri::Solid three_floes(double third) {
  peri::Solid s;
  s.material.youngs_modulus = 1.8e7;
  peri::fill_box(s.points, peri::Box{{0, 0, 0}, {1, 1, 0.5}}, 0.25, 0);
  peri::fill_box(s.points, peri::Box{{2, 0, 0}, {3, 1, 0.5}}, 0.25, 1);
  peri::fill_box(s.points, peri::Box{{third, 0, 0}, {third + 1, 1, 0.5}}, 0.25, 2);
  s.build_bonds();
  return s;
}

// Floe 0 as the ship leaves it: broken, moving, displaced, with a bond's length reset (a wake).
void disturb(peri::Solid& s, const field::FloeRecycler& r) {
  peri::Particles& p = s.points;
  peri::Bonds& b = s.bonds;
  for (std::size_t i = r.first_point(0); i < r.last_point(0); ++i) {
    p.x[i] -= 0.3;
    p.z[i] += 0.01 * static_cast<double>(i);
    p.vx[i] = 0.4;
    p.fy[i] = 7.0;
    const std::int64_t k = b.of(i)[0];
    b.stiffness[k] = 0.0f;
    b.released_energy[i] = 1.5;
    b.set_length(b.of(i)[1], 0.3);
  }
}

}  // namespace

TEST(FloeRecycler, AFloeWhollyBehindComesBackOnePeriodOnAsBuiltAndAtRest) {
  peri::Solid s = three_floes(4.0);
  const peri::Solid built = s;
  field::FloeRecycler r(s, 0, 3, 6.0, 0.225);
  ASSERT_EQ(r.floes(), 3u);
  ASSERT_EQ(r.last_point(0) - r.first_point(0), 32u);  // 4 x 4 x 2 points
  disturb(s, r);
  // Floe 1 reaches past the line at 2.5 m: it stays. Floe 0 lies wholly behind it.
  const std::vector<std::size_t> ready = r.ready(s, 2.5, 5.5);
  ASSERT_EQ(ready, std::vector<std::size_t>{0});
  const std::uint64_t moves = s.active.sleeper_moves;
  const peri::Vec3 dropped = r.recycle(s, ready);
  // The force the next half kick would have given its 32 points: V f_y = 0.25^3 m^3 x 7 N/m^3 each.
  EXPECT_DOUBLE_EQ(dropped[1], 32 * 0.25 * 0.25 * 0.25 * 7.0);
  EXPECT_EQ(dropped[0], 0.0);
  for (std::size_t i = r.first_point(0); i < r.last_point(0); ++i) {
    EXPECT_EQ(s.points.x0[i], built.points.x0[i] + 6.0);  // exact: one addition
    EXPECT_EQ(s.points.x[i], s.points.x0[i]);
    EXPECT_EQ(s.points.z[i], built.points.z0[i]);
    EXPECT_EQ(s.points.vx[i], 0.0);
    EXPECT_EQ(s.points.fy[i], 0.0);
    EXPECT_EQ(s.bonds.released_energy[i], 0.0);
    EXPECT_GT(s.bonds.break_count[i], built.bonds.break_count[i]);
    for (const std::int64_t k : s.bonds.of(i)) {
      EXPECT_EQ(s.bonds.stiffness[k], built.bonds.stiffness[k]);
      EXPECT_EQ(s.bonds.inverse_length[k], built.bonds.inverse_length[k]);
    }
  }
  EXPECT_EQ(peri::broken_bond_fraction(s.bonds, s.initial_bonds), 0.0);
  EXPECT_GT(s.active.sleeper_moves, moves) << "the contact list must look at every point again";
  // The other floes are as they were.
  for (std::size_t i = r.first_point(1); i < s.points.size(); ++i) EXPECT_EQ(s.points.x[i], built.points.x[i]);
  EXPECT_EQ(r.recycled(), 1);
  EXPECT_EQ(r.waits(), 0);
  // Once more: the next place is a further period on.
  for (std::size_t i = r.first_point(0); i < r.last_point(0); ++i) s.points.x[i] -= 10.0;
  ASSERT_EQ(r.ready(s, 2.5, 5.5), std::vector<std::size_t>{0});
  r.recycle(s, {0});
  EXPECT_EQ(s.points.x0[r.first_point(0)], built.points.x0[r.first_point(0)] + 12.0);
}

TEST(FloeRecycler, AFloeWaitsWhileItsPlaceIsTakenOrNotAheadAndSkipsPlacesTheBowHasPassed) {
  // Floe 2's points start 0.15 m past floe 0's new ones (x up to 6.875 m): closer than the
  // clearance, 0.225 m.
  peri::Solid s = three_floes(6.9);
  field::FloeRecycler r(s, 0, 3, 6.0, 0.225);
  EXPECT_TRUE(r.ready(s, 1.5, 5.5).empty());
  EXPECT_EQ(r.waits(), 1);
  // 0.35 m away it is clear.
  for (std::size_t i = r.first_point(2); i < r.last_point(2); ++i) s.points.x[i] += 0.2;
  EXPECT_EQ(r.ready(s, 1.5, 5.5), std::vector<std::size_t>{0});
  // With the bow's line past 6 m, the place one period on is behind it: two periods, [12, 13].
  for (std::size_t i = r.first_point(2); i < r.last_point(2); ++i) s.points.x[i] += 10.0;
  const auto ready = r.ready(s, 1.5, 6.5);
  ASSERT_EQ(ready, std::vector<std::size_t>{0});
  const double built = s.points.x0[r.first_point(0)];
  r.recycle(s, ready);
  EXPECT_EQ(s.points.x0[r.first_point(0)], built + 12.0);
}

// Two floes behind the line whose new places lie 0.25 m apart, within a clearance of 0.3 m:
// the second waits for the first, placed at the same check, not for where the first was.
TEST(FloeRecycler, AFloePlacedAtACheckKeepsTheNextOneFromItsNewPlace) {
  peri::Solid s;
  s.material.youngs_modulus = 1.8e7;
  peri::fill_box(s.points, peri::Box{{0, 0, 0}, {1, 1, 0.5}}, 0.25, 0);
  peri::fill_box(s.points, peri::Box{{0, 1, 0}, {1, 2, 0.5}}, 0.25, 1);
  s.build_bonds();
  field::FloeRecycler r(s, 0, 2, 6.0, 0.3);
  EXPECT_EQ(r.ready(s, 1.5, 5.5), std::vector<std::size_t>{0});
  EXPECT_EQ(r.waits(), 1);
}

TEST(FloeRecycler, ACheckpointPutsTheMovedFloesReferencePositionsBack) {
  peri::Solid s = three_floes(4.0);
  field::FloeRecycler r(s, 0, 3, 6.0, 0.225);
  r.recycle(s, r.ready(s, 1.5, 5.5));
  test::MemoryState state;
  r.save(state);
  peri::Solid fresh = three_floes(4.0);
  field::FloeRecycler again(fresh, 0, 3, 6.0, 0.225);
  again.restore(state, fresh);
  EXPECT_EQ(fresh.points.x0, s.points.x0);
  EXPECT_EQ(again.recycled(), 1);
}
