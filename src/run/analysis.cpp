#include "run/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <stdexcept>

namespace periship::run {

using scene::AnalysisKind;

namespace {
// The bending stress 3 P L / (2 b h^2) of a three-point bending test under load P (eq 11).
double bending_stress(const scene::AnalysisSpec& a, double P) { return 3.0 * P * a.span / (2.0 * a.width * a.height * a.height); }
}  // namespace

LoadAnalysis::LoadAnalysis(const scene::Scene& sc, const Model& m) : spec_(sc.analysis) {
  const auto& c = m.conditions;
  const auto on_region = std::ranges::find(c, spec_.region, &peri::BoundaryCondition::region);  // the first match
  if ((spec_.kind == AnalysisKind::Compression || spec_.kind == AnalysisKind::Bending) && on_region != c.end())
    condition_ = static_cast<int>(on_region - c.begin());
  bottom_ = *std::min_element(m.solid.points.z0.begin(), m.solid.points.z0.end());
}

std::vector<std::string> LoadAnalysis::columns() const {
  switch (spec_.kind) {
    case AnalysisKind::Compression: return {"load_N", "displacement_m", "strain", "stress_Pa"};
    case AnalysisKind::Bending: return {"load_N", "displacement_m", "bending_stress_Pa"};
    default: return {};
  }
}

std::vector<double> LoadAnalysis::sample(const Model& m, const std::vector<peri::Vec3>& reactions, const Measures& now) {
  if (condition_ < 0) return {};
  // The load on the condition's region along the axis, and the region's mean displacement along it.
  const auto& p = m.solid.points;
  const double* x = spec_.axis == 0 ? p.x.data() : spec_.axis == 1 ? p.y.data() : p.z.data();
  const double* x0 = spec_.axis == 0 ? p.x0.data() : spec_.axis == 1 ? p.y0.data() : p.z0.data();
  double sum = 0.0;
  for (const auto i : m.conditions[condition_].points) sum += x[i] - x0[i];
  const double t = now.time, P = std::abs(reactions[condition_][spec_.axis]);
  const double u = std::abs(sum / static_cast<double>(m.conditions[condition_].points.size()));
  last_load_ = P;
  broken_fraction_ = now.broken_fraction;
  if (P > peak_load_) {
    peak_load_ = P;
    peak_time_ = t;
    peak_displacement_ = u;
    min_load_after_peak_ = P;
    peak_kinetic_ratio_ = now.elastic > 0.0 ? now.kinetic / now.elastic : 0.0;
  }
  min_load_after_peak_ = std::min(min_load_after_peak_, P);
  if (spec_.kind == AnalysisKind::Bending && first_damage_time_ < 0.0 && now.broken_fraction > 0.0) {
    // Height of the first broken bonds above the beam's bottom, as a fraction of its depth.
    const auto& b = m.solid.bonds;
    double sum_x = 0.0, sum_z = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < m.solid.points.size(); ++i)
      for (const std::int64_t k : b.of(i))
        if (!b.intact(k)) {
          sum_x += m.solid.points.x0[i];
          sum_z += m.solid.points.z0[i];
          ++count;
        }
    first_damage_time_ = t;
    first_damage_load_ = P;
    first_damage_x_ = sum_x / static_cast<double>(count);
    first_damage_height_ = (sum_z / static_cast<double>(count) - bottom_) / spec_.height;
  }
  if (spec_.kind == AnalysisKind::Compression) return {P, u, u / spec_.gauge_length, P / spec_.area};
  return {P, u, bending_stress(spec_, P)};
}

bool LoadAnalysis::finished(double stop_after_drop) const {
  return stop_after_drop > 0.0 && broken_fraction_ > 0.0 && peak_load_ > 0.0 && last_load_ < stop_after_drop * peak_load_;
}

void LoadAnalysis::summarise(io::Json& s) const {
  if (condition_ < 0) return;
  s["peak_load_N"] = peak_load_;
  s["peak_time_s"] = peak_time_;
  s["kinetic_to_strain_energy_at_peak"] = peak_kinetic_ratio_;
  s["min_load_after_peak_N"] = min_load_after_peak_;
  if (spec_.kind == AnalysisKind::Compression) {
    s["strength_Pa"] = peak_load_ / spec_.area;  // eq 10
    s["strain_at_peak"] = peak_displacement_ / spec_.gauge_length;
    s["apparent_modulus_Pa"] = peak_displacement_ > 0.0 ? peak_load_ / spec_.area / (peak_displacement_ / spec_.gauge_length)
                                                        : 0.0;
  } else {
    s["strength_Pa"] = bending_stress(spec_, peak_load_);
    s["load_drop_after_peak"] = peak_load_ > 0.0 ? 1.0 - min_load_after_peak_ / peak_load_ : 0.0;
    s["first_damage_time_s"] = first_damage_time_;
    s["first_damage_height_fraction"] = first_damage_height_;  // 0: bottom (tension), 1: top
    s["first_damage_x_m"] = first_damage_x_;
    s["first_damage_stress_Pa"] = bending_stress(spec_, first_damage_load_);
  }
}

std::vector<double> LoadAnalysis::state() const {
  return {peak_load_,       peak_time_,         peak_displacement_,   last_load_,      peak_kinetic_ratio_, min_load_after_peak_,
          broken_fraction_, first_damage_time_, first_damage_height_, first_damage_x_, first_damage_load_};
}

void LoadAnalysis::restore(const std::vector<double>& s) {
  double* fields[] = {&peak_load_,           &peak_time_,           &peak_displacement_, &last_load_,
                      &peak_kinetic_ratio_,  &min_load_after_peak_, &broken_fraction_,   &first_damage_time_,
                      &first_damage_height_, &first_damage_x_,      &first_damage_load_};
  if (s.size() != std::size(fields)) throw std::runtime_error("checkpoint: the load analysis state has the wrong length");
  for (std::size_t k = 0; k < s.size(); ++k) *fields[k] = s[k];
}

CentreLine centre_line_check(const scene::Scene& sc, const Model& m) {
  const auto& a = sc.analysis;
  const auto& p = m.solid.points;
  double axis[3], length = 0.0;
  for (int d = 0; d < 3; ++d) {
    axis[d] = a.line_end[d] - a.line_start[d];
    length += axis[d] * axis[d];
  }
  length = std::sqrt(length);
  for (double& c : axis) c /= length;
  // The lattice may have no point on the line itself: take the points nearest to it and
  // average them per position along the line.
  std::vector<double> dist(p.size()), along(p.size());
  double nearest = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r[3] = {p.x0[i] - a.line_start[0], p.y0[i] - a.line_start[1], p.z0[i] - a.line_start[2]};
    along[i] = r[0] * axis[0] + r[1] * axis[1] + r[2] * axis[2];
    double off2 = 0.0;
    for (int d = 0; d < 3; ++d) off2 += std::pow(r[d] - along[i] * axis[d], 2);
    dist[i] = std::sqrt(off2);
    if (along[i] >= -1e-12 && along[i] <= length + 1e-12) nearest = std::min(nearest, dist[i]);
  }
  std::map<long, std::pair<double, int>> rows;  // key: position in units of 1e-9 m
  const int comp = a.kind == AnalysisKind::Cantilever ? a.deflection_axis : -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (dist[i] > nearest * (1 + 1e-9) + 1e-12 || along[i] < -1e-12 || along[i] > length + 1e-12) continue;
    const double ux = p.x[i] - p.x0[i], uy = p.y[i] - p.y0[i], uz = p.z[i] - p.z0[i];
    const double u = comp < 0 ? ux * axis[0] + uy * axis[1] + uz * axis[2] : comp == 0 ? ux : comp == 1 ? uy : uz;
    auto& row = rows[std::lround(along[i] * 1e9)];
    row.first += u;
    row.second += 1;
  }
  CentreLine out;
  const double E = sc.material.youngs_modulus;
  const double inertia = a.width * std::pow(a.height, 3) / 12.0;
  // Shear stiffness kappa G A with nu = 1/4 (fixed by bond-based PD) and Cowper's (1966)
  // coefficient for a rectangle, kappa = 10 (1 + nu) / (12 + 11 nu).
  const double nu = peri::Material::poisson_ratio;
  const double shear_stiffness = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu) * E / (2.0 * (1.0 + nu)) * a.width * a.height;
  const bool cantilever = a.kind == AnalysisKind::Cantilever;
  auto inside = [&](double s) { return s >= a.exclude_ends && s <= length - a.exclude_ends; };
  for (const auto& [key, row] : rows) {
    const double s = static_cast<double>(key) * 1e-9;
    const double exact = cantilever ? a.force * s * s * (3.0 * length - s) / (6.0 * E * inertia)  // Euler-Bernoulli
                                    : a.force * s / (E * a.area);                                 // Hooke
    const double computed = row.first / row.second;
    out.position.push_back(s);
    out.computed.push_back(computed);
    out.exact.push_back(exact);
    if (inside(s) && exact != 0.0) out.max_rel_error = std::max(out.max_rel_error, std::abs(computed / exact - 1.0));
    if (cantilever) {
      const double timoshenko = exact + a.force * s / shear_stiffness;
      out.exact_timoshenko.push_back(timoshenko);
      if (inside(s) && timoshenko != 0.0)
        out.max_rel_error_timoshenko = std::max(out.max_rel_error_timoshenko, std::abs(computed / timoshenko - 1.0));
    }
  }
  return out;
}

}  // namespace periship::run
