#pragma once
// Material points of the peridynamic solid, stored as struct-of-arrays so the bond loop reads
// contiguous coordinates and vectorises (as CabanaPD's Particles).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace periship::peri {

// Which points a pass over the points visits: all of them, or, when floes sleep
// (approx/sleeping_floes.hpp), only the awake or only the asleep ones.
struct PointFilter {
  const std::uint8_t* asleep = nullptr;  // per point, 1 if asleep; null: every point is awake
  bool visit_asleep = false;             // false: the awake points; true: the asleep ones
  bool visits(std::size_t i) const { return asleep ? (asleep[i] != 0) == visit_asleep : !visit_asleep; }
};

struct Particles {
  std::vector<double> x0, y0, z0;       // reference (undeformed) positions, m
  std::vector<double> x, y, z;          // current positions, m; the bond stretch is computed from these (eq 5)
  std::vector<double> vx, vy, vz;       // velocities, m/s
  std::vector<double> fx, fy, fz;       // force density, N/m^3 (bond + body forces), so that rho a = f (eq 1)
  std::vector<double> volume, spacing;  // m^3, and the lattice spacing, m (the point "size" of eq 16)
  std::vector<std::int32_t> body;       // the body (lattice fill) of each point; bonds never join two bodies

  std::size_t size() const { return x.size(); }
  // The arrays of doubles of p (a Particles or a const one), in the order above.
  template <class P>
  static auto doubles(P& p) {
    return std::array{&p.x0, &p.y0, &p.z0, &p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.fx, &p.fy, &p.fz, &p.volume, &p.spacing};
  }
  // Bytes the arrays hold (their capacity), for the memory report.
  std::size_t bytes() const {
    std::size_t n = 0;
    for (const auto* v : doubles(*this)) n += v->capacity() * sizeof(double);
    return n + body.capacity() * sizeof(std::int32_t);
  }

  void add(double px, double py, double pz, double dx, std::int32_t body_id) {
    const double values[] = {px, py, pz, px, py, pz, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, dx * dx * dx, dx};  // as doubles() lists them
    const auto arrays = doubles(*this);
    for (std::size_t a = 0; a < arrays.size(); ++a) arrays[a]->push_back(values[a]);
    body.push_back(body_id);
  }

  // The points whose flag in `drop` is false, in their order (before the bonds are built).
  Particles without(const std::vector<bool>& drop) const {
    Particles out;
    const auto from = doubles(*this);
    const auto to = doubles(out);
    for (std::size_t i = 0; i < size(); ++i) {
      if (drop[i]) continue;
      for (std::size_t a = 0; a < from.size(); ++a) to[a]->push_back((*from[a])[i]);
      out.body.push_back(body[i]);
    }
    return out;
  }

  // Gives back the slack the fills' push_back left (memory per point).
  void shrink_to_fit() {
    for (auto* v : doubles(*this)) v->shrink_to_fit();
    body.shrink_to_fit();
  }

  void reserve(std::size_t n) {
    for (auto* v : doubles(*this)) v->reserve(n);
    body.reserve(n);
  }
};

}  // namespace periship::peri
