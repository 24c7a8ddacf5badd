#include "field/rubble_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>

#include "peri/cell_list.hpp"
#include "peri/lattice.hpp"
#include "field/voronoi_cells.hpp"

namespace periship::field {
namespace {

// Uniform in [0, 1) from the top 53 bits: the same stream on every standard library
// (std::uniform_real_distribution is implementation-defined).
double unit_random(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::vector<Point2> random_seeds(std::mt19937_64& rng, const Rect2& r, int n) {
  std::vector<Point2> seeds(static_cast<std::size_t>(n));
  for (auto& s : seeds) s = {r.x_min + unit_random(rng) * (r.x_max - r.x_min), r.y_min + unit_random(rng) * (r.y_max - r.y_min)};
  return seeds;
}

// Lloyd relaxation: each seed moves to the centroid of its cell (a centroidal Voronoi field).
void relax_seeds(std::vector<Point2>& seeds, const Rect2& r, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    const auto cells = clipped_voronoi_cells(seeds, r);
    for (std::size_t i = 0; i < seeds.size(); ++i)
      if (!cells[i].empty()) seeds[i] = centroid(cells[i]);
  }
}

// The lattice of columns over the channel: site (i, j) at (x_min + (i + 1/2) dx, ...).
struct SiteGrid {
  Rect2 r;
  double dx;
  long nx, ny;
  SiteGrid(const Rect2& channel, double spacing)
      : r(channel),
        dx(spacing),
        nx(static_cast<long>(std::floor((channel.x_max - channel.x_min) / spacing + 1e-9))),
        ny(static_cast<long>(std::floor((channel.y_max - channel.y_min) / spacing + 1e-9))) {}
  double x(long i) const { return r.x_min + (static_cast<double>(i) + 0.5) * dx; }
  double y(long j) const { return r.y_min + (static_cast<double>(j) + 0.5) * dx; }
  long index_x(double v) const { return std::clamp(static_cast<long>(std::floor((v - r.x_min) / dx - 0.5)), 0L, nx - 1); }
  long index_y(double v) const { return std::clamp(static_cast<long>(std::floor((v - r.y_min) / dx - 0.5)), 0L, ny - 1); }
};

// Columns owned by each floe when every cell is scaled by `factor` about its centroid. A site
// goes to the first floe that holds it, and is refused when a site of another floe lies within
// the contact radius, so that floes start apart.
std::vector<std::vector<Point2>> rasterise(const std::vector<Polygon2>& cells, double factor, const SiteGrid& g,
                                           double contact_radius) {
  std::vector<std::int32_t> owner(static_cast<std::size_t>(g.nx * g.ny), -1);
  const long reach = static_cast<long>(std::floor(contact_radius / g.dx + 1e-9));
  const double reach2 = (contact_radius / g.dx) * (contact_radius / g.dx) * (1 + 1e-12);
  std::vector<std::vector<Point2>> sites(cells.size());
  for (std::size_t f = 0; f < cells.size(); ++f) {
    if (cells[f].empty()) continue;
    const Polygon2 poly = scaled_about(cells[f], centroid(cells[f]), factor);
    const auto [x0, y0, x1, y1] = peri::polygon_bounds(poly);
    for (long j = g.index_y(y0); j <= g.index_y(y1) + 1 && j < g.ny; ++j)
      for (long i = g.index_x(x0); i <= g.index_x(x1) + 1 && i < g.nx; ++i) {
        if (!peri::polygon_contains(poly, g.x(i), g.y(j))) continue;
        bool clear = owner[j * g.nx + i] < 0;
        for (long dj = -reach; dj <= reach && clear; ++dj)
          for (long di = -reach; di <= reach && clear; ++di) {
            const long a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= g.nx || b >= g.ny || double(di * di + dj * dj) > reach2) continue;
            const std::int32_t o = owner[b * g.nx + a];
            clear = o < 0 || o == static_cast<std::int32_t>(f);
          }
        if (!clear) continue;
        owner[j * g.nx + i] = static_cast<std::int32_t>(f);
        sites[f].push_back({g.x(i), g.y(j)});
      }
  }
  return sites;
}

std::size_t total_columns(const std::vector<std::vector<Point2>>& sites) {
  std::size_t n = 0;
  for (const auto& s : sites) n += s.size();
  return n;
}

struct Placement {
  std::vector<std::vector<Point2>> sites;
  double factor = 1.0;
};

// The shrink factor whose columns come nearest the target count (bisection: the count grows
// with the factor).
Placement place(const std::vector<Polygon2>& cells, const SiteGrid& g, const RubbleSpec& s, double target_columns) {
  Placement best;
  best.sites = rasterise(cells, 1.0, g, s.contact_radius);
  const double full = static_cast<double>(total_columns(best.sites));
  if (full < target_columns * (1.0 - 1e-3) - 0.5) {
    std::ostringstream m;
    m << "concentration " << s.concentration << " cannot be reached: floes kept " << s.contact_radius << " m apart on a "
      << s.spacing << " m lattice cover at most "
      << full * s.spacing * s.spacing / ((g.r.x_max - g.r.x_min) * (g.r.y_max - g.r.y_min))
      << " of the channel; lower the concentration or the contact radius";
    throw RubbleError("concentration", m.str());
  }
  double lo = 0.0, hi = 1.0, best_miss = std::abs(full - target_columns);
  for (int it = 0; it < 40 && best_miss > 0.0; ++it) {
    const double mid = 0.5 * (lo + hi);
    auto sites = rasterise(cells, mid, g, s.contact_radius);
    const double n = static_cast<double>(total_columns(sites));
    if (std::abs(n - target_columns) < best_miss || (std::abs(n - target_columns) == best_miss && mid > best.factor)) {
      best_miss = std::abs(n - target_columns);
      best.factor = mid;
      best.sites = std::move(sites);
    }
    (n < target_columns ? lo : hi) = mid;
  }
  return best;
}

// Removes the seeds whose floes hold too few columns, until every floe is large enough.
// Returns the final placement and the seeds kept.
Placement place_without_small_floes(std::vector<Point2> seeds, const SiteGrid& g, const RubbleSpec& s, double target_columns) {
  const double min_columns = std::max(1.0, s.min_floe_area / (s.spacing * s.spacing) * (1 - 1e-9));
  for (;;) {
    const auto cells = clipped_voronoi_cells(seeds, g.r);
    Placement p = place(cells, g, s, target_columns);
    std::vector<Point2> kept;
    for (std::size_t f = 0; f < seeds.size(); ++f)
      if (static_cast<double>(p.sites[f].size()) >= min_columns) kept.push_back(seeds[f]);
    if (kept.size() == seeds.size() || kept.empty()) return p;
    seeds = std::move(kept);
  }
}

}  // namespace

RubbleField generate_rubble(const RubbleSpec& s) {
  const double channel_area = (s.channel.x_max - s.channel.x_min) * (s.channel.y_max - s.channel.y_min);
  if (!(channel_area > 0.0)) throw RubbleError("channel", "the channel needs a positive length and width");
  if (!(s.concentration > 0.0 && s.concentration <= 1.0)) throw RubbleError("concentration", "concentration must be in (0, 1]");
  if (!(s.spacing > 0.0)) throw RubbleError("spacing", "spacing must be positive");
  const double ice_area = s.concentration * channel_area;
  const double wanted = ice_area / s.mean_floe_area;
  if (wanted < 1.0 - 1e-9)
    throw RubbleError("mean_floe_area", "the ice area (" + std::to_string(ice_area) +
                                            " m^2) is smaller than one mean floe; enlarge the channel or shrink the floes");
  if (s.mean_floe_area < 4.0 * s.spacing * s.spacing)
    throw RubbleError("mean_floe_area", "a mean floe of fewer than 4 lattice columns; refine the spacing");
  if (s.min_floe_area > 0.9 * s.mean_floe_area)
    throw RubbleError("min_floe_area", "the minimum floe area must stay below 0.9 of the mean area");
  const double layers = s.thickness / s.spacing;
  if (std::abs(layers - std::round(layers)) > 1e-6 || std::round(layers) < 1)
    throw RubbleError("thickness", "the thickness must be a whole number of spacings");

  const SiteGrid grid(s.channel, s.spacing);
  const double target_columns = ice_area / (s.spacing * s.spacing);
  const int target_floes = std::max(1, static_cast<int>(std::lround(wanted)));
  std::mt19937_64 rng(s.seed);

  // Removing small floes leaves fewer, larger ones: draw again with more seeds until the mean
  // area is within 2 % of the target, keeping the closest draw.
  RubbleField out;
  double best_miss = std::numeric_limits<double>::infinity();
  int seeds = target_floes;
  const int max_draws = s.min_floe_area > 0.0 ? 12 : 1;
  for (int draw = 0; draw < max_draws; ++draw) {
    auto points = random_seeds(rng, s.channel, seeds);
    if (s.pattern == SeedPattern::Lloyd) relax_seeds(points, s.channel, s.lloyd_iterations);
    Placement p = place_without_small_floes(points, grid, s, target_columns);
    std::vector<std::vector<Point2>> sites;
    for (auto& f : p.sites)
      if (!f.empty()) sites.push_back(std::move(f));
    const int floes = static_cast<int>(sites.size());
    const double miss = std::abs(static_cast<double>(floes - target_floes)) / target_floes;
    if (miss < best_miss) {
      best_miss = miss;
      out.sites = std::move(sites);
      out.shrink_factor = p.factor;
    }
    out.draws = draw + 1;
    if (best_miss <= 0.02) break;
    seeds = std::max(1, static_cast<int>(std::lround(seeds * static_cast<double>(target_floes) / std::max(floes, 1))));
  }
  out.layers = static_cast<int>(std::lround(layers));
  return out;
}

std::size_t fill_rubble(peri::Particles& p, const RubbleSpec& s, const RubbleField& field, std::int32_t first_body) {
  const std::size_t before = p.size();
  p.reserve(before + total_columns(field.sites) * static_cast<std::size_t>(field.layers));
  for (std::size_t f = 0; f < field.sites.size(); ++f)
    for (const auto& site : field.sites[f])
      for (int layer = 0; layer < field.layers; ++layer)
        p.add(site[0], site[1], s.bottom + (layer + 0.5) * s.spacing, s.spacing, first_body + static_cast<std::int32_t>(f));
  return p.size() - before;
}

RubbleStatistics measure_rubble(const peri::Particles& p, std::int32_t first_body, std::size_t floes, const RubbleSpec& s) {
  RubbleStatistics st;
  st.floes = floes;
  std::vector<double> volume(floes, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::int64_t f = static_cast<std::int64_t>(p.body[i]) - first_body;
    if (f >= 0 && f < static_cast<std::int64_t>(floes)) volume[static_cast<std::size_t>(f)] += p.volume[i];
  }
  double sum = 0.0, sum2 = 0.0;
  for (const double v : volume) {
    const double a = v / s.thickness;
    st.areas.push_back(a);
    sum += a;
    sum2 += a * a;
  }
  std::sort(st.areas.begin(), st.areas.end());
  const double channel_area = (s.channel.x_max - s.channel.x_min) * (s.channel.y_max - s.channel.y_min);
  st.concentration = sum / channel_area;
  if (floes > 0) {
    st.mean_area = sum / static_cast<double>(floes);
    st.std_area = std::sqrt(std::max(0.0, sum2 / static_cast<double>(floes) - st.mean_area * st.mean_area));
    st.min_area = st.areas.front();
    st.max_area = st.areas.back();
  }
  // Least distance between points of different floes, searched up to 4 dx (a larger gap reads 4 dx).
  const double reach = 4.0 * s.spacing;
  double gap2 = reach * reach;
  const peri::CellList cells(p.x, p.y, p.z, reach);
  for (std::size_t i = 0; i < p.size(); ++i)
    cells.for_each_candidate(p.x[i], p.y[i], p.z[i], [&](std::int32_t j) {
      if (p.body[static_cast<std::size_t>(j)] == p.body[i]) return;
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      gap2 = std::min(gap2, dx * dx + dy * dy + dz * dz);
    });
  st.min_gap = std::sqrt(gap2);
  return st;
}

double quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace periship::field
