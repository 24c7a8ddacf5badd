// Which ice points a hull starts overlapping (coupling/hull_overlap): against the analytic
// answer for a box hull, on a lattice of points through and around it, at a pose that turns
// and moves the box; and the Wigley hull's overlapped volume against its displaced volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coupling/hull_overlap.hpp"
#include "coupling_support.hpp"
#include "ship/hydrostatics.hpp"
#include "ship/wigley_hull.hpp"

using namespace periship;
using ship::Vec3;

namespace {
// Distance from q to the box [0,a]x[0,b]x[0,c] (0 inside) and whether q is inside.
double box_distance(const Vec3& q, const Vec3& size, bool& inside) {
  Vec3 outside;
  for (int d = 0; d < 3; ++d) outside[d] = std::max({0.0, -q[d], q[d] - size[d]});
  inside = outside.isZero(0.0);
  return outside.norm();
}
}  // namespace

TEST(HullOverlap, MatchesTheAnalyticBoxOnAGridAtATurnedPose) {
  const Vec3 size(3.0, 2.0, 1.0);
  const ship::HullMesh box = test::box_hull(size.x(), size.y(), size.z());
  ship::Pose pose;
  pose.rotation = Eigen::AngleAxisd(0.3, Vec3(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  pose.translation = Vec3(1.0, -0.5, 0.25);
  const double clearance = 0.125, h = 0.0937;  // a spacing that puts no point on a face
  peri::Particles p;
  std::vector<bool> expected;
  for (double x = -1.0; x < 4.0; x += h)
    for (double y = -1.0; y < 3.0; y += h)
      for (double z = -1.0; z < 2.0; z += h) {
        const Vec3 body(x, y, z);
        bool inside = false;
        const double d = box_distance(body, size, inside);
        const Vec3 w = pose.apply(body);
        p.add(w.x(), w.y(), w.z(), h, 0);
        expected.push_back(inside || d < clearance);
      }
  const std::vector<bool> got = coupling::points_overlapping_hull(p, box, pose, clearance);
  ASSERT_EQ(got.size(), expected.size());
  std::size_t wrong = 0, overlapping = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    wrong += got[i] != expected[i];
    overlapping += expected[i];
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(overlapping, 1000u);  // measured 10848 of 76626 points: the test means something
}

TEST(HullOverlap, TheWigleyHullOverlapsItsOwnVolume) {
  // Points of a fine lattice inside the closed Wigley hull (clearance 0) fill its volume:
  // count x h^3 against the mesh volume, to the lattice's surface error: measured 2.0 %, 3 %
  // (1.5x; the lattice is fixed, so the figure is repeatable up to points on the surface).
  const ship::HullMesh hull = ship::wigley_hull({});
  const double h = 0.005;
  Vec3 lo = hull.vertices.front(), hi = lo;
  for (const Vec3& v : hull.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  peri::Particles p;
  for (double x = lo.x() + h / 2; x < hi.x(); x += h)
    for (double y = lo.y() + h / 2; y < hi.y(); y += h)
      for (double z = lo.z() + h / 2; z < hi.z(); z += h) p.add(x, y, z, h, 0);
  const auto inside = coupling::points_overlapping_hull(p, hull, ship::Pose{}, 0.0);
  const double volume = static_cast<double>(std::count(inside.begin(), inside.end(), true)) * h * h * h;
  EXPECT_NEAR(volume / ship::solid_properties(hull).volume, 1.0, 0.03);
}
