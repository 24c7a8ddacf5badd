#include "coupling/hull_panels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace periship::coupling {

using ship::Vec3;

double masterson_frederking_pressure(double area) {
  if (!(area > 0.0)) throw std::invalid_argument("masterson_frederking_pressure: area must be > 0 m^2");
  return 7.4e6 * std::pow(std::min(area, 10.0), -0.7);
}

namespace {

// A convex polygon from a triangle clipped by axis-aligned half-spaces: at most 3 + one
// vertex per clip (the side, two x and two z bounds).
struct Polygon {
  std::array<Vec3, 10> v;
  int n = 0;
};

// The part of `in` with keep_above ? q[axis] >= bound : q[axis] <= bound (Sutherland-Hodgman).
Polygon clip(const Polygon& in, int axis, double bound, bool keep_above) {
  Polygon out;
  for (int k = 0; k < in.n; ++k) {
    const Vec3& a = in.v[k];
    const Vec3& b = in.v[(k + 1) % in.n];
    const double da = keep_above ? a[axis] - bound : bound - a[axis];
    const double db = keep_above ? b[axis] - bound : bound - b[axis];
    if (da >= 0.0) out.v[out.n++] = a;
    if ((da >= 0.0) != (db >= 0.0)) out.v[out.n++] = a + (b - a) * (da / (da - db));
  }
  return out;
}

double polygon_area(const Polygon& p) {
  Vec3 twice = Vec3::Zero();
  for (int k = 1; k + 1 < p.n; ++k) twice += (p.v[k] - p.v[0]).cross(p.v[k + 1] - p.v[0]);
  return 0.5 * twice.norm();
}

long cell_index(double q, double origin, double cell, long cells) {
  return std::clamp(static_cast<long>(std::floor((q - origin) / cell)), 0L, cells - 1);
}

// Calls f(c, piece) for each cell c of side `cell` along `axis` that polygon p crosses, with
// the piece of p in it. The outermost cells are not clipped on their outer edge: p lies within
// them, so each piece lands in exactly one cell whatever the rounding at a cell edge.
template <class F>
void for_each_slab(const Polygon& p, int axis, double origin, double cell, long cells, F&& f) {
  double lo = p.v[0][axis], hi = lo;
  for (int k = 1; k < p.n; ++k) lo = std::min(lo, p.v[k][axis]), hi = std::max(hi, p.v[k][axis]);
  const long c0 = cell_index(lo, origin, cell, cells), c1 = cell_index(hi, origin, cell, cells);
  for (long c = c0; c <= c1; ++c) {
    Polygon piece = p;
    if (c > c0) piece = clip(piece, axis, origin + c * cell, true);
    if (c < c1) piece = clip(piece, axis, origin + (c + 1) * cell, false);
    if (piece.n >= 3) f(c, piece);
  }
}

// Adds polygon p's area (on one side) to the cells of side s.cell it crosses.
template <class Size>
void add_area(Size& s, int side, const Polygon& p) {
  if (p.n < 3) return;
  for_each_slab(p, 0, s.x0, s.cell, s.nx, [&](long i, const Polygon& strip) {
    for_each_slab(strip, 2, s.z0, s.cell, s.nz, [&](long j, const Polygon& piece) {
      s.cell_area[static_cast<std::size_t>((side * s.nz + j) * s.nx + i)] += polygon_area(piece);
    });
  });
}

// Panel (side, pj, pi) covers cells pi-1..pi by pj-1..pj of its side (those inside the grid):
// the sum of `per_cell` (areas or forces) over them, from `sum`.
template <class Size, class T>
T panel_sum(const Size& s, long side, long pj, long pi, const std::vector<T>& per_cell, std::type_identity_t<T> sum) {
  for (long jj = std::max(0L, pj - 1); jj <= std::min(s.nz - 1, pj); ++jj)
    for (long ii = std::max(0L, pi - 1); ii <= std::min(s.nx - 1, pi); ++ii)
      sum += per_cell[static_cast<std::size_t>((side * s.nz + jj) * s.nx + ii)];
  return sum;
}

}  // namespace

HullPanels::HullPanels(const ship::HullMesh& mesh, const HullPanelOptions& options) {
  if (mesh.triangles.empty()) throw std::invalid_argument("HullPanels: the hull mesh has no triangles");
  if (!(options.min_area_fraction >= 0.0 && options.min_area_fraction <= 1.0))
    throw std::invalid_argument("HullPanels: min_area_fraction must be in [0, 1]");
  const auto box = ship::bounds(mesh);
  for (const double area : options.areas) {
    if (!(area > 0.0)) throw std::invalid_argument("HullPanels: panel area " + std::to_string(area) + " m^2 must be > 0");
    Size s;
    s.nominal_area = area;
    s.cell = 0.5 * std::sqrt(area);
    // The hull's ends half a cell inside the grid, so that a flat end is not on a cell edge.
    s.x0 = box[0].x() - 0.5 * s.cell;
    s.z0 = box[0].z() - 0.5 * s.cell;
    s.nx = static_cast<long>(std::floor((box[1].x() - s.x0) / s.cell)) + 1;
    s.nz = static_cast<long>(std::floor((box[1].z() - s.z0) / s.cell)) + 1;
    s.cell_area.assign(static_cast<std::size_t>(2 * s.nx * s.nz), 0.0);
    for (const auto& t : mesh.triangles) {
      Polygon tri;
      tri.n = 3;
      for (int k = 0; k < 3; ++k) tri.v[k] = mesh.vertices[static_cast<std::size_t>(t[k])];
      const double ylo = std::min({tri.v[0].y(), tri.v[1].y(), tri.v[2].y()});
      const double yhi = std::max({tri.v[0].y(), tri.v[1].y(), tri.v[2].y()});
      // A triangle on one side goes whole (one in the plane y = 0 to y >= 0, as contacts do);
      // one across the plane is cut there.
      if (ylo >= 0.0)
        add_area(s, 0, tri);
      else if (yhi <= 0.0)
        add_area(s, 1, tri);
      else {
        add_area(s, 0, clip(tri, 1, 0.0, true));
        add_area(s, 1, clip(tri, 1, 0.0, false));
      }
    }
    // Panel (i, j) covers cells i-1..i along x and j-1..j along z, i = 0..nx, j = 0..nz: every
    // cell is in four panels, and every window of side a/2 in one of them.
    const double min_area = options.min_area_fraction * area;
    s.panels.reserve(static_cast<std::size_t>(2 * (s.nx + 1) * (s.nz + 1)));
    for (int side = 0; side < 2; ++side)
      for (long j = 0; j <= s.nz; ++j)
        for (long i = 0; i <= s.nx; ++i) {
          const double a = panel_sum(s, side, j, i, s.cell_area, 0.0);
          s.panels.push_back({side, s.x0 + (i - 1) * s.cell, s.x0 + (i + 1) * s.cell, s.z0 + (j - 1) * s.cell,
                              s.z0 + (j + 1) * s.cell, a, a > 0.0 && a >= min_area});
        }
    s.cell_force.assign(s.cell_area.size(), Vec3::Zero());
    s.panel_stamp.assign(s.panels.size(), 0);
    peaks_.push_back({.nominal_area = area});
    sizes_.push_back(std::move(s));
  }
  last_.assign(sizes_.size(), PanelLoad{});
  if (options.filter_steps > 1) {
    block_ = std::max(1L, options.filter_steps / 8);
    blocks_ = std::max(1L,
                       static_cast<long>(std::lround(static_cast<double>(options.filter_steps) / static_cast<double>(block_))));
    for (Size& s : sizes_) {
      s.block_force.assign(s.cell_area.size(), Vec3::Zero());
      s.ring.assign(s.cell_area.size() * static_cast<std::size_t>(blocks_), Vec3::Zero());
    }
  }
}

std::size_t HullPanels::cell_of(const Size& s, const Vec3& q) const {
  const int side = q.y() >= 0.0 ? 0 : 1;
  const long i = cell_index(q.x(), s.x0, s.cell, s.nx), j = cell_index(q.z(), s.z0, s.cell, s.nz);
  return static_cast<std::size_t>((side * s.nz + j) * s.nx + i);
}

const std::vector<PanelLoad>& HullPanels::add_step(double time, const std::vector<HullContactPoint>& contacts) {
  ++step_;
  for (std::size_t k = 0; k < sizes_.size(); ++k) {
    Size& s = sizes_[k];
    PanelLoad load;
    for (const HullContactPoint& c : contacts) {
      const std::size_t cell = cell_of(s, c.on_hull);
      if (s.cell_force[cell].isZero(0.0)) s.loaded_cells.push_back(cell);
      s.cell_force[cell] += c.force;
      if (!s.block_force.empty()) s.block_force[cell] += c.force;
    }
    for (const std::size_t cell : s.loaded_cells) {
      const long i = static_cast<long>(cell % static_cast<std::size_t>(s.nx));
      const long j = static_cast<long>(cell / static_cast<std::size_t>(s.nx)) % s.nz;
      const long side = static_cast<long>(cell / static_cast<std::size_t>(s.nx * s.nz));
      for (long pj = j; pj <= j + 1; ++pj)
        for (long pi = i; pi <= i + 1; ++pi) {
          const std::size_t p = static_cast<std::size_t>((side * (s.nz + 1) + pj) * (s.nx + 1) + pi);
          if (s.panel_stamp[p] == step_ || !s.panels[p].kept) continue;
          s.panel_stamp[p] = step_;
          const double f = panel_sum(s, side, pj, pi, s.cell_force, Vec3::Zero()).norm(), pressure = f / s.panels[p].area;
          if (f > load.force) load.force = f, load.force_panel = static_cast<long>(p);
          if (pressure > load.pressure) load.pressure = pressure, load.pressure_panel = static_cast<long>(p);
        }
    }
    for (const std::size_t cell : s.loaded_cells) s.cell_force[cell] = Vec3::Zero();
    s.loaded_cells.clear();
    last_[k] = load;
    PanelPeak& peak = peaks_[k];
    if (load.force > peak.force) peak.force = load.force, peak.force_time = time, peak.force_panel = load.force_panel;
    if (load.pressure > peak.pressure)
      peak.pressure = load.pressure, peak.pressure_time = time, peak.pressure_panel = load.pressure_panel;
  }
  if (!sizes_.empty() && !sizes_[0].block_force.empty() && ++in_block_ == block_) end_block(time);
  return last_;
}

// A block ends: it replaces the oldest in the ring, and once the ring is full every kept
// panel's force averaged over the window (the ring's sum over its cells, over the window's
// steps) is a candidate for the filtered peak.
void HullPanels::end_block(double time) {
  in_block_ = 0;
  ++blocks_done_;
  const double steps = static_cast<double>(block_ * blocks_);
  for (std::size_t k = 0; k < sizes_.size(); ++k) {
    Size& s = sizes_[k];
    const std::size_t cells = s.cell_area.size();
    std::copy(s.block_force.begin(), s.block_force.end(), s.ring.begin() + static_cast<long>(cells) * ring_at_);
    std::fill(s.block_force.begin(), s.block_force.end(), Vec3::Zero());
    if (blocks_done_ < blocks_) continue;
    std::vector<Vec3> window(cells, Vec3::Zero());
    for (long b = 0; b < blocks_; ++b)
      for (std::size_t c = 0; c < cells; ++c) window[c] += s.ring[static_cast<std::size_t>(b) * cells + c];
    PanelPeak& peak = peaks_[k];
    for (std::size_t p = 0; p < s.panels.size(); ++p) {
      if (!s.panels[p].kept) continue;
      const long side = static_cast<long>(p) / ((s.nz + 1) * (s.nx + 1)), pj = (static_cast<long>(p) / (s.nx + 1)) % (s.nz + 1),
                 pi = static_cast<long>(p) % (s.nx + 1);
      const double f = panel_sum(s, side, pj, pi, window, Vec3::Zero()).norm() / steps;
      if (f > peak.filtered_force) peak.filtered_force = f, peak.filtered_time = time;
    }
  }
  ring_at_ = (ring_at_ + 1) % blocks_;
}

std::vector<double> HullPanels::state() const {
  std::vector<double> s{static_cast<double>(in_block_), static_cast<double>(ring_at_), static_cast<double>(blocks_done_)};
  for (const PanelPeak& p : peaks_)
    s.insert(s.end(), {p.nominal_area, p.force, p.force_time, static_cast<double>(p.force_panel), p.pressure, p.pressure_time,
                       static_cast<double>(p.pressure_panel), p.filtered_force, p.filtered_time});
  for (const Size& z : sizes_) {
    for (const Vec3& v : z.block_force) s.insert(s.end(), {v.x(), v.y(), v.z()});
    for (const Vec3& v : z.ring) s.insert(s.end(), {v.x(), v.y(), v.z()});
  }
  return s;
}

void HullPanels::restore(const std::vector<double>& s) {
  std::size_t need = 3 + 9 * peaks_.size();
  for (const Size& z : sizes_) need += 3 * (z.block_force.size() + z.ring.size());
  if (s.size() != need) throw std::runtime_error("hull panels: the checkpoint holds other panel sizes or another filter");
  in_block_ = static_cast<long>(s[0]), ring_at_ = static_cast<long>(s[1]), blocks_done_ = static_cast<long>(s[2]);
  const double* v = s.data() + 3;
  for (PanelPeak& p : peaks_) {
    p = {v[0], v[1], v[2], static_cast<long>(v[3]), v[4], v[5], static_cast<long>(v[6]), v[7], v[8]};
    v += 9;
  }
  for (Size& z : sizes_) {
    for (Vec3& f : z.block_force) f = Vec3(v[0], v[1], v[2]), v += 3;
    for (Vec3& f : z.ring) f = Vec3(v[0], v[1], v[2]), v += 3;
  }
}

}  // namespace periship::coupling
