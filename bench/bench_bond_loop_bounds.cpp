// How much faster any rewrite of the bond loop's arithmetic could make it, on the paper's
// field (51,200 points, 47 directed bonds a point, docs/performance.md "Session 8"): the
// production loop against two loops that are not the model, only bounds:
//  - full_groups: the production loop itself on families cut to whole groups of 8 bonds (each
//    point's remainder of 0-7 bonds, which the compiler does one at a time, left out),
//    counted by the bonds it does: the rate with no per-point remainder;
//  - positions_only: reads each neighbour's position and the bond's stiffness and sums
//    stiffness x |xi|^2, no square root, division or fracture test: the rate of the gathers
//    and streams alone, a floor no arithmetic change can pass.
// Rates in directed bond updates per second (one thread, then two); the machine drifts, so
// interleave repetitions and read the medians:
//   ./build/bench/bench_bond_loop_bounds --benchmark_counters_tabular=true
//       --benchmark_repetitions=6 --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include "app/model.hpp"
#include "peri/bond_forces.hpp"
#include "scene/scene.hpp"

using namespace periship;

namespace {

const char* kCase = R"(name: bounds
bodies:
  - {name: rubble, shape: rubble, spacing: 0.25 m, channel: {x_min: 0 m, y_min: -20 m, length: 50 m, width: 40 m},
     thickness: 0.5 m, concentration: 0.8, mean_floe_area: 30 m^2, seed: 1}
water: {level: 0 m}
solver: {end_time: 1 s}
)";

struct Field {
  scene::Scene sc = scene::read_scene_string(kCase, "bounds.yaml", {});
  app::Model m = app::build_model(sc);
  Field() {  // a small strain so the stretches are not zero (nothing breaks at 1e-4)
    auto& p = m.solid.points;
    for (std::size_t i = 0; i < p.size(); ++i) p.z[i] *= 1.0 - 1e-4;
  }
};
Field& field() {
  static Field f;
  return f;
}

// Each point's first bonds in whole groups of 8, as a family of their own.
peri::Bonds whole_groups_of(const peri::Bonds& b) {
  peri::Bonds out;
  out.offset.push_back(0);
  for (std::size_t i = 0; i < b.points(); ++i) {
    const std::int64_t first = b.offset[i], keep = (b.offset[i + 1] - first) & ~std::int64_t{7};
    for (std::int64_t k = first; k < first + keep; ++k) {
      out.neighbour.push_back(b.neighbour[k]);
      out.length.push_back(b.length[k]);
      out.stiffness.push_back(b.stiffness[k]);
    }
    out.offset.push_back(static_cast<std::int64_t>(out.neighbour.size()));
  }
  return out;
}

// Reads each neighbour's position and the bond's stiffness and sums stiffness x |xi|^2.
void positions_only(peri::Solid& s) {
  auto& p = s.points;
  const auto& b = s.bonds;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  double* __restrict fx = p.fx.data();
  const std::int64_t* __restrict offset = b.offset.data();
  const std::int32_t* __restrict nbr = b.neighbour.data();
  const peri::BondStiffness* __restrict stiffness = b.stiffness.data();
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    double sum = 0;
#pragma omp simd reduction(+ : sum)
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k) {
      const std::int32_t j = nbr[k];
      const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
      sum += stiffness[k] * (dx * dx + dy * dy + dz * dz);
    }
    fx[i] = sum;
  }
}

void BM_Production(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& m = field().m;
  for (auto _ : state) {
    m.solid.compute_bond_forces();
    benchmark::ClobberMemory();
  }
  state.counters["bond_updates_per_s"] =
      benchmark::Counter(static_cast<double>(m.solid.bonds.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_FullGroups(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& solid = field().m.solid;
  peri::Bonds groups = whole_groups_of(solid.bonds);
  for (auto _ : state) {
    peri::compute_bond_forces<true>(solid.material.law, solid.points, groups);
    benchmark::ClobberMemory();
  }
  state.counters["bond_updates_per_s"] =
      benchmark::Counter(static_cast<double>(groups.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_PositionsOnly(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& solid = field().m.solid;
  for (auto _ : state) {
    positions_only(solid);
    benchmark::ClobberMemory();
  }
  state.counters["bond_updates_per_s"] =
      benchmark::Counter(static_cast<double>(solid.bonds.size()), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_Production)->Name("BondLoopBound/production")->Arg(1)->Arg(2)->UseRealTime()->MinTime(0.5);
BENCHMARK(BM_FullGroups)->Name("BondLoopBound/full_groups")->Arg(1)->Arg(2)->UseRealTime()->MinTime(0.5);
BENCHMARK(BM_PositionsOnly)->Name("BondLoopBound/positions_only")->Arg(1)->Arg(2)->UseRealTime()->MinTime(0.5);
BENCHMARK_MAIN();
