// How much faster any rewrite of the bond loop's arithmetic could make it, on the paper's
// field (51,200 points, 47 directed bonds a point, docs/performance.md "Session 8"): the
// production loop against two loops that are not the model, only bounds:
//  - full_groups: the same arithmetic over each point's bonds in whole groups of 8 only (its
//    remainder of 0-7 bonds, which the compiler does one at a time, left out), counted by the
//    bonds it does: the rate with no per-point remainder;
//  - positions_only: reads each neighbour's position and the bond's stiffness and sums
//    stiffness x |xi|^2, no square root, division or fracture test: the rate of the gathers
//    and streams alone, a floor no arithmetic change can pass.
// Rates in directed bond updates per second (one thread, then two); the machine drifts, so
// interleave repetitions and read the medians:
//   ./build/bench/bench_bond_loop_bounds --benchmark_counters_tabular=true
//       --benchmark_repetitions=6 --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <limits>

#include "app/model.hpp"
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

enum class Variant { FullGroups, PositionsOnly };

// Returns the bonds done; `breaking` counts the points with a bond past its limit (none here),
// which keeps the fracture test's result in use.
template <Variant V>
double bound_loop(peri::Solid& s, double& breaking) {
  auto& p = s.points;
  const auto& b = s.bonds;
  const auto& law = s.material.law;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  const std::int64_t* __restrict offset = b.offset.data();
  const std::int32_t* __restrict nbr = b.neighbour.data();
  const double* __restrict length = b.length.data();
  const peri::BondStiffness* __restrict stiffness = b.stiffness.data();
  const auto n = static_cast<std::int64_t>(p.size());
  double done = 0, broke = 0;
#pragma omp parallel for schedule(static) reduction(+ : done, broke)
  for (std::int64_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    double sx = 0, sy = 0, sz = 0, worst = -std::numeric_limits<double>::infinity();
    const std::int64_t first = offset[i];
    const std::int64_t last = V == Variant::FullGroups ? first + ((offset[i + 1] - first) & ~std::int64_t{7}) : offset[i + 1];
#pragma omp simd reduction(+ : sx, sy, sz) reduction(max : worst)
    for (std::int64_t k = first; k < last; ++k) {
      const std::int32_t j = nbr[k];
      const double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
      const double r2 = dx * dx + dy * dy + dz * dz;
      if constexpr (V == Variant::PositionsOnly) {
        sx += stiffness[k] * r2;
      } else {  // the production loop's body (peri/bond_forces.hpp)
        const double r = std::sqrt(r2);
        const double s_ = (r - length[k]) / length[k];
        double kb = stiffness[k];
        const double over = law.excess(s_);
        const double live_over = kb != 0.0 ? over : -std::numeric_limits<double>::infinity();
        kb = over > 0.0 ? 0.0 : kb;
        worst = live_over > worst ? live_over : worst;
        const double f = law.force(s_, kb) / r;
        sx += f * dx;
        sy += f * dy;
        sz += f * dz;
      }
    }
    done += static_cast<double>(last - first);
    broke += worst > 0.0 ? 1.0 : 0.0;
    fx[i] = sx;
    fy[i] = sy;
    fz[i] = sz;
  }
  breaking = broke;
  return done;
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

template <Variant V>
void BM_Bound(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& m = field().m;
  double done = 0, breaking = 0;
  for (auto _ : state) {
    done = bound_loop<V>(m.solid, breaking);
    benchmark::ClobberMemory();
  }
  state.counters["bond_updates_per_s"] = benchmark::Counter(done, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["breaking_points"] = breaking;
}

}  // namespace

BENCHMARK(BM_Production)->Name("BondLoopBound/production")->Arg(1)->Arg(2)->UseRealTime()->MinTime(0.5);
BENCHMARK(BM_Bound<Variant::FullGroups>)->Name("BondLoopBound/full_groups")->Arg(1)->Arg(2)->UseRealTime()->MinTime(0.5);
BENCHMARK(BM_Bound<Variant::PositionsOnly>)->Name("BondLoopBound/positions_only")->Arg(1)->Arg(2)->UseRealTime()->MinTime(0.5);
BENCHMARK_MAIN();
