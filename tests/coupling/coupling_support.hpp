#pragma once
// A small coupled scene for the coupling tests: a box-shaped hull (3 m x 2 m x 1 m) and a soft
// floe of 4 x 4 x 2 points (dx = 0.25 m, E = 18 MPa so the step is 10x the ice's), no water and
// no gravity: a closed system unless a test adds a force.
#include <memory>

#include "coupling/ship_ice_coupling.hpp"
#include "peri/lattice.hpp"
#include "peri/material.hpp"
#include "peri/stable_time_step.hpp"

namespace periship::test {

// A ledger's vector (peri::Ledger::Vec) as the ship's.
inline ship::Vec3 vec(const peri::Ledger::Vec& a) { return {a[0], a[1], a[2]}; }

inline ship::HullMesh box_hull(double a, double b, double c) {
  ship::HullMesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) m.vertices.emplace_back(i * a, j * b, k * c);
  auto quad = [&](int p, int q, int r, int s) {
    m.triangles.push_back({p, q, r});
    m.triangles.push_back({p, r, s});
  };
  quad(0, 2, 3, 1);
  quad(4, 5, 7, 6);
  quad(0, 1, 5, 4);
  quad(2, 6, 7, 3);
  quad(0, 4, 6, 2);
  quad(1, 3, 7, 5);
  return m;
}

struct CoupledBox {
  static constexpr double kDx = 0.25;
  peri::Solid ice;
  std::vector<peri::BoundaryCondition> conditions;
  std::unique_ptr<ship::Ship> ship;
  std::unique_ptr<coupling::HullContact> hull;
  std::unique_ptr<coupling::ShipIceCoupling> coupling;
  double dt = 0.0;

  // free: a dynamic ship of mass ship_mass with all six dofs; otherwise held at rest (kinematic).
  CoupledBox(bool free, double ship_mass, const ship::Vec3& floe_min, const ship::Vec3& floe_velocity,
             const coupling::HullContactOptions& contact = {}, double dt_fraction = 0.5) {
    ice.material.youngs_modulus = 1.8e7;
    ice.fracture = false;
    peri::fill_box(
        ice.points,
        peri::Box{{floe_min.x(), floe_min.y(), floe_min.z()}, {floe_min.x() + 1.0, floe_min.y() + 1.0, floe_min.z() + 0.5}}, kDx,
        0);
    ice.build_bonds();
    for (std::size_t i = 0; i < ice.points.size(); ++i) {
      ice.points.vx[i] = floe_velocity.x();
      ice.points.vy[i] = floe_velocity.y();
      ice.points.vz[i] = floe_velocity.z();
    }
    ship::ShipBodyConfig body;
    body.hull = box_hull(3, 2, 1);
    body.mass = ship_mass;
    body.centre_of_mass = ship::Vec3(1.5, 1.0, 0.5);
    body.inertia = ship_mass / 12.0 * ship::Vec3(2 * 2 + 1, 3 * 3 + 1, 3 * 3 + 2 * 2);  // solid box
    body.dofs = ship::Dofs::All;
    body.kinematic = !free;
    body.gravity = 0.0;
    ship::MotionConfig motion;
    motion.mode = free ? ship::MotionMode::Thrust : ship::MotionMode::PrescribedSpeed;
    motion.speed = 0.0;
    motion.thrust.times = {0.0};
    motion.thrust.values = {0.0};
    motion.resistance.kind = ship::ResistanceKind::Quadratic;
    motion.resistance.reference_force = 0.0;
    ship = std::make_unique<ship::Ship>(body, motion);
    const double c = peri::micromodulus(ice.material, ice.family.horizon_factor * kDx);
    hull = std::make_unique<coupling::HullContact>(ship->body().body_mesh(), contact, c, kDx, ice.material.density);
    dt = dt_fraction * peri::stable_time_step(ice.points, ice.bonds, ice.material.density);
  }
  // water and sleeping: optional, borrowed (as in the coupling).
  void start(const forces::WaterForces* water = nullptr, approx::SleepingFloes* sleeping = nullptr) {
    coupling = std::make_unique<coupling::ShipIceCoupling>(ice, conditions, *ship, *hull, nullptr, water, sleeping);
    coupling->start();
  }
};

}  // namespace periship::test
