// Hull meshes: closed and outward (validate_mesh), the Wigley hull against its closed-form
// hydrostatics, and the container hull against Table 1 of the paper.
#include <gtest/gtest.h>

#include <cmath>

#include "ship/hydrostatics.hpp"
#include "ship/mesh_validation.hpp"
#include "ship/parametric_hull.hpp"
#include "ship/wigley_hull.hpp"
#include "tolerance.hpp"

using namespace periship::ship;
using periship::test::near_rel;

namespace {
Hydrostatics level_at(const HullMesh& m, double draft) {
  Pose p;
  p.translation = Vec3(0, 0, -draft);
  return hydrostatics(m, p);
}
}  // namespace

TEST(WigleyHull, VolumeAndKbMatchClosedForm) {
  // L = 1, B = 0.1, T = 0.0625 (the classic Wigley proportions), 5 mm triangles.
  const WigleyParams p{1.0, 0.1, 0.0625, 0.09375, 0.005};
  const HullMesh m = wigley_hull(p);
  ASSERT_NO_THROW(validate_mesh(m, "wigley"));
  const Hydrostatics h = level_at(m, p.draft);
  const double V = 4.0 / 9.0 * p.length * p.breadth * p.draft;
  const double kb = h.centre_of_buoyancy.z() + p.draft;
  RecordProperty("volume_rel_error", std::to_string(h.volume / V - 1));
  RecordProperty("kb_rel_error", std::to_string(kb / (0.625 * p.draft) - 1));
  std::printf("Wigley: V error %.3e, KB error %.3e, Vx/Vz-1 %.2e, Vy/Vz-1 %.2e, Awp error %.3e\n", h.volume / V - 1,
              kb / (0.625 * p.draft) - 1, h.volume_by_axis.x() / h.volume - 1, h.volume_by_axis.y() / h.volume - 1,
              h.waterplane_area / (2.0 / 3.0 * p.length * p.breadth) - 1);
  // The 5 mm mesh's chords (second order in the triangle size): measured V -0.150 % and
  // KB = 5/8 T +0.030 %; 0.2 % and 0.05 %.
  EXPECT_TRUE(near_rel(h.volume, V, 0.002));
  EXPECT_TRUE(near_rel(kb, 0.625 * p.draft, 5e-4));
  // The same volume from each coordinate direction: measured 2.8e-15, the round-off of sums
  // over the mesh's triangles; 1e-12.
  EXPECT_TRUE(near_rel(h.volume_by_axis.x(), h.volume, 1e-12));
  EXPECT_TRUE(near_rel(h.volume_by_axis.y(), h.volume, 1e-12));
  // Waterplane A = 2/3 L B up to the chords of the parabola: measured -2.5e-5 (-1.0e-4 at
  // 10 mm: second order); 5e-5.
  EXPECT_TRUE(near_rel(h.waterplane_area, 2.0 / 3.0 * p.length * p.breadth, 5e-5));
  // Transverse second moment of the waterplane: I_T = (2/3) int y^3 dx = 4 B^3 L / 105.
  // Measured -5.8e-5, the same chords; 1.5e-4.
  EXPECT_TRUE(near_rel(h.waterplane_ixx, 4.0 * std::pow(p.breadth, 3) * p.length / 105.0, 1.5e-4));
  EXPECT_NEAR(h.centre_of_buoyancy.x(), 0.0, 1e-13);  // fore-aft symmetric: measured 3.5e-17 m, round-off of +-0.5 m moments
}

TEST(WigleyHull, ErrorFallsWithTriangleSize) {
  // Piecewise-linear surface: the volume error is second order in the triangle size.
  const WigleyParams coarse{1.0, 0.1, 0.0625, 0.09375, 0.01}, fine{1.0, 0.1, 0.0625, 0.09375, 0.005};
  const double V = 4.0 / 9.0 * 0.1 * 0.0625;
  const double e1 = std::abs(level_at(wigley_hull(coarse), 0.0625).volume / V - 1);
  const double e2 = std::abs(level_at(wigley_hull(fine), 0.0625).volume / V - 1);
  std::printf("Wigley volume error: %.3e at 10 mm, %.3e at 5 mm (ratio %.2f)\n", e1, e2, e1 / e2);
  // 4 for second order: measured 3.46 (3.08 from 20 to 10 mm, the station and level counts
  // being whole numbers); +-0.75 excludes first order (2).
  EXPECT_NEAR(e1 / e2, 4.0, 0.75);
}

TEST(WigleyHull, PartialDraftMatchesClosedForm) {
  const WigleyParams p{1.0, 0.1, 0.0625, 0.09375, 0.005};
  const HullMesh m = wigley_hull(p);
  const double d = 0.04;
  const Hydrostatics h = level_at(m, d);
  // The 5 mm mesh's chords, the waterline now between vertex levels: measured -0.197 % and
  // +0.045 %; 0.3 % and 0.07 %.
  EXPECT_TRUE(near_rel(h.volume, wigley_volume(p, d), 0.003));
  EXPECT_TRUE(near_rel(h.centre_of_buoyancy.z() + d, wigley_kb(p, d), 7e-4));
}

TEST(WigleyHull, HeeledAndTrimmedVolumeAgreesAcrossAxes) {
  // At any pose the three volume integrals must agree (they share no term but the surface).
  const WigleyParams p{1.0, 0.1, 0.0625, 0.09375, 0.005};
  const HullMesh m = wigley_hull(p);
  Pose pose;
  pose.rotation = (Eigen::AngleAxisd(0.2, Vec3::UnitX()) * Eigen::AngleAxisd(0.03, Vec3::UnitY())).toRotationMatrix();
  pose.translation = Vec3(0.3, -0.1, -0.05);
  const Hydrostatics h = hydrostatics(m, pose);
  // measured 6.4e-15: round-off of the triangle sums; 1e-12.
  EXPECT_TRUE(near_rel(h.volume_by_axis.x(), h.volume, 1e-12));
  EXPECT_TRUE(near_rel(h.volume_by_axis.y(), h.volume, 1e-12));
  // Fully submerged: the whole solid volume, centroid = solid centroid (two different sums:
  // measured 3.1e-14; 1e-12).
  pose.rotation.setIdentity();
  pose.translation = Vec3(0, 0, -1.0);
  const Hydrostatics sub = hydrostatics(m, pose);
  const SolidProperties solid = solid_properties(m);
  EXPECT_TRUE(near_rel(sub.volume, solid.volume, 1e-12));
  EXPECT_TRUE(near_rel(sub.centre_of_buoyancy.z(), solid.centroid.z() - 1.0, 1e-12));
  EXPECT_NEAR(sub.waterplane_area, 0.0, 1e-15);
}

TEST(SolidProperties, BoxInertiaMatchesFormula) {
  // A box as a Wigley-free check: a container hull is no box, so build one by hand.
  HullMesh box;
  const double a = 2, b = 1, c = 0.5;
  for (int i = 0; i < 8; ++i) box.vertices.emplace_back(i & 1 ? a : 0, i & 2 ? b : 0, i & 4 ? c : 0);
  box.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  ASSERT_NO_THROW(validate_mesh(box, "box"));
  const SolidProperties s = solid_properties(box);
  const double V = a * b * c;
  // 12 triangles: measured 4e-16 at most, a few ulps; 1e-14.
  EXPECT_TRUE(near_rel(s.volume, V, 1e-14));
  EXPECT_TRUE(near_rel(s.inertia(0, 0), V * (b * b + c * c) / 12, 1e-14));
  EXPECT_TRUE(near_rel(s.inertia(1, 1), V * (a * a + c * c) / 12, 1e-14));
  EXPECT_TRUE(near_rel(s.inertia(2, 2), V * (a * a + b * b) / 12, 1e-14));
  EXPECT_NEAR(s.inertia(0, 1), 0.0, 1e-14);
}

TEST(ContainerHull, Table1DimensionsAndBlockCoefficient) {
  const ContainerHullParams p = ContainerHullParams::table1(4.3671, 0.03);  // the paper's model
  const HullMesh m = container_hull(p);
  ASSERT_NO_THROW(validate_mesh(m, "container"));
  const Hydrostatics h = level_at(m, p.draft);
  const auto box = bounds(m);
  // Comparison with the paper's Table 1 (model column): measured 0.611394 m and 0.205064 m;
  // within half a unit of the table's last digit (0.05 mm), its rounding.
  EXPECT_NEAR(p.breadth, 0.6114, 0.00005);
  EXPECT_NEAR(p.draft, 0.2051, 0.00005);
  EXPECT_TRUE(near_rel(box[1].y() - box[0].y(), p.breadth, 1e-12));
  const double cb = h.volume / (p.length * p.breadth * p.draft);
  std::printf("container: CB %.4f, Awp %.4f m^2, S %.4f m^2, LCB %.4f m, KB %.4f m, %zu triangles\n", cb, h.waterplane_area,
              h.wetted_area, h.centre_of_buoyancy.x(), h.centre_of_buoyancy.z() + p.draft, m.triangles.size());
  EXPECT_NEAR(cb, 0.65, 0.005);  // Table 1, "about 0.65": measured 0.6489; +-0.005, a two-digit figure's rounding
  // The stem at the waterline stands at the FP (x = Lpp/2), raked forward above it.
  EXPECT_TRUE(near_rel(box[1].x(), 0.5 * p.length + (p.depth - p.draft) * std::tan(p.stem_rake_deg * M_PI / 180), 1e-12));
  // measured 4.2e-15: round-off of the triangle sums; 1e-12.
  EXPECT_TRUE(near_rel(h.volume_by_axis.x(), h.volume, 1e-12));
  EXPECT_TRUE(near_rel(h.volume_by_axis.y(), h.volume, 1e-12));
}

TEST(ContainerHull, AnyScaleGivesTheSameShape) {
  // CB and the proportions are scale-free: full scale and model scale agree.
  const HullMesh full = container_hull(ContainerHullParams::table1(230.0, 230.0 / 80));
  const HullMesh model = container_hull(ContainerHullParams::table1(4.3671, 4.3671 / 80));
  const double vf = level_at(full, 10.8).volume, vm = level_at(model, 10.8 * 4.3671 / 230).volume;
  EXPECT_TRUE(near_rel(vm / vf, std::pow(4.3671 / 230.0, 3), 1e-12));  // measured 1.1e-15: round-off
}

TEST(ContainerHull, BowSegmentIsClosedAndIsTheHullsFore) {
  ContainerHullParams p = ContainerHullParams::table1(4.3671, 0.03);
  p.bow_length = 0.4 * p.length;
  const HullMesh bow = container_hull(p);
  ASSERT_NO_THROW(validate_mesh(bow, "bow"));
  const auto box = bounds(bow);
  EXPECT_TRUE(near_rel(box[0].x(), 0.1 * p.length, 1e-12));  // cut at Lpp/2 - 0.4 Lpp
  // Its displacement is less than the whole hull's and more than the entrance-only share.
  p.bow_length = 0.0;
  const double whole = level_at(container_hull(p), p.draft).volume;
  p.bow_length = 0.4 * p.length;
  const double fore = level_at(bow, p.draft).volume;
  EXPECT_LT(fore, 0.4 * whole);  // measured 0.343 of it (a cut at 50 % gives 0.480 and fails)
  EXPECT_GT(fore, 0.2 * whole);
  p.bow_length = 0.1 * p.length;  // inside the entrance: refused
  EXPECT_THROW(container_hull(p), std::invalid_argument);
}

TEST(WigleyHull, RestoringRollMomentIsRhoGVGMPhi) {
  // Heeled by 1 degree about the centreline at the waterline: the buoyancy moment about G is
  // -rho g V GM sin(phi), GM = KB + BM - KG with KB = 5/8 T, BM = I_T / V = 9 B^2 / (105 T)
  // (wall-sided at the waterline: the tan^2 term is 1e-4 of it at 1 degree). Measured -4.0e-4:
  // the 5 mm mesh's volume and KB errors (-0.15 %, +0.03 %) partly cancel in V GM; 1e-3.
  const WigleyParams p{1.0, 0.1, 0.0625, 0.09375, 0.005};
  const HullMesh m = wigley_hull(p);
  const double phi = M_PI / 180, kg = 0.5 * p.draft;
  Pose pose;
  pose.rotation = Eigen::AngleAxisd(phi, Vec3::UnitX()).toRotationMatrix();
  pose.translation = -pose.rotation * Vec3(0, 0, p.draft);  // (0, 0, T) of the hull stays at the origin
  const Hydrostatics h = hydrostatics(m, pose);
  const Vec3 g = pose.apply(Vec3(0, 0, kg));
  const Wrench w = buoyancy_wrench(h, 1000.0, 9.81, g);
  const double V = 4.0 / 9.0 * p.length * p.breadth * p.draft;
  const double gm = 0.625 * p.draft + 9.0 * p.breadth * p.breadth / (105.0 * p.draft) - kg;
  std::printf("Wigley roll moment %.6e against %.6e: %.2e\n", w.torque.x(), -1000 * 9.81 * V * gm * std::sin(phi),
              w.torque.x() / (-1000 * 9.81 * V * gm * std::sin(phi)) - 1);
  EXPECT_TRUE(near_rel(w.torque.x(), -1000.0 * 9.81 * V * gm * std::sin(phi), 1e-3));
  // Heeling about the waterline keeps the volume: measured -0.150 %, the level hull's; 0.2 %.
  EXPECT_TRUE(near_rel(h.volume, V, 0.002));
}
