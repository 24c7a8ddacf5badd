// Cost of each force stage of a coupled substep on the paper's field (51,200 points, 50 m x
// 40 m, C = 0.8, A = 30 m^2, dx = 0.25 m) with the full-scale container bow 5 m into it: the
// bond loop, ice-ice contact, ship-ice contact and the water. Seconds per pass; compare the
// stages with the bond loop ("share" = stage / (sum of the four)). Also: the ship-ice contact
// with the bow further in (hull_contact_at/THREADS/METRES: the hull moved METRES further over
// the undisturbed field, so more points are near its surface, as later in case 5.1; and
// hull_contact_moving, the same with the hull advancing as in the run), and one
// build of the ice-ice pair list (ice_contact_list, rebuilt whenever a point has moved half
// the skin).
//   ./build/bench/bench_stages --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include "run/model.hpp"
#include "run/run_coupled.hpp"
#include "scene/scene.hpp"
#include "ship/build_ship.hpp"

using namespace periship;

namespace {

const char* kCase = R"(name: stages
bodies:
  - {name: rubble, shape: rubble, spacing: 0.25 m, channel: {x_min: 0 m, y_min: -20 m, length: 50 m, width: 40 m},
     thickness: 0.5 m, concentration: 0.8, mean_floe_area: 30 m^2, seed: 1}
water: {level: 0 m}
ship:
  hull: {kind: container_bow, length: 230 m, triangle_size: 1 m}
  speed: 3.6 m/s
  start_x: -110 m
solver: {end_time: 1 s}
)";

struct Setup {
  scene::Scene sc = scene::read_scene_string(kCase, "stages.yaml", {});
  run::Model m = run::build_model(sc);
  ship::ShipDerived derived = ship::derive_ship(*sc.ship);
  ship::Ship vessel{ship::body_config(*sc.ship, derived), ship::motion_config(*sc.ship, derived)};
  coupling::HullContact hull = run::hull_contact_for(sc, m, vessel.body().body_mesh());
};

Setup& setup() {
  static Setup s;
  return s;
}

void report(benchmark::State& state) {
  state.counters["points"] = static_cast<double>(setup().m.solid.points.size());
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(setup().m.solid.points.size()),
                                                      benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Bonds(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& s = setup();
  for (auto _ : state) s.m.solid.compute_bond_forces();
  report(state);
}
void BM_IceContact(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& s = setup();
  for (auto _ : state) s.m.ice_contact->add_forces(s.m.solid.points, s.m.solid.bonds);
  report(state);
}
void BM_HullContact(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& s = setup();
  const auto& b = s.vessel.body();
  std::size_t touching = 0;
  for (auto _ : state)
    touching = s.hull.add_forces(s.m.solid.points, b.pose(), b.linear_velocity(), b.angular_velocity()).points_in_contact;
  report(state);
  state.counters["in_contact"] = static_cast<double>(touching);
  state.counters["triangles"] = static_cast<double>(s.derived.triangles);
}
// A fresh copy of the hull contact, called once at the set-up pose (the bow 5 m in, as a
// run starts): the contact's per-point memory (who touched, who may skip) then matches a run
// rather than whatever an earlier benchmark left.
coupling::HullContact primed_hull() {
  auto& s = setup();
  coupling::HullContact hull = s.hull;
  const auto& b = s.vessel.body();
  hull.add_forces(s.m.solid.points, b.pose(), b.linear_velocity(), b.angular_velocity());
  return hull;
}
void BM_HullContactAt(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& s = setup();
  coupling::HullContact hull = primed_hull();
  const auto& b = s.vessel.body();
  ship::Pose pose = b.pose();
  pose.translation.x() += static_cast<double>(state.range(1));
  std::size_t touching = 0;
  for (auto _ : state)
    touching = hull.add_forces(s.m.solid.points, pose, b.linear_velocity(), b.angular_velocity()).points_in_contact;
  report(state);
  state.counters["in_contact"] = static_cast<double>(touching);
}
// As hull_contact_at, with the hull advancing 0.29 mm a pass (3.6 m/s over case 5.1's step of
// 8e-5 s), so each point's clearance runs out as it would in the run (at a fixed pose every
// point not touching skips its search after the first pass).
void BM_HullContactMoving(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& s = setup();
  coupling::HullContact hull = primed_hull();
  const auto& b = s.vessel.body();
  ship::Pose pose = b.pose();
  pose.translation.x() += static_cast<double>(state.range(1));
  std::size_t touching = 0;
  for (auto _ : state) {
    pose.translation.x() += 3.6 * 8e-5;
    touching = hull.add_forces(s.m.solid.points, pose, b.linear_velocity(), b.angular_velocity()).points_in_contact;
  }
  report(state);
  state.counters["in_contact"] = static_cast<double>(touching);
}
void BM_IceContactList(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& s = setup();
  std::vector<std::int64_t> offset;
  std::vector<std::int32_t> other;
  forces::IceContact::PairSearch work;  // kept from build to build, as IceContact does
  for (auto _ : state) forces::IceContact::candidate_pairs(s.m.solid.points, s.m.solid.bonds, 0.99, offset, other, &work);
  report(state);
}
void BM_Water(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  auto& s = setup();
  for (auto _ : state) s.m.water->add_forces(s.m.solid.points, s.m.solid.bonds);
  report(state);
}

}  // namespace

BENCHMARK(BM_Bonds)->Name("Stage/bonds")->Arg(1)->Arg(2)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_IceContact)->Name("Stage/ice_contact")->Arg(1)->Arg(2)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_HullContact)->Name("Stage/hull_contact")->Arg(1)->Arg(2)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_HullContactAt)->Name("Stage/hull_contact_at")->ArgsProduct({{1, 2}, {20, 40}})->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_HullContactMoving)->Name("Stage/hull_contact_moving")->ArgsProduct({{1, 2}, {20, 40}})->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_IceContactList)->Name("Stage/ice_contact_list")->Arg(1)->Arg(2)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_Water)->Name("Stage/water")->Arg(1)->Arg(2)->UseRealTime()->MinTime(1.0);
BENCHMARK_MAIN();
