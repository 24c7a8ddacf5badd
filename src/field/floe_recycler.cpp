#include "field/floe_recycler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "peri/cell_list.hpp"

namespace periship::field {

FloeRecycler::FloeRecycler(const peri::Solid& ice, std::int32_t first_body, std::size_t floes, double period, double clearance)
    : first_body_(first_body), period_(period), clearance_(clearance), moves_(floes, 0) {
  if (!(period > 0.0) || !(clearance > 0.0)) throw std::invalid_argument("floe recycler: period and clearance must be positive");
  const peri::Particles& p = ice.points;
  const std::int32_t last_body = first_body + static_cast<std::int32_t>(floes);
  const auto first = static_cast<std::size_t>(
      std::find_if(p.body.begin(), p.body.end(), [&](std::int32_t b) { return b >= first_body && b < last_body; }) -
      p.body.begin());
  // The floes' points are consecutive, floe after floe (fill_rubble); a floe the hull cut away
  // at the start keeps an empty range.
  first_point_.assign(floes + 1, first);
  std::size_t i = first;
  for (std::size_t f = 0; f < floes; ++f) {
    first_point_[f] = i;
    while (i < p.size() && p.body[i] == body(f)) ++i;
  }
  first_point_[floes] = i;
  built_x0_.assign(p.x0.begin() + static_cast<std::ptrdiff_t>(first), p.x0.begin() + static_cast<std::ptrdiff_t>(i));
  built_lo_.assign(floes, 0.0);
  target_.assign(floes, 0);
  for (std::size_t f = 0; f < floes; ++f)
    if (first_point_[f] < first_point_[f + 1])
      built_lo_[f] = *std::min_element(p.x0.begin() + static_cast<std::ptrdiff_t>(first_point_[f]),
                                       p.x0.begin() + static_cast<std::ptrdiff_t>(first_point_[f + 1]));
  const peri::Bonds& b = ice.bonds;
  bond_start_.reserve(i - first + 1);
  for (std::size_t j = first; j < i; ++j) {
    bond_start_.push_back(built_stiffness_.size());
    for (const std::int64_t k : b.of(j)) {
      built_stiffness_.push_back(b.stiffness[k]);
      built_inverse_length_.push_back(b.inverse_length[k]);
    }
  }
  bond_start_.push_back(built_stiffness_.size());
}

std::vector<std::size_t> FloeRecycler::ready(const peri::Solid& ice, double behind, double ahead) {
  const peri::Particles& p = ice.points;
  const std::size_t n = floes();
  // Each floe's box now, and whether it is wholly behind the line.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Box {
    double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  };
  std::vector<Box> now(n);
  for (std::size_t f = 0; f < n; ++f)
    for (std::size_t i = first_point(f); i < last_point(f); ++i) {
      const double q[3] = {p.x[i], p.y[i], p.z[i]};
      for (int a = 0; a < 3; ++a) {
        now[f].lo[a] = std::min(now[f].lo[a], q[a]);
        now[f].hi[a] = std::max(now[f].hi[a], q[a]);
      }
    }
  std::vector<std::size_t> out;
  std::fill(target_.begin(), target_.end(), 0);
  bool waited = false;
  std::vector<double> x, y, z;
  for (std::size_t f = 0; f < n; ++f) {
    if (first_point(f) == last_point(f) || !(now[f].hi[0] < behind)) continue;
    // The new place: the built shape, one more period on, or as many more as put it ahead (a
    // floe the bow carried far forward finds its next places behind the bow; they are the
    // channel the ship has made, no hole in the ice ahead).
    std::int64_t moves = moves_[f] + 1;
    const double built_front = built_lo_[f];
    if (built_front + static_cast<double>(moves) * period_ <= ahead)
      moves = std::max(moves, static_cast<std::int64_t>(std::floor((ahead - built_front) / period_)) + 1);
    const double shift = static_cast<double>(moves) * period_;
    x.clear();
    y.clear();
    z.clear();
    Box place;
    for (std::size_t i = first_point(f); i < last_point(f); ++i) {
      x.push_back(built_x0(i) + shift);
      y.push_back(p.y0[i]);
      z.push_back(p.z0[i]);
      const double q[3] = {x.back(), y.back(), z.back()};
      for (int a = 0; a < 3; ++a) {
        place.lo[a] = std::min(place.lo[a], q[a]);
        place.hi[a] = std::max(place.hi[a], q[a]);
      }
    }
    bool clear = place.lo[0] > ahead;
    if (clear) {
      const peri::CellList cells(x, y, z, clearance_);
      const double c2 = clearance_ * clearance_;
      const auto overlaps = [&](const Box& b) {
        for (int a = 0; a < 3; ++a)
          if (b.hi[a] < place.lo[a] - clearance_ || b.lo[a] > place.hi[a] + clearance_) return false;
        return true;
      };
      // Any point of the solid near the place: the other floes of this field by their boxes,
      // every other point one by one (few: the field is usually the whole solid).
      const auto near = [&](double qx, double qy, double qz) {
        bool hit = false;
        cells.for_each_candidate(qx, qy, qz, [&](std::int32_t s) {
          const double dx = x[s] - qx, dy = y[s] - qy, dz = z[s] - qz;
          hit |= dx * dx + dy * dy + dz * dz < c2;
        });
        return hit;
      };
      const auto near_point = [&](std::size_t j) { return near(p.x[j], p.y[j], p.z[j]); };
      for (std::size_t g = 0; g < n && clear; ++g) {
        if (g == f || !overlaps(now[g])) continue;
        if (target_[g] > moves_[g]) {  // accepted at this check: its new place, not where it is
          const double to = static_cast<double>(target_[g]) * period_;
          for (std::size_t j = first_point(g); j < last_point(g) && clear; ++j) clear = !near(built_x0(j) + to, p.y0[j], p.z0[j]);
          continue;
        }
        for (std::size_t j = first_point(g); j < last_point(g) && clear; ++j) clear = !near_point(j);
      }
      for (std::size_t j = 0; j < first_point_.front() && clear; ++j) clear = !near_point(j);
      for (std::size_t j = first_point_.back(); j < p.size() && clear; ++j) clear = !near_point(j);
    }
    if (!clear) {
      waited = true;
      continue;
    }
    out.push_back(f);
    target_[f] = moves;
    // The floes recycled at this check count as in their new places for the ones after them.
    now[f] = place;
  }
  waits_ += waited ? 1 : 0;
  return out;
}

void FloeRecycler::place(peri::Solid& ice, std::size_t f) const {
  const double shift = static_cast<double>(moves_[f]) * period_;
  for (std::size_t i = first_point(f); i < last_point(f); ++i) ice.points.x0[i] = built_x0(i) + shift;
}

peri::Vec3 FloeRecycler::recycle(peri::Solid& ice, const std::vector<std::size_t>& floes) {
  peri::Particles& p = ice.points;
  peri::Bonds& b = ice.bonds;
  peri::Vec3 dropped{0, 0, 0};
  for (const std::size_t f : floes) {
    moves_[f] = std::max(moves_[f] + 1, target_[f]);
    place(ice, f);
    for (std::size_t i = first_point(f); i < last_point(f); ++i) {
      p.x[i] = p.x0[i];
      p.y[i] = p.y0[i];
      p.z[i] = p.z0[i];
      p.vx[i] = p.vy[i] = p.vz[i] = 0.0;
      dropped[0] += p.volume[i] * p.fx[i];
      dropped[1] += p.volume[i] * p.fy[i];
      dropped[2] += p.volume[i] * p.fz[i];
      p.fx[i] = p.fy[i] = p.fz[i] = 0.0;
      std::size_t built = bond_start_[i - first_point_.front()];
      for (const std::int64_t k : b.of(i)) {
        b.stiffness[k] = built_stiffness_[built];
        b.inverse_length[k] = built_inverse_length_[built];
        ++built;
      }
      b.released_energy[i] = 0.0;
      ++b.break_count[i];
    }
    ++recycled_;
  }
  if (!floes.empty()) ++ice.active.sleeper_moves;
  return dropped;
}

void FloeRecycler::save(peri::StateOut& out) const {
  out.put("moves", std::span<const std::int64_t>(moves_));
  out.put("recycled", static_cast<double>(recycled_));
  out.put("waits", static_cast<double>(waits_));
}

void FloeRecycler::restore(const peri::StateIn& in, peri::Solid& ice) {
  moves_ = in.int64s("moves", static_cast<std::int64_t>(moves_.size()));
  recycled_ = static_cast<std::int64_t>(in.scalar("recycled"));
  waits_ = static_cast<std::int64_t>(in.scalar("waits"));
  for (std::size_t f = 0; f < floes(); ++f) place(ice, f);
}

}  // namespace periship::field
