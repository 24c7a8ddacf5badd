// Directed bond updates per second of the PMB bond loop on the paper's compression specimen
// (14 x 14 x 35 points + two 3-layer loaders = 14 x 14 x 41 = 8,036 points, dx = 5 mm,
// delta = 3.015 dx), double precision. A bond counted once from each end.
//   ./build/bench/bench_bond_loop --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include "peri/lattice.hpp"
#include "peri/solid.hpp"

using namespace periship::peri;

namespace {

Solid compression_specimen() {
  Solid s;
  fill_box(s.points, Box{{0, 0, -0.015}, {0.07, 0.07, 0.19}}, 0.005, 0);
  s.build_bonds();
  // A small affine strain so the stretches are not all zero (no bond breaks at 1e-4).
  for (std::size_t i = 0; i < s.points.size(); ++i) s.points.z[i] *= 1.0 - 1e-4;
  return s;
}

template <bool Fracture>
void BM_BondLoop(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Solid s = compression_specimen();
  for (auto _ : state) {
    compute_bond_forces<Fracture>(s.material.law, s.points, s.bonds);
    benchmark::DoNotOptimize(s.points.fx.data());
    benchmark::ClobberMemory();
  }
  const double updates = static_cast<double>(s.bonds.size());
  state.counters["points"] = static_cast<double>(s.points.size());
  state.counters["bonds_per_point"] = updates / static_cast<double>(s.points.size());
  state.counters["bond_updates_per_s"] = benchmark::Counter(updates, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["per_core"] = benchmark::Counter(updates / static_cast<double>(state.range(0)),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_BondLoop<true>)->Name("BondLoop/fracture")->Arg(1)->Arg(2)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_BondLoop<false>)->Name("BondLoop/elastic")->Arg(1)->Arg(2)->UseRealTime()->MinTime(1.0);
BENCHMARK_MAIN();
