#include "run/model_checks.hpp"

#include <cmath>
#include <sstream>
#include <unordered_map>

#include "run/model.hpp"
#include "scene/input_error.hpp"
#include "scene/units.hpp"

namespace periship::run {
namespace {

constexpr double kMaxSteps = 1099511627776.0;  // 2^40, as solver.steps (read_scene.cpp)

scene::InputError at(const scene::KeyOrigin& o, const scene::Scene& sc, const std::string& key, const std::string& msg) {
  return scene::InputError(o.file.empty() ? sc.file.string() : o.file, o.line, key, msg);
}

std::string where(const peri::Particles& p, std::size_t i) {
  std::ostringstream s;
  s << "point " << i << " at (" << p.x0[i] << ", " << p.y0[i] << ", " << p.z0[i] << ") m";
  return s.str();
}

}  // namespace

void check_regions_hold_points(const scene::Scene& sc, const peri::Particles& p) {
  for (std::size_t r = 0; r < sc.regions.size(); ++r)
    if (peri::points_in_box(p, sc.regions[r].box).empty())
      throw at(sc.regions[r].origin, sc, "regions[" + std::to_string(r) + "]",
               "region '" + sc.regions[r].name +
                   "' holds no point: its box misses every body's lattice points; "
                   "move or enlarge it (points sit at the centres of the lattice cells)");
}

void check_no_point_held_twice(const scene::Scene& sc, const std::vector<peri::BoundaryCondition>& conditions,
                               const peri::Particles& p) {
  std::vector<int> owner(3 * p.size(), -1);  // condition that prescribes each point component
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    const auto& bc = conditions[c];
    if (bc.kind == peri::ConditionKind::BodyForce) continue;
    for (const auto i : bc.points)
      for (int d = 0; d < 3; ++d) {
        if (!bc.components[d]) continue;
        int& o = owner[3 * static_cast<std::size_t>(i) + d];
        if (o >= 0)
          throw at(sc.conditions[c].origin, sc, "conditions[" + std::to_string(c) + "].region",
                   where(p, i) + " has its " + std::string(1, static_cast<char>('x' + d)) + " motion prescribed by conditions[" +
                       std::to_string(o) + "] (region '" + conditions[o].region + "') and by this one (region '" + bc.region +
                       "'); a point follows one: make the regions disjoint or split the axes with components");
        o = static_cast<int>(c);
      }
  }
}

void check_bodies_apart(const scene::Scene& sc, const peri::Particles& p, const std::vector<std::size_t>& first_point) {
  const std::size_t bodies = first_point.size() - 1;
  if (bodies < 2) return;
  const double limit = 0.5 * finest_spacing(sc), cell = limit;  // pairs closer than `limit` lie in neighbouring cells
  auto key = [&](double v) { return static_cast<long long>(std::floor(v / cell)); };
  struct Hash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
      return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<std::size_t>, Hash> grid;
  std::vector<std::size_t> scene_body(p.size());
  for (std::size_t b = 0; b < bodies; ++b)
    for (std::size_t i = first_point[b]; i < first_point[b + 1]; ++i) {
      scene_body[i] = b;
      grid[{key(p.x0[i]), key(p.y0[i]), key(p.z0[i])}].push_back(i);
    }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long long cx = key(p.x0[i]), cy = key(p.y0[i]), cz = key(p.z0[i]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({cx + dx, cy + dy, cz + dz});
          if (it == grid.end()) continue;
          for (const std::size_t j : it->second) {
            if (j <= i || scene_body[j] == scene_body[i]) continue;
            const double ex = p.x0[j] - p.x0[i], ey = p.y0[j] - p.y0[i], ez = p.z0[j] - p.z0[i];
            if (ex * ex + ey * ey + ez * ez < limit * limit) {
              const std::size_t b = scene_body[j], a = scene_body[i];
              const auto& origins = sc.bodies[b].key_origins;
              const auto o = origins.find("shape");
              throw at(o != origins.end() ? o->second : scene::KeyOrigin{}, sc, "bodies[" + std::to_string(b) + "]",
                       "overlaps bodies[" + std::to_string(a) + "]: " + where(p, j) + " lies " +
                           scene::format_quantity(std::sqrt(ex * ex + ey * ey + ez * ez), scene::Dimension::Length) + " from " +
                           where(p, i) + " (less than half the spacing); bodies must not overlap: move one of them");
            }
          }
        }
  }
}

void check_run_length(const scene::Scene& sc, double dt) {
  if (sc.solver.method != scene::Method::Verlet || sc.solver.max_steps > 0) return;
  const auto o = sc.key_origins.find("solver.end_time");
  const scene::KeyOrigin& origin = o != sc.key_origins.end() ? o->second : scene::KeyOrigin{};
  const std::string end_time = "end_time " + scene::format_quantity(sc.solver.end_time, scene::Dimension::Time);
  const std::string step = scene::format_quantity(dt, scene::Dimension::Time);
  // The same bound as solver.steps: a step count that fits in 64 bits, with room to spare.
  if (!(sc.solver.end_time / dt <= kMaxSteps))
    throw at(origin, sc, "solver.end_time",
             end_time + " is more than 2^40 time steps of " + step +
                 "; accepted: at most 2^40 steps (is end_time in the right unit?)");
  if (sc.solver.end_time < dt)
    throw at(origin, sc, "solver.end_time",
             end_time + " is shorter than one time step (" + step +
                 ", from the stable step x safety_factor): the run would take no step; accepted: end_time >= the time step");
}

}  // namespace periship::run
