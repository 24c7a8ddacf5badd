// The memory report's figures come from the components' own byte counts: against the sizes
// of their arrays, counted by hand.
#include <gtest/gtest.h>

#include "peri/solid.hpp"
#include "peri/lattice.hpp"

using namespace periship::peri;

TEST(MemoryBytes, PointsAndBondsCountEveryArrayTheyHold) {
  Solid s;
  fill_box(s.points, Box{{0, 0, 0}, {1, 1, 0.5}}, 0.25, 0);
  s.build_bonds();
  const Particles& p = s.points;
  // 14 double arrays and one int32 array per point, at least; capacity may exceed the size.
  EXPECT_GE(p.bytes(), p.size() * (14 * sizeof(double) + sizeof(std::int32_t)));
  const Particles tight = p.without(std::vector<bool>(p.size(), false));  // a copy with capacities of its own
  std::size_t by_hand = 0;
  for (const auto* v : {&tight.x0, &tight.y0, &tight.z0, &tight.x, &tight.y, &tight.z, &tight.vx, &tight.vy, &tight.vz, &tight.fx,
                        &tight.fy, &tight.fz, &tight.volume, &tight.spacing})
    by_hand += v->capacity() * sizeof(double);
  by_hand += tight.body.capacity() * sizeof(std::int32_t);
  EXPECT_EQ(tight.bytes(), by_hand);
  const Bonds& b = s.bonds;
  // Per slot a neighbour, a length and a stiffness; per point a count, a released energy and a
  // break count; per slice a start: the least the bonds can hold.
  const std::size_t least = b.slots() * (sizeof(std::int32_t) + sizeof(double) + sizeof(BondStiffness)) +
                            b.points() * (sizeof(std::uint16_t) + sizeof(double) + sizeof(std::uint32_t)) +
                            static_cast<std::size_t>(b.slices() + 1) * sizeof(std::int64_t);
  EXPECT_GE(b.bytes(), least);
  EXPECT_LE(b.bytes(), 2 * least);  // vectors grown by doubling hold at most twice their size
}
