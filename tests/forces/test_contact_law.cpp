// The contact law against its closed form: the force is minus the derivative of the energy in
// the distance (central differences), on both sides of the cap, and friction never exceeds
// mu |f_n|, reaching it while sliding.
#include <gtest/gtest.h>

#include <cmath>

#include "forces/contact_law.hpp"
#include "tolerance.hpp"

using namespace periship;
using periship::test::near_rel;

namespace {

constexpr double kC = 5e12, kVi = 0.25 * 0.25 * 0.25, kVj = 0.2 * 0.2 * 0.2, kReach = 0.125;

// -dU/dr by central differences at distance r, h = 1e-6 of the reach.
double minus_dU_dr(const forces::ContactLaw& law, double r) {
  const double h = 1e-6 * kReach;
  auto u = [&](double at) { return law.energy(kVi, kVj, kReach, forces::ContactLaw::overlap(at, kReach)); };
  return -(u(r + h) - u(r - h)) / (2.0 * h);
}

}  // namespace

TEST(ContactLaw, TheForceIsMinusTheEnergysDerivativeInTheDistance) {
  const forces::ContactLaw ice{kC}, hull{kC, 0.0, 0.0, 2.0};  // uncapped, and capped as the hull's
  // U is quadratic (then linear) in r, so the central difference is exact but for rounding:
  // about 1e-16 U / h, below 1e-9 of the force at these overlaps; 1e-8 allows for it.
  for (const double r : {0.1, 0.06, 0.01, 1e-4})  // overlaps 0.2 to ~1, where both laws agree
    for (const forces::ContactLaw* law : {&ice, &hull})
      EXPECT_TRUE(near_rel(minus_dU_dr(*law, r), kVi * law->normal(forces::ContactLaw::overlap(r, kReach), kVj), 1e-8))
          << "r = " << r;
  // Inside the hull beyond one reach (overlap > 2): a constant force, c_sh * 2 * V_j.
  for (const double r : {-0.2, -0.13}) {
    EXPECT_EQ(hull.normal(forces::ContactLaw::overlap(r, kReach), kVj), kC * 2.0 * kVj);
    EXPECT_TRUE(near_rel(minus_dU_dr(hull, r), kVi * kC * 2.0 * kVj, 1e-8)) << "r = " << r;
  }
  // C^1 at the cap: the two branches meet (measured equal; 1e-15 is a rounding or two).
  const double below = hull.energy(kVi, kVj, kReach, 2.0), above = hull.energy(kVi, kVj, kReach, std::nextafter(2.0, 3.0));
  EXPECT_TRUE(near_rel(above, below, 1e-15));
  EXPECT_TRUE(near_rel(below, 0.5 * kC * kVi * kVj * kReach * 4.0, 1e-15));
}

TEST(ContactLaw, FrictionStaysWithinMuTimesTheNormalForceAndReachesItWhileSliding) {
  forces::ContactLaw law{kC, 0.3};
  const double fn = law.normal(0.4, kVj);
  for (const double slip : {0.0, 1e-6, 5e-4, 1e-3, 2e-3, 0.1, 3.6, 50.0}) {
    const double ft = law.slip_factor(fn, slip) * slip;  // |f_t| = g |u_t|
    // At most mu |f_n|, but for the roundings of a division and a product (2.2e-16 relative).
    EXPECT_LE(ft, 0.3 * fn * (1.0 + 4e-16)) << "slip = " << slip;
    // Equal to it while sliding, mu |f_n| |u_t| / floor below the floor (the same in another
    // order: four roundings, 1e-15).
    if (slip >= forces::ContactLaw::kSlipFloor)
      EXPECT_TRUE(near_rel(ft, 0.3 * fn, 4e-16)) << "slip = " << slip;
    else
      EXPECT_TRUE(near_rel(ft, 0.3 * fn * slip / forces::ContactLaw::kSlipFloor, 1e-15)) << "slip = " << slip;
  }
}
