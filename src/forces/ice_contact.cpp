#include "forces/ice_contact.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "peri/cell_list.hpp"

namespace periship::forces {
namespace {

// Whether i and j share an intact bond (i's neighbours are sorted ascending).
bool intact_bond(const peri::Bonds& b, std::size_t i, std::int32_t j) {
  const peri::BondSlots bonds = b.of(i);
  std::int64_t lo = 0, hi = bonds.size();  // binary search for the first neighbour >= j
  while (lo < hi) {
    const std::int64_t mid = (lo + hi) / 2;
    if (b.neighbour[bonds[mid]] < j)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < bonds.size() && b.neighbour[bonds[lo]] == j && b.stiffness[bonds[lo]] != 0;
}

}  // namespace

IceContact::IceContact(const ContactOptions& o, double micromodulus, double max_compressive_stretch)
    : options_(o), law_{o.stiffness_factor * micromodulus, o.friction} {
  const double room = 1.0 - max_compressive_stretch - o.distance_factor;
  if (!(o.skin_factor > 0.0) || o.skin_factor > room)
    throw std::invalid_argument("contact skin " + std::to_string(o.skin_factor) +
                                " dx must be positive and at most 1 - s0c - distance factor = " + std::to_string(room) +
                                " dx, or a pair whose bond breaks could touch before the list is rebuilt");
}

void IceContact::candidate_pairs(const peri::Particles& p, const peri::Bonds& b, double reach_factor,
                                 std::vector<std::int64_t>& offset, std::vector<std::int32_t>& other, PairSearch* reuse) {
  PairSearch own;
  PairSearch& work = reuse ? *reuse : own;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  offset.assign(static_cast<std::size_t>(n) + 1, 0);
  other.clear();
  if (n == 0) return;
  const double max_dx = *std::max_element(p.spacing.begin(), p.spacing.end());
  work.cells.build(p.x, p.y, p.z, reach_factor * max_dx);
  const peri::CellList& cells = work.cells;
  // The positions in the grid's bucket order, so each of a point's (at most 18) candidate
  // ranges is read contiguously; gathering them from p.x by point index cost most of a build.
  const auto order = cells.sorted();
  // Interleaved (x, y, z): a point's nine ranges are then nine streams through memory, not 27.
  std::vector<double>& xyz = work.xyz;
  xyz.resize(3 * static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < n; ++s) {
    const auto j = static_cast<std::size_t>(order[static_cast<std::size_t>(s)]);
    xyz[3 * s] = p.x[j];
    xyz[3 * s + 1] = p.y[j];
    xyz[3 * s + 2] = p.z[j];
  }
  // A first test against the widest reach (exact where the spacing is uniform: 0.5 (s + s) is
  // s), then, for the few that pass, the pair's own reach and its bond.
  const double widest2 = (reach_factor * max_dx) * (reach_factor * max_dx);
  // Each thread takes a static share of the points in the grid's order (neighbours in space,
  // so the grid and positions it reads stay in cache; in index order a late, scattered field
  // missed them) and lists their pairs in that order, each point with pairs as [i, pairs...];
  // then they are copied into place, each point's pairs at its own offset. The list is the
  // same for any thread count.
  std::vector<std::vector<std::int32_t>>& part = work.part;
  part.resize(static_cast<std::size_t>(omp_get_max_threads()));
  for (auto& l : part) l.clear();
#pragma omp parallel
  {
    const std::int64_t threads = omp_get_num_threads(), me = omp_get_thread_num();
    const std::int64_t first = n * me / threads, last = n * (me + 1) / threads;
    auto& list = part[static_cast<std::size_t>(me)];
    std::vector<std::int32_t> mine;
    for (std::int64_t si = first; si < last; ++si) {
      const std::int32_t i = order[static_cast<std::size_t>(si)];
      mine.clear();
      const double xi = xyz[3 * si], yi = xyz[3 * si + 1], zi = xyz[3 * si + 2];
      // The arrays and the bound by value: captured by reference they were read again after
      // every candidate, as push_back might have changed them (a third of a build).
      cells.for_each_candidate_range(xi, yi, zi,
                                     [&, pts = xyz.data(), sorted = order.data(), widest2](std::int32_t lo, std::int32_t hi) {
                                       for (std::int32_t s = lo; s < hi; ++s) {
                                         const double dx = pts[3 * s] - xi, dy = pts[3 * s + 1] - yi, dz = pts[3 * s + 2] - zi;
                                         const double r2 = dx * dx + dy * dy + dz * dz;
                                         if (r2 >= widest2) continue;
                                         const std::int32_t j = sorted[s];
                                         if (j == i) continue;
                                         const double reach = reach_factor * 0.5 * (p.spacing[i] + p.spacing[j]);
                                         if (r2 >= reach * reach) continue;
                                         if (p.body[i] == p.body[j] && intact_bond(b, static_cast<std::size_t>(i), j)) continue;
                                         mine.push_back(j);
                                       }
                                     });
      const std::size_t kept = mine.size();
      if (kept == 0) continue;  // most points: nothing to write (offset holds 0)
      std::sort(mine.begin(), mine.end());
      list.push_back(i);  // [i, pairs...] for the copy below
      list.insert(list.end(), mine.begin(), mine.end());
      offset[static_cast<std::size_t>(i) + 1] = static_cast<std::int64_t>(kept);  // a count for now
    }
  }
  for (std::int64_t i = 0; i < n; ++i) offset[static_cast<std::size_t>(i) + 1] += offset[static_cast<std::size_t>(i)];
  other.resize(static_cast<std::size_t>(offset.back()));
  const auto parts = static_cast<std::int64_t>(part.size());
#pragma omp parallel for schedule(static, 1)
  for (std::int64_t t = 0; t < parts; ++t)
    for (std::size_t k = 0, size = part[static_cast<std::size_t>(t)].size(); k < size;) {
      const auto& list = part[static_cast<std::size_t>(t)];
      const auto i = static_cast<std::size_t>(list[k]);
      const auto count = static_cast<std::size_t>(offset[i + 1] - offset[i]);
      std::copy_n(list.begin() + static_cast<std::ptrdiff_t>(k + 1), count, other.begin() + offset[i]);
      k += 1 + count;
    }
}

void IceContact::rebuild(const peri::Particles& p, const peri::Bonds& b) {
  candidate_pairs(p, b, options_.distance_factor + options_.skin_factor, list_.offset, list_.other);
  list_.x = p.x;
  list_.y = p.y;
  list_.z = p.z;
  ++list_.rebuilds;
  list_points();
}

void IceContact::list_points() {
  listed_.clear();
  for (std::size_t i = 0; i + 1 < list_.offset.size(); ++i)
    if (list_.offset[i + 1] > list_.offset[i]) listed_.push_back(static_cast<std::int32_t>(i));
}

bool IceContact::needs_rebuild(const peri::Particles& p, const peri::PointRanges* ranges) const {
  if (list_.x.size() != p.size()) return true;
  if (move_limit_points_ != p.size()) {  // points keep their spacing: read it once, not every step
    const double limit = 0.5 * options_.skin_factor * *std::min_element(p.spacing.begin(), p.spacing.end());
    move_limit2_ = limit * limit;
    move_limit_points_ = p.size();
  }
  const double limit2 = move_limit2_;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict x0 = list_.x.data();
  const double* __restrict y0 = list_.y.data();
  const double* __restrict z0 = list_.z.data();
  auto moved_far = [&](std::int64_t first, std::int64_t last) {
    int far = 0;
#pragma omp simd reduction(| : far)
    for (std::int64_t i = first; i < last; ++i) {
      const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
      far |= dx * dx + dy * dy + dz * dz > limit2;
    }
    return far;
  };
  std::atomic<bool> far{false};
  peri::for_each_range(static_cast<std::int64_t>(p.size()), ranges, [&](std::int64_t first, std::int64_t last) {
    if (moved_far(first, last)) far.store(true, std::memory_order_relaxed);
  });
  return far.load();
}

void IceContact::add_forces(peri::Particles& p, const peri::Bonds& b, const peri::Solid::ActivePoints& active) {
  if (!active.some_asleep) {
    add_forces(p, b);
    return;
  }
  const bool all = active.sleeper_moves != sleeper_moves_seen_;
  if (needs_rebuild(p, all ? nullptr : &active.awake_ranges)) rebuild(p, b);
  sleeper_moves_seen_ = active.sleeper_moves;
  add_listed_forces(p, active.awake_points());
}

void IceContact::add_forces(peri::Particles& p, const peri::Bonds& b, peri::PointFilter which) {
  if (needs_rebuild(p, nullptr)) rebuild(p, b);
  add_listed_forces(p, which);
}

void IceContact::add_listed_forces(peri::Particles& p, peri::PointFilter which) {
  // Only the points with candidates: adding a zero sum to the others would change nothing
  // (their force, a bond sum started from +0, is never -0).
  const std::int64_t listed = static_cast<std::int64_t>(listed_.size());
  const double factor = options_.distance_factor;
  const ContactLaw law = law_;
  // Friction's power per listed point, summed below in point order (the same for any thread count).
  if (law.friction > 0.0) loss_.assign(static_cast<std::size_t>(listed), 0.0);
  double* const loss = loss_.data();
#pragma omp parallel for schedule(static)
  for (std::int64_t l = 0; l < listed; ++l) {
    const std::int64_t i = listed_[static_cast<std::size_t>(l)];
    if (!which.visits(static_cast<std::size_t>(i))) continue;
    double sx = 0.0, sy = 0.0, sz = 0.0;
    double lost = 0.0;  // sum over j of -g |u_t|^2, W/m^3
    for (std::int64_t k = list_.offset[i]; k < list_.offset[i + 1]; ++k) {
      const std::int32_t j = list_.other[k];
      if (!which.visits(static_cast<std::size_t>(j))) continue;
      const double d = factor * 0.5 * (p.spacing[i] + p.spacing[j]);
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= d * d || r2 == 0.0) continue;
      const double r = std::sqrt(r2);
      // Repulsive: along -e_ij; divided by r to scale (dx, dy, dz).
      const double fn = law.normal(ContactLaw::overlap(r, d), p.volume[j]);
      const double f = -fn / r;
      sx += f * dx;
      sy += f * dy;
      sz += f * dz;
      if (law.friction > 0.0) {  // antisymmetric in i, j like the normal force: action = reaction
        const double ex = dx / r, ey = dy / r, ez = dz / r;
        const double ux = p.vx[i] - p.vx[j], uy = p.vy[i] - p.vy[j], uz = p.vz[i] - p.vz[j];
        const double un = ux * ex + uy * ey + uz * ez;
        const double tx = ux - un * ex, ty = uy - un * ey, tz = uz - un * ez;
        const double t2 = tx * tx + ty * ty + tz * tz;
        const double g = law.slip_factor(fn, std::sqrt(t2));
        sx -= g * tx;
        sy -= g * ty;
        sz -= g * tz;
        lost -= g * t2;
      }
    }
    p.fx[i] += sx;
    p.fy[i] += sy;
    p.fz[i] += sz;
    if (law.friction > 0.0) loss[l] = p.volume[i] * lost;
  }
  // Each pair is listed from both ends, and f_ji = -f_ij: the pair's power f_ij . (v_i - v_j)
  // is half its two entries.
  double power = 0.0;
  for (const double w : loss_) power += w;
  dissipation_power_ = law.friction > 0.0 ? 0.5 * power : 0.0;
}

double IceContact::potential_energy(const peri::Particles& p) const {
  double u = 0.0;
  for_each_listed_pair([&](std::size_t i, std::size_t j) {
    const double d = options_.distance_factor * 0.5 * (p.spacing[i] + p.spacing[j]);
    const double r = std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]);
    if (r < d) u += law_.energy(p.volume[i], p.volume[j], d, ContactLaw::overlap(r, d));
  });
  return u;
}

std::size_t IceContact::pairs_in_contact(const peri::Particles& p) const {
  std::size_t count = 0;
  for_each_listed_pair([&](std::size_t i, std::size_t j) {
    const double d = options_.distance_factor * 0.5 * (p.spacing[i] + p.spacing[j]);
    if (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]) < d) ++count;
  });
  return count;
}

}  // namespace periship::forces
