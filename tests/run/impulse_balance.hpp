#pragma once
// The ice's impulse balance from a coupled run whose results.h5 holds a history row at every
// step (output.history_every: 1): the change of the ice's momentum (/history/coupled, from
// the points' velocities) against the trapezoid sums of the hull's force on it (minus the ice
// load of /history/ice_load) and of the water's net force, the rule by which the velocity-
// Verlet half kicks apply a force. Bonds and ice-ice contact are internal and add nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "h5_compare.hpp"

namespace periship::test {

// One column of a history table of DIR/results.h5 (empty if absent).
inline std::vector<double> history_column(const H5Contents& h5, const std::string& table, const std::string& column) {
  const auto it = h5.find("history/" + table + "/" + column);
  return it == h5.end() ? std::vector<double>{} : it->second;
}

struct ImpulseBalance {
  std::size_t rows = 0;                     // of both tables (0: they differ or are missing)
  std::array<double, 3> momentum_change{};  // of the ice, first row to last, kg m/s
  std::array<double, 3> contact{};          // hull on ice, N s
  std::array<double, 3> water{};            // gravity, buoyancy and drag, N s
  std::array<double, 3> gross{};            // sum of |each step's impulses| and |p|
  double scale = 0.0;                       // the largest gross: round-off in one axis comes from all
  std::array<double, 3> worst{};            // largest |dp - contact - water| over the rows
  // Largest gap between the ledger's own sum of the hull's impulse on the ice (its half kicks,
  // history column ice_contact_impulse_*) and the trapezoid sum of the recorded ice load.
  std::array<double, 3> worst_ledger{};
};

// dt: the run's time step (summary.json time_step_s).
inline ImpulseBalance impulse_balance(const H5Contents& h5, double dt) {
  ImpulseBalance b;
  const auto rows = history_column(h5, "coupled", "time_s").size();
  if (rows < 2 || history_column(h5, "ice_load", "time_s").size() != rows) return b;
  b.rows = rows;
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    auto p = history_column(h5, "coupled", std::string("ice_momentum_") + axis[a] + "_kg_m_per_s");
    // A run without water has no water stage, hence no water-force columns: the force is zero.
    auto w = history_column(h5, "coupled", std::string("water_force_") + axis[a] + "_N");
    if (w.empty()) w.assign(rows, 0.0);
    // A field that never ends takes out the momentum of the floes it puts back at rest.
    auto r = history_column(h5, "coupled", std::string("recycled_momentum_") + axis[a] + "_kg_m_per_s");
    if (r.empty()) r.assign(rows, 0.0);
    for (std::size_t k = 0; k < rows && k < r.size(); ++k) p[k] += r[k];
    const auto f = history_column(h5, "ice_load", std::string("force_") + axis[a] + "_N");
    const auto j = history_column(h5, "coupled", std::string("ice_contact_impulse_") + axis[a] + "_N_s");
    if (p.size() != rows || w.size() != rows || f.size() != rows || j.size() != rows || r.size() != rows) return ImpulseBalance{};
    double contact = 0.0, water = 0.0, gross = std::abs(p[0]);
    for (std::size_t k = 1; k < rows; ++k) {
      const double jc = -0.5 * dt * (f[k - 1] + f[k]), jw = 0.5 * dt * (w[k - 1] + w[k]);
      contact += jc;
      water += jw;
      gross += std::abs(jc) + std::abs(jw);
      b.worst[a] = std::max(b.worst[a], std::abs(p[k] - p[0] - contact - water));
      b.worst_ledger[a] = std::max(b.worst_ledger[a], std::abs(j[k] - j[0] - contact));
    }
    b.momentum_change[a] = p.back() - p[0];
    b.contact[a] = contact;
    b.water[a] = water;
    b.gross[a] = gross + std::abs(p.back());
    b.scale = std::max(b.scale, b.gross[a]);
  }
  return b;
}

}  // namespace periship::test
