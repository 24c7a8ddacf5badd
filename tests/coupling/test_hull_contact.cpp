// Ship-ice contact geometry and forces: closest points against brute force, no jump across
// edges, the force law of eq 23 (repulsive), equal and opposite wrench, thread independence.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coupling/hull_contact.hpp"
#include "thread_count.hpp"
#include "tolerance.hpp"

using namespace periship;
using periship::test::near_rel;
using ship::Vec3;

namespace {

// A closed box [0, a] x [0, b] x [0, c], outward counter-clockwise triangles.
ship::HullMesh box_mesh(double a, double b, double c) {
  ship::HullMesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) m.vertices.emplace_back(i * a, j * b, k * c);
  auto quad = [&](int p, int q, int r, int s) {
    m.triangles.push_back({p, q, r});
    m.triangles.push_back({p, r, s});
  };
  quad(0, 2, 3, 1);  // z = 0, normal -z
  quad(4, 5, 7, 6);  // z = c, normal +z
  quad(0, 1, 5, 4);  // y = 0, normal -y
  quad(2, 6, 7, 3);  // y = b, normal +y
  quad(0, 4, 6, 2);  // x = 0, normal -x
  quad(1, 3, 7, 5);  // x = a, normal +x
  return m;
}

constexpr double kC = 1e12, kDx = 0.25, kRho = 900.0;

peri::Particles one_point(const Vec3& at) {
  peri::Particles p;
  p.add(at.x(), at.y(), at.z(), kDx, 0);
  return p;
}

}  // namespace

TEST(HullContact, ClosestPointOnATriangleMatchesADenseSearch) {
  const Vec3 a(0, 0, 0), b(1, 0.1, 0), c(0.3, 0.9, 0.2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const double exact = (p - coupling::closest_point_on_triangle(p, a, b, c)).norm();
    double brute = 1e9;
    const int n = 400;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        brute = std::min(brute, (p - (a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n))).norm());
    EXPECT_LE(exact, brute + 1e-12);  // the exact minimum; 1e-12 for the round-off of two distances of up to 2.4 m
    // A priori: distance is 1-Lipschitz and each point of the triangle lies within 2.5e-3 of a
    // node of the grid (steps of 2.5e-3 along both edges); measured at most 1.8e-5
    EXPECT_NEAR(exact, brute, 3e-3);
  }
}

// Eq 23, repulsive: a point at distance s above the top face gets c_sh (1 - s/r_sh) V along +z.
TEST(HullContact, TheForceFollowsTheShortRangeLawAndTheShipTakesTheReaction) {
  coupling::HullContact contact(box_mesh(4, 2, 1), {}, kC, kDx, kRho);
  const double r = contact.contact_radius(), v = kDx * kDx * kDx;
  EXPECT_EQ(r, 0.125);
  for (const double s : {0.1, 0.05, -0.02}) {
    peri::Particles p = one_point(Vec3(1.3, 0.7, 1.0 + s));
    const ship::Pose pose;  // body frame = world
    const auto res = contact.add_forces(p, pose, Vec3::Zero(), Vec3::Zero());
    EXPECT_EQ(res.points_in_contact, 1u);
    // measured 3.3e-15 (1 - s/r rounds near s = r); 1e-12 for another machine's rounding of it
    EXPECT_TRUE(near_rel(p.fz[0], 5 * kC * (1 - s / r) * v, 1e-12)) << "s = " << s;
    // measured 0 (the face normal is exact here); 1e-9 allows a normal with rounding in it
    EXPECT_NEAR(p.fx[0], 0.0, 1e-9 * std::abs(p.fz[0]));
    // measured 0: one product, rounded once; 1e-14 is a few roundings
    EXPECT_TRUE(near_rel(res.on_ship.force.z(), -v * p.fz[0], 1e-14));
    // Torque about the centre of mass (the origin here) of the reaction at the point; measured
    // 0, 1e-12 for a cross product evaluated in another order.
    EXPECT_TRUE(near_rel(res.on_ship.torque.x(), 0.7 * res.on_ship.force.z(), 1e-12));
    EXPECT_TRUE(near_rel(res.on_ship.torque.y(), -1.3 * res.on_ship.force.z(), 1e-12));
  }
  peri::Particles far = one_point(Vec3(1.3, 0.7, 1.2));
  EXPECT_EQ(contact.add_forces(far, ship::Pose{}, Vec3::Zero(), Vec3::Zero()).points_in_contact, 0u);
  EXPECT_EQ(far.fz[0], 0.0);
}

// A point gliding over the top face across the diagonal between its two triangles, and round
// the box's convex edge at a constant distance, feels a force of constant size: no jump.
TEST(HullContact, NoJumpAcrossTriangleEdgesOrRoundAConvexEdge) {
  coupling::HullContact contact(box_mesh(4, 2, 1), {}, kC, kDx, kRho);
  const double s = 0.06;
  double reference = 0.0;
  for (int k = 0; k <= 100; ++k) {  // along y at x = 1: crosses the diagonal of the top face
    peri::Particles p = one_point(Vec3(1.0, 0.02 * k, 1.0 + s));
    contact.add_forces(p, ship::Pose{}, Vec3::Zero(), Vec3::Zero());
    if (k == 0) reference = p.fz[0];
    // measured 0 (both triangles give the same plane distance); 1e-12 for rounding
    EXPECT_TRUE(near_rel(std::hypot(p.fx[0], p.fy[0], p.fz[0]), reference, 1e-12)) << k;
  }
  for (int k = 0; k <= 90; ++k) {  // an arc of radius s about the edge x = 4, z = 1
    const double th = k * M_PI / 180.0;
    peri::Particles p = one_point(Vec3(4.0 + s * std::sin(th), 1.0, 1.0 + s * std::cos(th)));
    contact.add_forces(p, ship::Pose{}, Vec3::Zero(), Vec3::Zero());
    // measured 6.9e-15 (the arc's points come from sin and cos); 1e-12 for another libm's rounding
    EXPECT_TRUE(near_rel(std::hypot(p.fx[0], p.fy[0], p.fz[0]), reference, 1e-12)) << k;
    // radial from the edge: measured 7e-15 of the force; 1e-12 as above
    EXPECT_NEAR(p.fx[0] * std::cos(th) - p.fz[0] * std::sin(th), 0.0, 1e-12 * reference);
  }
}

// The binned search finds the same contacts as testing every triangle, for a moved and turned
// hull; the reaction is minus the sum of the point forces; results do not depend on threads.
TEST(HullContact, BinnedSearchEqualsAllTrianglesAndIsThreadIndependent) {
  const ship::HullMesh mesh = box_mesh(4, 2, 1);
  coupling::HullContact contact(mesh, {}, kC, kDx, kRho);
  ship::Pose pose;
  pose.rotation = Eigen::AngleAxisd(0.3, Vec3(0.2, 0.3, 1.0).normalized()).toRotationMatrix();
  pose.translation = Vec3(10, -3, 0.5);
  // Points in a shell about the surface: outside within 2 r_sh, or inside within r_sh; each
  // is in contact by the all-triangles reference when outside within r_sh or inside.
  peri::Particles p;
  std::vector<bool> expected;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> ux(-0.3, 4.3), uy(-0.3, 2.3), uz(-0.3, 1.3);
  const double r = contact.contact_radius();
  while (p.size() < 5000) {
    const Vec3 q(ux(rng), uy(rng), uz(rng));
    const bool inside = q.x() > 0 && q.x() < 4 && q.y() > 0 && q.y() < 2 && q.z() > 0 && q.z() < 1;
    double best = 1e9;
    for (const auto& t : mesh.triangles)
      best = std::min(
          best,
          (q - coupling::closest_point_on_triangle(q, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])).norm());
    if (inside ? best > r : best > 2 * r) continue;
    const Vec3 w = pose.apply(q);
    p.add(w.x(), w.y(), w.z(), kDx, 0);
    expected.push_back(inside || best < r);
  }
  const test::ThreadCount restore(1);
  peri::Particles one = p;
  const auto r1 = contact.add_forces(one, pose, Vec3(1, 0, 0), Vec3(0, 0, 0.1));
  std::size_t expected_count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool touched = one.fx[i] != 0.0 || one.fy[i] != 0.0 || one.fz[i] != 0.0;
    EXPECT_EQ(touched, expected[i])
        << "point " << i << " body "
        << (pose.rotation.transpose() * (Vec3(p.x[i], p.y[i], p.z[i]) - pose.translation)).transpose();
    expected_count += expected[i];
  }
  EXPECT_EQ(r1.points_in_contact, expected_count);
  EXPECT_GT(expected_count, 1000u);  // measured 3037 of the 5000 points: the shell is mostly in contact
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.volume[i] * Vec3(one.fx[i], one.fy[i], one.fz[i]);
  EXPECT_LT((sum + r1.on_ship.force).norm(),
            1e-12 * sum.norm());  // measured 0 (same sum, same order); 1e-12 if the order differs
  for (const int threads : {2, 3}) {
    restore.set(threads);
    peri::Particles other = p;
    const auto r = contact.add_forces(other, pose, Vec3(1, 0, 0), Vec3(0, 0, 0.1));
    EXPECT_EQ(one.fx, other.fx) << threads << " threads";
    EXPECT_EQ(one.fy, other.fy) << threads << " threads";
    EXPECT_EQ(one.fz, other.fz) << threads << " threads";
    EXPECT_EQ(r1.on_ship.force, r.on_ship.force) << threads << " threads";
    EXPECT_EQ(r1.on_ship.torque, r.on_ship.torque) << threads << " threads";
  }
}

// Friction along the hull: a point sliding over the top face at 0.5 m/s relative to a hull
// moving at 0.2 m/s along x feels mu |f_n| against the relative sliding; normal damping opposes
// the normal approach with 2 zeta sqrt(rho k) u_n.
TEST(HullContact, FrictionAndDampingAct) {
  coupling::HullContactOptions o;
  o.friction = 0.2;
  o.damping_ratio = 0.5;
  coupling::HullContact contact(box_mesh(4, 2, 1), o, kC, kDx, kRho);
  peri::Particles p = one_point(Vec3(1.3, 0.7, 1.05));
  p.vx[0] = 0.7;
  p.vz[0] = -0.1;  // approaching the face
  const auto result = contact.add_forces(p, ship::Pose{}, Vec3(0.2, 0, 0), Vec3::Zero());
  const double v = kDx * kDx * kDx, r = 0.125;
  const double spring = 5 * kC * (1 - 0.05 / r) * v;
  const double damping = 2 * 0.5 * std::sqrt(kRho * 5 * kC * v / r) * 0.1;
  // measured 6.5e-16 and 6.1e-16; 1e-12 for the rounding of sqrt and the sums on another machine
  EXPECT_TRUE(near_rel(p.fz[0], spring + damping, 1e-12));
  EXPECT_TRUE(near_rel(p.fx[0], -0.2 * (spring + damping), 1e-12));  // sliding at 0.5 m/s, above 1 mm/s
  // The power lost, V (f - f_spring) . u with u = (0.5, 0, -0.1): the friction's
  // -0.2 |f_n| 0.5 and the dashpot's -damping 0.1. The spring's own power is not in it.
  EXPECT_TRUE(near_rel(result.dissipation_power, -v * (0.2 * (spring + damping) * 0.5 + damping * 0.1), 1e-12));
}
