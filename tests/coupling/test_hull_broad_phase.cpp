// The broad phase of the ship-ice contact against the exact search: it keeps every point that
// touches the hull (so add_forces finds the same contacts as scanning every point), and drops
// most of a field around the hull.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "coupling/hull_broad_phase.hpp"
#include "coupling/hull_contact.hpp"
#include "ship/parametric_hull.hpp"

using namespace periship;
using ship::Vec3;

namespace {

constexpr double kC = 1e12, kDx = 0.25, kRho = 900.0;

// The paper's full-scale container bow with 1 m triangles (as in case 5.1).
ship::HullMesh container_bow() {
  ship::ContainerHullParams h;
  h.triangle_size = 1.0;
  h.bow_length = 0.4 * h.length;
  return ship::container_hull(h);
}

// Body-frame points that stress the search: uniform in the grown bounds, on triangles, at
// vertices and mid-edges (ties between triangles), each pushed off along the face normal by
// up to 3 contact radii either way.
std::vector<Vec3> probe_points(const ship::HullMesh& mesh, std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), off(-0.375, 0.375);
  auto [lo, hi] = ship::bounds(mesh);
  std::vector<Vec3> q;
  while (q.size() < count) {
    const auto& t =
        mesh.triangles[static_cast<std::size_t>(unit(rng) * static_cast<double>(mesh.triangles.size())) % mesh.triangles.size()];
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    switch (q.size() % 4) {
      case 0:
        q.push_back(lo + (hi - lo + Vec3::Constant(2.0)).cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng))) -
                    Vec3::Constant(1.0));
        break;
      case 1: q.push_back(a + u * (b - a) + v * (c - a) + off(rng) * n); break;
      case 2: q.push_back(a + off(rng) * n); break;
      default: q.push_back(0.5 * (a + b) + off(rng) * n); break;
    }
  }
  return q;
}

}  // namespace

// Every point whose exact search finds a contact is kept, for a moved and turned hull, and
// most of a field around the hull is dropped; non-finite points are kept (the exact search
// decides on them as before).
TEST(HullBroadPhase, KeepsEveryPointInContactAndDropsMostOthers) {
  const ship::HullMesh mesh = container_bow();
  const coupling::HullContact contact(mesh, {}, kC, kDx, kRho);
  ship::Pose pose;
  pose.rotation = Eigen::AngleAxisd(0.05, Vec3(0.1, 0.2, 1.0).normalized()).toRotationMatrix();
  pose.translation = Vec3(-60.0, 1.0, -10.8);  // the waterline (body z = T = 10.8 m) at world z = 0
  peri::Particles p;
  for (const Vec3& q : probe_points(mesh, 100000, 5)) {
    const Vec3 w = pose.apply(q);
    p.add(w.x(), w.y(), w.z(), kDx, 0);
  }
  std::mt19937 rng(7);  // a field of ice ahead of and around the bow, as in case 5.1
  std::uniform_real_distribution<double> fx(-100.0, 50.0), fy(-20.0, 20.0), fz(-0.45, 0.05);
  for (int k = 0; k < 100000; ++k) p.add(fx(rng), fy(rng), fz(rng), kDx, 0);
  p.add(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, kDx, 0);
  const std::int32_t nan_point = static_cast<std::int32_t>(p.size() - 1);

  const coupling::HullBroadPhase broad = contact.broad_phase();
  std::vector<std::int32_t> kept;
  broad.keep(p, 0, static_cast<std::int64_t>(p.size()), pose, kept);
  ASSERT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  std::vector<bool> is_kept(p.size(), false);
  for (const std::int32_t i : kept) is_kept[static_cast<std::size_t>(i)] = true;
  EXPECT_TRUE(is_kept[static_cast<std::size_t>(nan_point)]);
  const Eigen::Matrix3d to_body = pose.rotation.transpose();
  std::size_t touching = 0, field_kept = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    coupling::HullContact::Hit hit;
    if (contact.nearest(to_body * (Vec3(p.x[i], p.y[i], p.z[i]) - pose.translation), hit)) {
      ++touching;
      ASSERT_TRUE(is_kept[i]) << "point " << i << " touches the hull but was dropped";
    }
    field_kept += i >= 100000 && is_kept[i];
  }
  EXPECT_GT(touching, 30000u);  // measured 57669 of the 100000 probes: the check is not vacuous
  // measured 7304 of the field's 100000 kept (the grid's empty cells and the field outside it
  // are dropped); 15000 (2x): a filter that drops nothing keeps all 100000
  EXPECT_LT(field_kept, 15000u);
  // A part of the array: only its own points, in order.
  std::vector<std::int32_t> part;
  broad.keep(p, 1000, 2000, pose, part);
  std::vector<std::int32_t> expected;
  for (const std::int32_t i : kept)
    if (i >= 1000 && i < 2000) expected.push_back(i);
  EXPECT_EQ(part, expected);
}

// The search that tests only the triangles whose grown box holds q gives the full search's
// answer, bitwise, for every probe not deeper inside the hull than the contact radius (on
// triangles, vertices and mid-edges, where ties between triangles are decided), and misses
// exactly the deeper ones, which add_forces gives the full search (they were in contact the
// step before).
TEST(HullContact, SearchWithinTheRadiusMatchesTheFullSearchExceptDeepInside) {
  const ship::HullMesh mesh = container_bow();
  const coupling::HullContact contact(mesh, {}, kC, kDx, kRho);
  const double radius = contact.contact_radius();
  std::size_t hits = 0, deep = 0;
  for (const Vec3& q : probe_points(mesh, 200000, 11)) {
    coupling::HullContact::Hit full, fast;
    const bool in_full = contact.nearest(q, full);
    const bool in_fast = contact.nearest_within_radius(q, fast);
    if (in_full && full.distance <= -radius) {
      ++deep;
      EXPECT_FALSE(in_fast);
      continue;
    }
    ASSERT_EQ(in_full, in_fast) << q.transpose();
    if (!in_full) continue;
    ++hits;
    EXPECT_EQ(full.distance, fast.distance);
    EXPECT_EQ(full.normal, fast.normal);
  }
  EXPECT_GT(hits, 40000u);  // measured 52825 of 200000: the ties between triangles are exercised
  EXPECT_GT(deep, 1000u);   // measured 54085: the deep probes the fast search must miss
}

// Points that skip the search while they have room (kSkinRadii) touch exactly when the search
// without skipping says they do: the hull moves and turns over a cloud of points near its
// surface in 60 steps of 4 mm, so rooms run out and are renewed, and at every step the points
// add_forces pushes are those the step-by-step search finds among the points the broad phase
// keeps (the full search for a point that touched when last searched, as add_forces does).
TEST(HullContact, PointsThatSkipTheSearchTouchExactlyWhenTheSearchSaysSo) {
  const ship::HullMesh mesh = container_bow();
  coupling::HullContact contact(mesh, {}, kC, kDx, kRho);
  const coupling::HullContact reference = contact;
  const std::vector<Vec3> probes = probe_points(mesh, 40000, 3);
  ship::Pose pose;
  pose.translation = Vec3(-60.0, 1.0, -10.8);
  peri::Particles p;
  for (const Vec3& q : probes) {
    const Vec3 w = pose.apply(q);
    p.add(w.x(), w.y(), w.z(), kDx, 0);
  }
  std::vector<std::uint8_t> was(p.size(), 0);
  std::size_t not_touching = 0, touching_total = 0;
  for (int step = 0; step < 60; ++step) {
    pose.translation += Vec3(0.004, 0.001, 0.0);
    pose.rotation = Eigen::AngleAxisd(2e-4 * step, Vec3(0.1, 0.2, 1.0).normalized()).toRotationMatrix();
    std::fill(p.fx.begin(), p.fx.end(), 0.0);
    std::fill(p.fy.begin(), p.fy.end(), 0.0);
    std::fill(p.fz.begin(), p.fz.end(), 0.0);
    const auto result = contact.add_forces(p, pose, Vec3::Zero(), Vec3::Zero());
    std::vector<std::int32_t> kept;
    reference.broad_phase().keep(p, 0, static_cast<std::int64_t>(p.size()), pose, kept);
    std::vector<std::uint8_t> is_kept(p.size(), 0);
    for (const std::int32_t i : kept) is_kept[static_cast<std::size_t>(i)] = 1;
    const Eigen::Matrix3d to_body = pose.rotation.transpose();
    std::size_t touching = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      bool expected = false;
      if (is_kept[i]) {
        const Vec3 q = to_body * (Vec3(p.x[i], p.y[i], p.z[i]) - pose.translation);
        coupling::HullContact::Hit hit;
        expected = (step == 0 || was[i]) ? reference.nearest(q, hit) : reference.nearest_within_radius(q, hit);
        was[i] = expected;
      }
      const bool pushed = p.fx[i] != 0.0 || p.fy[i] != 0.0 || p.fz[i] != 0.0;
      ASSERT_EQ(pushed, expected) << "step " << step << ", point " << i;
      touching += expected;
      not_touching += is_kept[i] && !expected;
    }
    EXPECT_EQ(result.points_in_contact, touching);
    touching_total += touching;
  }
  EXPECT_GT(touching_total, 60u * 5000u);  // measured 1.08e6: a cloud that touches, not a vacuous check
  EXPECT_GT(not_touching, 60u * 5000u);    // measured 8.07e5: many kept points that may skip their search
}

// Whole blocks dropped by their bounds lose no point the point-by-point filter keeps: on a
// lattice field around the bow (blocks of 256 points are short rows, so many blocks are far
// from the hull and some straddle it), the points kept from the whole array are exactly those
// kept one point at a time (a one-point range has the point's own bounds).
TEST(HullBroadPhase, DroppingFarBlocksKeepsWhatThePointByPointFilterKeeps) {
  const ship::HullMesh mesh = container_bow();
  const coupling::HullContact contact(mesh, {}, kC, kDx, kRho);
  ship::Pose pose;
  pose.rotation = Eigen::AngleAxisd(0.02, Vec3(0.0, 0.3, 1.0).normalized()).toRotationMatrix();
  pose.translation = Vec3(-100.0, 0.0, -10.8);
  peri::Particles p;
  for (double z = -0.375; z < 0.2; z += kDx)
    for (double y = -25.0; y < 25.0; y += kDx)
      for (double x = -10.0; x < 30.0; x += kDx) p.add(x, y, z, kDx, 0);
  const coupling::HullBroadPhase& broad = contact.broad_phase();
  std::vector<std::int32_t> kept, one_by_one;
  broad.keep(p, 0, static_cast<std::int64_t>(p.size()), pose, kept);
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(p.size()); ++i) broad.keep(p, i, i + 1, pose, one_by_one);
  EXPECT_EQ(kept, one_by_one);
  EXPECT_GT(kept.size(), 1000u);         // measured 6764: the bow is in the field
  EXPECT_LT(kept.size(), p.size() / 4);  // of 96000: most of the field is far from it
}

// Who touched at the last call is state: a point that did not touch and is then found deep
// inside (a step that drives it in) gets no full search and no force, and a contact restored
// from a checkpoint's flags does the same, while a fresh one (its first call searches every
// point in full) pushes it. A checkpoint without the flags would resume differently.
TEST(HullContact, TheTouchedFlagsRestoredGiveTheSameNextCallAsTheUninterruptedContact) {
  const ship::HullMesh mesh = container_bow();
  coupling::HullContact running(mesh, {}, kC, kDx, kRho);
  const coupling::HullContact fresh = running;
  const auto& t = mesh.triangles[mesh.triangles.size() / 2];
  const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
  const Vec3 centre = (a + b + c) / 3.0, n = (b - a).cross(c - a).normalized();
  const Vec3 outside = centre + 0.5 * n, deep = centre - 0.2 * n;  // r_sh = 0.125 m
  coupling::HullContact::Hit hit;
  ASSERT_FALSE(fresh.nearest(outside, hit));
  ASSERT_TRUE(fresh.nearest(deep, hit));
  ASSERT_LT(hit.distance, -fresh.contact_radius());
  const ship::Pose pose;  // body frame = world
  peri::Particles p;
  p.add(outside.x(), outside.y(), outside.z(), kDx, 0);
  running.add_forces(p, pose, Vec3::Zero(), Vec3::Zero());
  coupling::HullContact resumed = fresh;
  resumed.restore_touched(running.touched());
  coupling::HullContact unrestored = fresh;
  p.x[0] = deep.x();
  p.y[0] = deep.y();
  p.z[0] = deep.z();
  EXPECT_EQ(running.add_forces(p, pose, Vec3::Zero(), Vec3::Zero()).points_in_contact, 0u);
  EXPECT_EQ(resumed.add_forces(p, pose, Vec3::Zero(), Vec3::Zero()).points_in_contact, 0u);
  EXPECT_EQ(unrestored.add_forces(p, pose, Vec3::Zero(), Vec3::Zero()).points_in_contact, 1u);
  EXPECT_EQ(resumed.touched(), running.touched());
}

// A point with a NaN coordinate (the run guard stops the run after the step) is kept by the
// broad phase and dropped by the search, not looked up at a cell index made of NaN.
TEST(HullContact, APointWithANaNCoordinateIsDroppedBySearchAndAddForces) {
  const ship::HullMesh mesh = container_bow();
  coupling::HullContact contact(mesh, {}, kC, kDx, kRho);
  coupling::HullContact::Hit hit;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(contact.nearest(Vec3(nan, 0.0, 0.0), hit));
  EXPECT_FALSE(contact.nearest_within_radius(Vec3(0.0, nan, 0.0), hit));
  peri::Particles p;
  p.add(nan, 0.0, 0.0, kDx, 0);
  for (int call = 0; call < 2; ++call)
    EXPECT_EQ(contact.add_forces(p, ship::Pose{}, Vec3::Zero(), Vec3::Zero()).points_in_contact, 0u);
}
