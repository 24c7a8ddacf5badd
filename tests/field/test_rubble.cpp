// Rubble fields: Voronoi cells against a brute-force reference, realised statistics against
// the targets, determinism, the paper's field.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "peri/lattice.hpp"
#include "field/rubble_field.hpp"
#include "field/voronoi_cells.hpp"
#include "tolerance.hpp"

using namespace periship::peri;
using namespace periship::field;
using periship::test::near_rel;

namespace {

std::vector<Point2> scattered(int n, const Rect2& r, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(r.x_min, r.x_max), uy(r.y_min, r.y_max);
  std::vector<Point2> s(static_cast<std::size_t>(n));
  for (auto& p : s) p = {ux(rng), uy(rng)};
  return s;
}

RubbleSpec paper_like(double concentration, std::uint64_t seed) {
  RubbleSpec s;  // 50 m x 40 m channel, h = 0.5 m, dx = 0.25 m, A = 30 m^2
  s.concentration = concentration;
  s.seed = seed;
  return s;
}

struct Built {
  Particles points;
  RubbleField field;
  RubbleStatistics stats;
};
Built build(const RubbleSpec& s) {
  Built b;
  b.field = generate_rubble(s);
  fill_rubble(b.points, s, b.field, 0);
  b.stats = measure_rubble(b.points, 0, b.field.sites.size(), s);
  return b;
}

double coefficient_of_variation(const RubbleStatistics& st) { return st.std_area / st.mean_area; }

}  // namespace

TEST(VoronoiCells, CgalCellsEqualTheBruteForceCellsAndTileTheChannel) {
  const Rect2 r{-3, 2, 47, 32};
  const auto seeds = scattered(300, r, 7);
  const auto fast = clipped_voronoi_cells(seeds, r);
  const auto slow = clipped_voronoi_cells_brute_force(seeds, r);
  ASSERT_EQ(fast.size(), seeds.size());
  double total = 0.0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    ASSERT_FALSE(fast[i].empty());
    // Same cell up to round-off in the clipping order: measured 7e-14 at most; 1e-12.
    EXPECT_TRUE(near_rel(signed_area(fast[i]), signed_area(slow[i]), 1e-12)) << "cell " << i;
    EXPECT_GT(signed_area(fast[i]), 0.0) << "counter-clockwise";
    total += signed_area(fast[i]);
  }
  EXPECT_TRUE(near_rel(total, 50.0 * 30.0, 1e-12));  // the cells partition the rectangle: measured 3e-16
}

TEST(VoronoiCells, EveryProbeLiesInTheCellOfItsNearestSeed) {
  const Rect2 r{0, 0, 20, 10};
  const auto seeds = scattered(60, r, 3);
  const auto cells = clipped_voronoi_cells(seeds, r);
  for (const auto& q : scattered(2000, r, 11)) {
    std::size_t nearest = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const double d = std::hypot(q[0] - seeds[i][0], q[1] - seeds[i][1]);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    EXPECT_TRUE(polygon_contains(cells[nearest], q[0], q[1])) << q[0] << ", " << q[1];
  }
}

TEST(VoronoiCells, TwoSeedsSplitAtTheirBisector) {
  const auto cells = clipped_voronoi_cells({{1, 1}, {3, 1}}, Rect2{0, 0, 4, 2});
  EXPECT_TRUE(near_rel(signed_area(cells[0]), 4.0, 1e-12));  // measured exact: a few operations
  EXPECT_TRUE(near_rel(centroid(cells[1])[0], 3.0, 1e-12));
}

// The realised statistics, from the points, for three seeds and three concentrations.
TEST(RubbleField, RealisedConcentrationAndMeanAreaMeetTheTargets) {
  for (const double c : {0.4, 0.6, 0.8})
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      const RubbleSpec s = paper_like(c, seed);
      const Built b = build(s);
      SCOPED_TRACE("C = " + std::to_string(c) + ", seed " + std::to_string(seed));
      // One floe per mean area of ice, C x 2000 m^2 / 30 m^2 rounded (27, 40, 53): with no
      // minimum floe area the generator draws once, one seed a floe, so the count is exact
      // (with one, it redraws to within 2 % instead).
      EXPECT_EQ(b.stats.floes, static_cast<std::size_t>(std::lround(c * 50.0 * 40.0 / s.mean_floe_area)));
      // measured exact: the shrink factor is bisected to the target count of lattice columns,
      // each 3e-5 of the channel; 1e-3 allows a stop some 30 columns off.
      EXPECT_NEAR(b.stats.concentration, c, 1e-3);
      // measured 1.2 % at most: the whole number of floes (27 for 26.7 at C = 0.4), within
      // 1 / (2 N) = 1.9 %; 2 %.
      EXPECT_TRUE(near_rel(b.stats.mean_area, s.mean_floe_area, 0.02));
      // Floes start apart: measured 0.25 m at least (one spacing) against 0.225 m.
      EXPECT_GT(b.stats.min_gap, s.contact_radius);
    }
}

TEST(RubbleField, SameSeedSameFieldOtherSeedOtherField) {
  const Built a = build(paper_like(0.6, 5)), b = build(paper_like(0.6, 5)), c = build(paper_like(0.6, 6));
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(a.points.x, b.points.x);
  EXPECT_EQ(a.points.y, b.points.y);
  EXPECT_EQ(a.points.body, b.points.body);
  EXPECT_NE(a.points.x, c.points.x);
}

// Comparison with the paper, section 4.1: C = 0.8, A = 30 m^2, h = 0.5 m, dx = 0.25 m gives
// 51,200 points, i.e. 1600 m^2 of ice: a 50 m x 40 m channel. Measured 51,200: the count can
// miss only by whole columns of 2 points; 1e-3 (25 columns).
TEST(RubbleField, ThePapersFieldHasAbout51200Points) {
  const Built b = build(paper_like(0.8, 1));
  EXPECT_TRUE(near_rel(static_cast<double>(b.points.size()), 51200.0, 1e-3)) << b.points.size();
  EXPECT_EQ(b.field.layers, 2);
}

TEST(RubbleField, FloesStartAtTheGivenBottomWithWholeLayers) {
  RubbleSpec s = paper_like(0.6, 2);
  s.spacing = 0.125;  // h / 4
  s.bottom = -0.4390243902;
  const Built b = build(s);
  double lo = 1e300, hi = -1e300;
  for (const double z : b.points.z) {
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  EXPECT_TRUE(near_rel(lo - 0.5 * s.spacing, s.bottom, 1e-12));
  EXPECT_TRUE(near_rel(hi + 0.5 * s.spacing, s.bottom + s.thickness, 1e-12));
  EXPECT_EQ(b.field.layers, 4);
}

// A Poisson-Voronoi tessellation has a cell-area coefficient of variation of about 0.53
// (variance 0.280, Ferenc & Neda 2007); Lloyd relaxation makes the cells nearly equal.
TEST(RubbleField, LloydRelaxationMakesTheFieldRegular) {
  RubbleSpec s;
  s.channel = {0, 0, 200, 100};
  s.concentration = 0.7;
  s.spacing = 0.5;
  s.thickness = 0.5;
  const Built random = build(s);
  s.pattern = SeedPattern::Lloyd;
  s.lloyd_iterations = 20;
  const Built lloyd = build(s);
  EXPECT_GE(random.stats.floes, 400u);  // measured 467 = 0.7 x 20,000 m^2 / 30 m^2
  // Comparison with Ferenc & Neda: measured 0.555. For N = 467 cells the sample CV scatters by
  // CV sqrt((1 + 2 CV^2) / (2 N)) = 0.022 between seeds, and the cells clipped at the channel's
  // edges add spread; 0.08 is 3.5 of those.
  EXPECT_NEAR(coefficient_of_variation(random.stats), 0.53, 0.08);
  // measured 0.185, against the random field's 0.555 (the control: no relaxation fails); 0.25.
  EXPECT_LT(coefficient_of_variation(lloyd.stats), 0.25);
  EXPECT_NEAR(lloyd.stats.concentration, 0.7, 1e-3);  // measured exact, as above
  // measured 7e-4: 467 floes for 466.7; 1 / (2 N) = 1.1e-3 is the rounding of the count, 2e-3.
  EXPECT_TRUE(near_rel(lloyd.stats.mean_area, 30.0, 2e-3));
}

TEST(RubbleField, MinimumFloeAreaHoldsAndTheTargetsStillMeet) {
  RubbleSpec s = paper_like(0.8, 4);
  s.min_floe_area = 12.0;
  const Built b = build(s);
  EXPECT_GE(b.stats.min_area, 12.0);              // a hard limit: measured 12.8 m^2
  EXPECT_NEAR(b.stats.concentration, 0.8, 1e-3);  // measured exact, as above
  // measured 0.63 %: 53 floes; the generator draws again until the count is within 2 %
  // (rubble_field.cpp), so 2 %.
  EXPECT_TRUE(near_rel(b.stats.mean_area, 30.0, 0.02));
  const Built plain = build(paper_like(0.8, 4));
  EXPECT_LT(plain.stats.min_area, 12.0) << "the option must matter for this seed";  // measured 8.1 m^2
}

TEST(RubbleField, AnUnreachableConcentrationIsAClearError) {
  RubbleSpec s = paper_like(1.0, 1);
  s.contact_radius = 1.0 * s.spacing;  // neighbouring floes must leave a row of sites free
  try {
    generate_rubble(s);
    FAIL() << "expected a RubbleError";
  } catch (const RubbleError& e) {
    EXPECT_EQ(e.key(), "concentration");
    EXPECT_NE(std::string(e.what()).find("cannot be reached"), std::string::npos) << e.what();
  }
  s.contact_radius = 0.9 * s.spacing;                    // a full cover is possible on the lattice
  EXPECT_NEAR(build(s).stats.concentration, 1.0, 1e-3);  // measured exact, as above
}
