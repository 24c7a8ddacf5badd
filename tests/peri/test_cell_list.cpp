// The cell list against a brute-force neighbour search, on clouds whose box needs more cells
// than the list keeps buckets (so its grid is folded, cell_list.hpp) and on one that does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "peri/cell_list.hpp"

using namespace periship::peri;

namespace {

struct Cloud {
  std::vector<double> x, y, z;
  void add(double px, double py, double pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
};

// For every point: the points within r found through the cell list (each visited once) must
// be exactly those a search over all pairs finds.
void expect_neighbours_as_brute_force(const Cloud& c, double r) {
  const CellList cells(c.x, c.y, c.z, r);
  const std::size_t n = c.x.size();
  // The list's budget (8 buckets a point, 4096 at least; cell_list.cpp): measured 126 to 13,120
  // buckets here, the deep-and-far cloud at 13,120 of its 13,160.
  EXPECT_LE(cells.buckets(), std::max<std::size_t>(8 * n, 4096));
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::int32_t> visited, found, expected;
    cells.for_each_candidate(c.x[i], c.y[i], c.z[i], [&](std::int32_t j) {
      visited.push_back(j);
      if (std::hypot(c.x[j] - c.x[i], c.y[j] - c.y[i], c.z[j] - c.z[i]) <= r) found.push_back(j);
    });
    for (std::size_t j = 0; j < n; ++j)
      if (std::hypot(c.x[j] - c.x[i], c.y[j] - c.y[i], c.z[j] - c.z[i]) <= r) expected.push_back(static_cast<std::int32_t>(j));
    std::sort(visited.begin(), visited.end());
    ASSERT_EQ(std::adjacent_find(visited.begin(), visited.end()), visited.end()) << "point " << i << " visited a candidate twice";
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, expected) << "point " << i;
    pairs += found.size();
  }
  // The clouds are dense enough that points have neighbours besides themselves: measured 1.7
  // to 94 pairs a point, so a search that found each point alone would fail.
  EXPECT_GT(pairs, n);
}

// A plate two layers thick (spacing 0.25 m, the paper's ice), jittered.
Cloud plate(std::mt19937& rng, double length, double width) {
  Cloud c;
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (double z = -0.375; z < 0; z += 0.25)
    for (double y = 0; y < width; y += 0.25)
      for (double x = 0; x < length; x += 0.25) c.add(x + jitter(rng), y + jitter(rng), z + jitter(rng));
  return c;
}

}  // namespace

TEST(CellList, AThinPlateGivesTheBruteForceNeighbours) {
  std::mt19937 rng(1);
  expect_neighbours_as_brute_force(plate(rng, 10, 5), 0.2475);
}

TEST(CellList, FloesDrivenDeepAndFarGiveTheBruteForceNeighbours) {
  // As late in a ship run: part of the plate pushed 10 m under the waterline (the vertical
  // folds), a few points scattered 200 m away and a lone point 1 km off (the horizontal folds
  // too). The box then needs about 3·10^8 cells of 0.2475 m for 1,700 points.
  std::mt19937 rng(2);
  Cloud c = plate(rng, 10, 5);
  std::uniform_real_distribution<double> depth(-10.0, -0.5), wide(-200.0, 200.0);
  for (std::size_t i = 0; i < c.x.size(); i += 3) c.z[i] = depth(rng);
  for (int k = 0; k < 40; ++k) c.add(wide(rng), wide(rng), -0.2);
  for (int k = 0; k < 5; ++k) c.add(1000.0 + 0.1 * k, 0.0, -0.2);  // five points in one far cluster
  expect_neighbours_as_brute_force(c, 0.2475);
}

TEST(CellList, FloesDrivenDeepOnlyFoldTheVerticalAndGiveTheBruteForceNeighbours) {
  // As in 5.4's field at its end: deep but not spread far, so only the vertical folds (43
  // layers of cells onto 8, which 43 is not a multiple of).
  std::mt19937 rng(3);
  Cloud c = plate(rng, 12, 10);
  std::uniform_real_distribution<double> depth(-10.0, -0.5);
  for (std::size_t i = 0; i < c.x.size(); i += 3) c.z[i] = depth(rng);
  expect_neighbours_as_brute_force(c, 0.2475);
}

TEST(CellList, ATallBlockWithAHorizonSizedCellGivesTheBruteForceNeighbours) {
  // The family search's use: a bulk specimen, cells of 3.015 dx.
  Cloud c;
  for (int k = 0; k < 41; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) c.add(0.005 * i, 0.005 * j, 0.005 * k);
  expect_neighbours_as_brute_force(c, 3.015 * 0.005);
}
