#pragma once
// Ice-ice contact: a short-range repulsion between points that share no intact bond (points
// of different floes, or of one floe once the bonds between them broke), so floes push, slide
// over and pile up on each other. The law is contact_law.hpp's: on point i from point j at
// distance r < d (the contact distance), f_i = -c_sh (1 - r / d) V_j e_ij, e_ij = (y_j - y_i) / r,
// the same form as a bond's c s V_j, with U = 1/2 c_sh V_i V_j d (1 - r/d)^2; no damping, no cap.
//
// Candidates (pairs within d + skin) come from a cell list rebuilt only when a point has moved
// more than half the skin since the last build, so no pair closes more than the skin unseen.
// Pairs with an intact bond at a build are left out; one whose bond breaks later joins at the
// next build. That is safe while the skin is below the least gap such a pair still has to
// close: an intact bond (length >= dx) is longer than dx (1 - s0c), i.e. dx (1 - s0c - 0.9)
// = 0.097 dx beyond the contact distance; the default skin is 0.09 dx (checked at set-up).
#include <cstdint>
#include <vector>

#include "forces/contact_law.hpp"
#include "peri/bonds.hpp"
#include "peri/cell_list.hpp"
#include "peri/particles.hpp"
#include "peri/solid.hpp"

namespace periship::forces {

struct ContactOptions {
  // Contact distance d as a fraction of the pair's mean spacing: 0.9, the short-range distance
  // of Parks et al. 2008 (LAMMPS pair peri), so lattice neighbours dx apart do not touch.
  double distance_factor = 0.9;
  double stiffness_factor = 5.0;  // c_sh = 5 c (Madenci & Oterkus 2014; the paper, eq 23)
  double skin_factor = 0.09;      // skin / dx; must stay below (1 - s0c) - distance_factor (see above)
  double friction = 0.0;          // Coulomb mu against the sliding of i relative to j (contact_law.hpp)
};

class IceContact {
 public:
  // micromodulus: c of the ice (N/m^6); c_sh = stiffness_factor * c.
  IceContact(const ContactOptions& options, double micromodulus, double max_compressive_stretch);

  // Adds the contact force densities to p.fx/fy/fz; rebuilds the pair list when needed. Only
  // pairs of two points `which` visits (all by default; a pair with a sleeping point has no
  // force until the floe wakes, which its nearness does at the next decision).
  void add_forces(peri::Particles& p, const peri::Bonds& b, peri::PointFilter which = {});
  // The same while floes sleep: the awake points only, and the test of whether the list must
  // be rebuilt reads only the awake points' positions, unless active.sleeper_moves changed
  // since the last call (a sleeping point moves only when the sleeping floes catch up).
  void add_forces(peri::Particles& p, const peri::Bonds& b, const peri::Solid::ActivePoints& active);
  // Power of the friction at the last add_forces, W (<= 0): over the pairs in contact,
  // V_i f_t,ij . (v_i - v_j), the tangential force against the sliding (contact_law.hpp).
  double dissipation_power() const { return dissipation_power_; }
  void restore_dissipation_power(double power) { dissipation_power_ = power; }
  // Contact potential energy, J, of the current list.
  double potential_energy(const peri::Particles& p) const;
  // Pairs (i < j) within the contact distance now, from the current list.
  std::size_t pairs_in_contact(const peri::Particles& p) const;
  std::int64_t rebuilds() const { return list_.rebuilds; }
  // Calls f(i, j) for each pair (i < j) of the list closer than the contact distance plus
  // half the skin: the sleeping floes' "is anything touching". Every pair in contact (within
  // the contact distance) is in the list, which is rebuilt before any point moves half the
  // skin; pairs up to half a skin farther are seen while the list holds them.
  template <class F>
  void for_each_pair_within_reach(const peri::Particles& p, F&& f) const {
    const double factor = options_.distance_factor + 0.5 * options_.skin_factor;
    for_each_listed_pair([&](std::size_t i, std::size_t j) {
      const double d = factor * 0.5 * (p.spacing[i] + p.spacing[j]);
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      if (dx * dx + dy * dy + dz * dz < d * d) f(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
    });
  }

  // The pair list and the positions it was built at, for checkpoints: the list depends on the
  // bonds intact when it was built, so it is saved rather than rebuilt on resume.
  struct ListState {
    std::vector<std::int64_t> offset;
    std::vector<std::int32_t> other;
    std::vector<double> x, y, z;
    std::int64_t rebuilds = 0;
  };
  // Memory the list holds, bytes (summary.json memory), without copying it.
  std::size_t list_bytes() const {
    return list_.offset.capacity() * sizeof(std::int64_t) + (list_.other.capacity() + listed_.capacity()) * sizeof(std::int32_t) +
           (list_.x.capacity() + list_.y.capacity() + list_.z.capacity() + loss_.capacity()) * sizeof(double);
  }
  const ListState& list_state() const { return list_; }
  void restore_list(ListState s) {
    list_ = std::move(s);
    move_limit_points_ = 0;  // read the spacings again
    list_points();
    // Every point, as after a move of the sleeping floes: the same answer the run would give
    // (since the last full test only the awake points moved, or it was this test itself).
    sleeper_moves_seen_ = kMovesUnknown;
  }

  // Stiffness (N/m^4, as in the stable-step sum) that contacts can add to point i: a budget
  // of kContactsPerPoint springs c_sh V / d, the six faces of a lattice cell pressed at once.
  static constexpr double kContactsPerPoint = 6.0;
  double stiffness_budget(const peri::Particles& p, std::size_t i) const {
    return kContactsPerPoint * law_.stiffness * p.volume[i] / (options_.distance_factor * p.spacing[i]);
  }

  // The working arrays of a list build. A caller that builds again and again may keep them
  // against page faults (the benchmark does); IceContact does not, for memory (docs/performance.md).
  struct PairSearch {
    peri::CellList cells;
    std::vector<double> xyz;                      // positions (x, y, z) in the grid's bucket order
    std::vector<std::vector<std::int32_t>> part;  // per thread: its points' pairs
  };
  // All pairs i != j within `reach` that share no intact bond, per point in ascending j: the
  // list's content (public so the tests can compare it with a brute-force search). `reuse`:
  // working arrays kept from an earlier build (null: new ones).
  static void candidate_pairs(const peri::Particles& p, const peri::Bonds& b, double reach_factor,
                              std::vector<std::int64_t>& offset, std::vector<std::int32_t>& other, PairSearch* reuse = nullptr);

 private:
  void rebuild(const peri::Particles& p, const peri::Bonds& b);
  // ranges: the points that may have moved since the last full test (null: all of them).
  bool needs_rebuild(const peri::Particles& p, const peri::PointRanges* ranges) const;
  void list_points();  // listed_ from list_.offset
  // Calls f(i, j) for each pair (i < j) of the list.
  template <class F>
  void for_each_listed_pair(F&& f) const {
    for (std::size_t i = 0; i + 1 < list_.offset.size(); ++i)
      for (std::int64_t k = list_.offset[i]; k < list_.offset[i + 1]; ++k)
        if (static_cast<std::size_t>(list_.other[k]) > i) f(i, static_cast<std::size_t>(list_.other[k]));
  }
  // The forces of the listed pairs of two points `which` visits.
  void add_listed_forces(peri::Particles& p, peri::PointFilter which);

  ContactOptions options_;
  ContactLaw law_;
  ListState list_;                    // CSR, each pair stored from both ends (a gather); its build positions
  std::vector<std::int32_t> listed_;  // the points with at least one candidate, ascending
  std::vector<double> loss_;          // friction's power per listed point at the last call, W
  double dissipation_power_ = 0.0;
  // ActivePoints::sleeper_moves at the last call; when the count differs, the rebuild test
  // reads every point. kMovesUnknown (after a restore) differs from any count.
  static constexpr std::uint64_t kMovesUnknown = ~std::uint64_t{0};
  std::uint64_t sleeper_moves_seen_ = 0;
  mutable double move_limit2_ = 0.0;  // (half the skin times the least spacing)^2, read for move_limit_points_ points
  mutable std::size_t move_limit_points_ = 0;
};

}  // namespace periship::forces
