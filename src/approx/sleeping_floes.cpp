#include "approx/sleeping_floes.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>

#include "peri/measures.hpp"

namespace periship::approx {

SleepingFloes::SleepingFloes(const SleepOptions& options, const peri::Solid& ice,
                             const std::vector<peri::BoundaryCondition>& conditions, ship::HullFootprint footprint,
                             const forces::WaterForces* water)
    : options_(options),
      footprint_(std::move(footprint)),
      water_(water),
      held_(ice.points.size(), 0),
      quiet_(ice.points.size(), 0),
      calm_(ice.points.size(), 0),
      floe_of_(ice.points.size(), -1),
      pieces_(ice.bonds),
      density_(ice.material.density),
      total_(ice.points.size()),
      awake_count_(ice.points.size()),
      deforming_count_(ice.points.size()),
      deforming_bonds_(static_cast<double>(ice.bonds.size())) {
  for (const auto& c : conditions)
    for (const std::size_t i : c.points) held_[i] = 1;
}

void SleepingFloes::rebuild_active(peri::Solid& ice) {
  auto& a = ice.active;
  touching_.clear();
  for (std::size_t f = 0; f < floes_.size(); ++f)
    if (floes_[f].touching) touching_.push_back(static_cast<std::int32_t>(f));
  a.some_asleep = floes_.size() > touching_.size();
  a.some_rigid = !touching_.empty();
  a.awake.clear();
  a.deforming.clear();
  for (std::size_t i = 0; i < floe_of_.size(); ++i) {
    const std::int32_t f = floe_of_[i];
    if (f < 0 || floes_[f].touching) a.awake.push_back(static_cast<std::int32_t>(i));
    if (f < 0 && a.some_rigid) a.deforming.push_back(static_cast<std::int32_t>(i));
  }
  a.awake_ranges = peri::ranges_of(a.awake, a.kMaxRange);
  a.deforming_ranges = peri::ranges_of(a.deforming, a.kMaxRange);
  a.asleep_flag.assign(a.some_asleep ? floe_of_.size() : 0, 0);
  for (const auto& floe : floes_)
    if (!floe.touching)
      for (const std::int32_t i : floe.points) a.asleep_flag[i] = 1;
  awake_count_ = a.awake.size();
  deforming_count_ = a.deforming_points().size();
  std::int64_t bonds = 0;
  for (const std::int32_t i : a.deforming_points()) bonds += ice.bonds.count[i];
  deforming_bonds_ = static_cast<double>(bonds);
}

void SleepingFloes::wake(std::size_t f, peri::Solid& ice) {
  RigidFloe& floe = floes_[f];
  const peri::Particles& p = ice.points;
  peri::Bonds& b = ice.bonds;
  for (const std::int32_t i : floe.points) {
    floe_of_[i] = -1;
    quiet_[i] = calm_[i] = 0;
    for (const std::int64_t k : b.of(i)) {
      if (!b.intact(k)) continue;
      const std::int32_t j = b.neighbour[k];
      // The bond loop's own arithmetic, so the piece wakes at rest to rounding (and with the
      // same length from both ends).
      b.set_length(k, peri::bond_distance(p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]));
    }
  }
  if (f + 1 != floes_.size()) {
    floes_[f] = std::move(floes_.back());
    for (const std::int32_t i : floes_[f].points) floe_of_[i] = static_cast<std::int32_t>(f);
  }
  floes_.pop_back();
  ++wakes_;
}

void SleepingFloes::release(const std::vector<std::int32_t>& points, peri::Solid& ice) {
  std::vector<std::uint8_t> dissolve(floes_.size(), 0);
  for (const std::int32_t i : points) {
    if (floe_of_[i] >= 0) dissolve[floe_of_[i]] = 1;
    quiet_[i] = calm_[i] = 0;
  }
  std::vector<RigidFloe> kept;
  for (std::size_t f = 0; f < floes_.size(); ++f) {
    if (!dissolve[f]) {
      kept.push_back(std::move(floes_[f]));
      continue;
    }
    for (const std::int32_t i : floes_[f].points) {
      floe_of_[i] = -1;
      quiet_[i] = calm_[i] = 0;
    }
  }
  floes_ = std::move(kept);
  for (std::size_t f = 0; f < floes_.size(); ++f)
    for (const std::int32_t i : floes_[f].points) floe_of_[i] = static_cast<std::int32_t>(f);
  pieces_.reset(ice.bonds);
  rebuild_active(ice);
  drag_power_ = evaluate(ice);  // the remaining sleeping floes' forces and drag power now
}

double SleepingFloes::evaluate(peri::Solid& ice) {
  peri::Particles& p = ice.points;
  for (const auto& floe : floes_)
    if (!floe.touching)
      for (const std::int32_t i : floe.points) p.fx[i] = p.fy[i] = p.fz[i] = 0.0;
  double power = 0.0;
  if (water_ && ice.active.some_asleep) {
    const double awake_power = water_->last_drag_power();  // the step's trapezoid rule needs it
    water_->add_forces(p, ice.bonds, ice.active.asleep_points());
    power = water_->last_drag_power();
    water_->restore_last_drag_power(awake_power);
  }
  const auto n = static_cast<std::int64_t>(floes_.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t f = 0; f < n; ++f)
    if (!floes_[f].touching) gather_wrench(p, floes_[f]);
  return power;
}

double SleepingFloes::advance(peri::Solid& ice, double dt) {
  if (!ice.active.some_asleep) return 0.0;
  peri::Particles& p = ice.points;
  const auto n = static_cast<std::int64_t>(floes_.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t f = 0; f < n; ++f) {
    RigidFloe& floe = floes_[f];
    if (floe.touching) continue;
    half_kick(floe, dt);
    drift(floe, dt);
    write_motion(floe, p);  // velocities at the half step, as the drag sees them in a Verlet step
  }
  ++ice.active.sleeper_moves;  // their points moved outside the step
  const double power = evaluate(ice);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t f = 0; f < n; ++f) {
    if (floes_[f].touching) continue;
    half_kick(floes_[f], dt);
    write_velocities(floes_[f], p);
  }
  const double work = 0.5 * dt * (drag_power_ + power);  // trapezoid rule, as for the awake points
  drag_power_ = power;
  return work;
}

template <class Move>
void SleepingFloes::each_rigid(Move move) {
  const auto n = static_cast<std::int64_t>(touching_.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t t = 0; t < n; ++t) move(floes_[touching_[t]]);
}

void SleepingFloes::rigid_first_half(peri::Solid& ice, double dt) {
  each_rigid([&p = ice.points, dt](RigidFloe& floe) {
    half_kick(floe, dt);
    drift(floe, dt);
    write_motion(floe, p);  // velocities at the half step, as the drag sees the deforming points'
    for (const std::int32_t i : floe.points) p.fx[i] = p.fy[i] = p.fz[i] = 0.0;  // the bond loop does not write them
  });
}

void SleepingFloes::rigid_second_half(peri::Solid& ice, double dt) {
  each_rigid([&p = ice.points, dt](RigidFloe& floe) {
    gather_wrench(p, floe);
    half_kick(floe, dt);
    write_velocities(floe, p);
  });
}

SleepingFloes::Outcome SleepingFloes::update(peri::Solid& ice, const forces::IceContact* contact, const ship::Pose& pose,
                                             double dt) {
  record_.steps += 1;
  const auto step = static_cast<std::int64_t>(record_.steps);
  record_.fraction_sum += awake_fraction();
  record_.least_fraction = std::min(record_.least_fraction, awake_fraction());
  record_.bond_updates += deforming_bonds_;
  record_.deforming_sum += deforming_fraction();
  Outcome out;
  if (!options_.enabled || step % options_.check_every != 0) return out;
  out.drag_work = advance(ice, static_cast<double>(options_.check_every) * dt);  // the floes to now
  peri::Particles& p = ice.points;
  const std::size_t n = p.size();
  const std::vector<std::int32_t>& piece = pieces_.update(ice.bonds);
  // Per piece (indexed by its label): near the hull or held (stays or becomes awake), touched
  // by another piece, loaded towards breaking (rigid_touching only), and its size.
  std::vector<std::uint8_t> near(n, 0), busy(n, 0), touched(n, 0), loaded(n, 0), strained;
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i) near[i] = footprint_.near(pose, p.x[i], p.y[i], p.z[i]);
  std::vector<std::int32_t> size(n, 0);
  std::size_t near_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    busy[piece[i]] |= near[i] | held_[i];
    ++size[piece[i]];
    near_count += near[i];
  }
  near_sum_ += static_cast<double>(near_count) / static_cast<double>(n);
  if (contact)
    contact->for_each_pair_within_reach(p, [&](std::int32_t i, std::int32_t j) {
      if (piece[i] != piece[j]) touched[piece[i]] = touched[piece[j]] = 1;
    });
  const bool rigid = options_.rigid_touching;
  if (!rigid)
    for (std::size_t l = 0; l < n; ++l) busy[l] |= touched[l];
  else {
    // A deforming point by its bonds' stretches, a rigid floe's by its force density; the
    // sleeping floes carry no load but the water's.
    strained.assign(n, 0);
    const peri::PmbLaw& law = ice.material.law;
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::int64_t i = 0; i < count; ++i) {
      const std::int32_t f = floe_of_[i];
      if (near[i] || (f >= 0 && !floes_[f].touching)) continue;
      strained[i] = f < 0 ? peri::any_bond_beyond(p, ice.bonds, law, i, options_.rigid_below)
                          : peri::load_stretch_fraction(p, ice.bonds, law, i) >= options_.rigid_below;
    }
    for (std::size_t i = 0; i < n; ++i) loaded[piece[i]] |= strained[i];
  }

  double& dropped = out.energy_dropped;
  bool changed = false;
  for (std::size_t f = floes_.size(); f-- > 0;) {
    RigidFloe& floe = floes_[f];
    const std::int32_t l = piece[floe.points.front()];
    if (busy[l] || loaded[l]) {
      for (const std::int32_t i : floe.points)  // before the lengths are reset
        dropped += peri::elastic_energy_of_point(ice.points, ice.bonds, ice.material.law, i);
      wake(f, ice);
      changed = true;
      continue;
    }
    if (!rigid) continue;
    const std::int64_t quiet = touched[l] ? 0 : quiet_[floe.points.front()] + 1;
    for (const std::int32_t i : floe.points) quiet_[i] = quiet;
    if (!floe.touching && touched[l]) {  // asleep, touched far from the hull: moves every step now
      floe.touching = true;
      ++rigid_turns_;
      changed = true;
    } else if (floe.touching && quiet >= options_.quiet_checks) {  // untouched long enough: to sleep
      floe.touching = false;
      ++sleeps_;
      changed = true;
    }
  }
  // Deforming pieces: count the calm and the quiet decisions; a piece leaves peridynamics once
  // all its points have enough calm ones, to sleep if they also have enough quiet ones (without
  // rigid_touching, calm is quiet: touched pieces are busy).
  constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
  std::vector<std::int64_t> least_quiet(n, kNever), least_calm(n, kNever);
  for (std::size_t i = 0; i < n; ++i) {
    if (floe_of_[i] >= 0) continue;
    const std::int32_t l = piece[i];
    const bool calm = !busy[l] && !loaded[l];
    calm_[i] = calm ? calm_[i] + 1 : 0;
    quiet_[i] = calm && !touched[l] ? quiet_[i] + 1 : 0;
    least_quiet[l] = std::min(least_quiet[l], quiet_[i]);
    least_calm[l] = std::min(least_calm[l], calm_[i]);
  }
  std::map<std::int32_t, std::vector<std::int32_t>> members;  // piece label (its least point) -> points
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t l = piece[i];
    if (floe_of_[i] >= 0 || busy[l] || loaded[l] || size[l] < options_.min_points || least_calm[l] < options_.quiet_checks)
      continue;
    members[l].push_back(static_cast<std::int32_t>(i));
  }
  for (auto& [label, points] : members) {
    RigidFloe floe;
    if (!make_rigid_floe(p, density_, std::move(points), floe)) continue;
    dropped += kinetic_energy_beyond_rigid(p, density_, floe);
    write_velocities(floe, p);
    floe.touching = least_quiet[label] < options_.quiet_checks;
    ++(floe.touching ? rigid_turns_ : sleeps_);
    for (const std::int32_t i : floe.points) floe_of_[i] = static_cast<std::int32_t>(floes_.size());
    floes_.push_back(std::move(floe));
    changed = true;
  }
  if (changed) {
    rebuild_active(ice);
    drag_power_ = evaluate(ice);  // the new set's forces and drag power at this time
  }
  return out;
}

namespace {
// A floe's arrays: the per-floe ones stacked floe after floe, the per-point ones likewise.
using Matrix = Eigen::Matrix3d RigidFloe::*;
using Vector = Eigen::Vector3d RigidFloe::*;
using Places = std::vector<double> RigidFloe::*;
const std::pair<const char*, Matrix> kMatrices[] = {{"inverse_inertia_body", &RigidFloe::inverse_inertia_body},
                                                    {"rotation", &RigidFloe::rotation}};
const std::pair<const char*, Vector> kVectors[] = {{"centre", &RigidFloe::centre},
                                                   {"velocity", &RigidFloe::velocity},
                                                   {"angular_momentum", &RigidFloe::angular_momentum},
                                                   {"force", &RigidFloe::force},
                                                   {"torque", &RigidFloe::torque}};
const std::pair<const char*, Places> kPlaces[] = {{"rx", &RigidFloe::rx}, {"ry", &RigidFloe::ry}, {"rz", &RigidFloe::rz}};
}  // namespace

void SleepingFloes::save(peri::StateOut& out) const {
  std::vector<std::int64_t> sizes, points;
  std::vector<double> mass;
  for (const auto& f : floes_) {
    sizes.push_back(static_cast<std::int64_t>(f.points.size()));
    mass.push_back(f.mass);
    points.insert(points.end(), f.points.begin(), f.points.end());
  }
  out.put("floe_points", std::span<const std::int64_t>(sizes));
  out.put("points", std::span<const std::int64_t>(points));
  out.put("mass", std::span<const double>(mass));
  const auto put_stacked = [&](const char* name, auto member) {  // a matrix, vector or place list per floe
    std::vector<double> v;
    for (const auto& f : floes_) v.insert(v.end(), std::data(f.*member), std::data(f.*member) + std::size(f.*member));
    out.put(name, std::span<const double>(v));
  };
  for (const auto& [name, m] : kMatrices) put_stacked(name, m);
  for (const auto& [name, a] : kVectors) put_stacked(name, a);
  for (const auto& [name, r] : kPlaces) put_stacked(name, r);
  std::vector<std::int64_t> touching;
  for (const auto& f : floes_) touching.push_back(f.touching ? 1 : 0);
  out.put("touching", std::span<const std::int64_t>(touching));
  out.put("quiet", std::span<const std::int64_t>(quiet_));
  out.put("calm", std::span<const std::int64_t>(calm_));
  out.put("rigid_turns", static_cast<double>(rigid_turns_));
  out.put("near_sum", near_sum_);
  out.put("sleeps", static_cast<double>(sleeps_));
  out.put("wakes", static_cast<double>(wakes_));
  out.put("record", std::span<const double>(std::vector<double>{record_.steps, record_.fraction_sum, record_.least_fraction,
                                                                record_.bond_updates, record_.deforming_sum}));
  out.put("drag_power", drag_power_);
}

void SleepingFloes::restore(const peri::StateIn& in, peri::Solid& ice) {
  const auto sizes = in.int64s("floe_points");
  const auto n = static_cast<std::int64_t>(sizes.size());
  const std::int64_t total = std::accumulate(sizes.begin(), sizes.end(), std::int64_t{0});
  const auto points = in.int64s("points", total);
  const auto mass = in.doubles("mass", n);
  floes_.assign(sizes.size(), RigidFloe{});
  std::int64_t first = 0;
  for (std::size_t f = 0; f < floes_.size(); ++f) {
    floes_[f].mass = mass[f];
    floes_[f].points.assign(points.begin() + first, points.begin() + first + sizes[f]);
    for (const auto& [name, r] : kPlaces) (floes_[f].*r).resize(static_cast<std::size_t>(sizes[f]));
    first += sizes[f];
  }
  const auto get_stacked = [&](const char* name, auto member, std::int64_t count) {  // as save's put_stacked
    const auto v = in.doubles(name, count);
    auto from = v.begin();
    for (auto& f : floes_) {
      std::copy_n(from, std::size(f.*member), std::data(f.*member));
      from += static_cast<std::ptrdiff_t>(std::size(f.*member));
    }
  };
  for (const auto& [name, m] : kMatrices) get_stacked(name, m, 9 * n);
  for (const auto& [name, a] : kVectors) get_stacked(name, a, 3 * n);
  for (const auto& [name, r] : kPlaces) get_stacked(name, r, total);
  const auto touching = in.int64s("touching", n);
  for (std::size_t f = 0; f < floes_.size(); ++f) floes_[f].touching = touching[f] != 0;
  quiet_ = in.int64s("quiet", static_cast<std::int64_t>(ice.points.size()));
  calm_ = in.int64s("calm", static_cast<std::int64_t>(ice.points.size()));
  rigid_turns_ = static_cast<std::int64_t>(in.scalar("rigid_turns"));
  near_sum_ = in.scalar("near_sum");
  sleeps_ = static_cast<std::int64_t>(in.scalar("sleeps"));
  wakes_ = static_cast<std::int64_t>(in.scalar("wakes"));
  const auto r = in.doubles("record", 5);
  record_ = {r[0], r[1], r[2], r[3], r[4]};
  drag_power_ = in.scalar("drag_power");
  std::fill(floe_of_.begin(), floe_of_.end(), -1);
  for (std::size_t f = 0; f < floes_.size(); ++f)
    for (const std::int32_t i : floes_[f].points) floe_of_[i] = static_cast<std::int32_t>(f);
  pieces_.reset(ice.bonds);
  rebuild_active(ice);
  ++ice.active.sleeper_moves;  // the restored floes' points
}

}  // namespace periship::approx
