#pragma once
// A peridynamic solid: its points, their bonds, the material and the modelling options.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "peri/bond_forces.hpp"
#include "peri/bonds.hpp"
#include "peri/material.hpp"
#include "peri/particles.hpp"
#include "peri/point_ranges.hpp"

namespace periship::peri {

struct Solid {
  Particles points;
  Bonds bonds;
  Material material;
  FamilyOptions family;
  StiffnessOptions stiffness;
  bool fracture = true;  // false: elastic bonds that never break (no test in the loop)
  std::size_t initial_bonds = 0;
  // Sleeping floes (approx/sleeping_floes.hpp): when `some_asleep`, the step's passes visit only the awake
  // points (the bond loop the `awake` list, ascending; the integrator the `awake_ranges`; the others test
  // `asleep_flag`); the sleeping floes move as rigid bodies on their own clock. When `some_rigid`, some
  // awake points belong to rigid floes that move every step: the contact and water passes visit them, the
  // bond loop and the integrator do not (they follow `deforming`), and their floes move them instead.
  struct ActivePoints {
    bool some_asleep = false;
    bool some_rigid = false;
    std::vector<std::int32_t> awake;
    // The awake points as ranges [first, last) of consecutive indices, at most kMaxRange long so that
    // threads can share them out evenly (a floe's points are consecutive: a range or so per awake piece).
    static constexpr std::int32_t kMaxRange = 1024;
    PointRanges awake_ranges;               // ranges_of(awake, kMaxRange)
    std::vector<std::uint8_t> asleep_flag;  // per point while some_asleep, else empty
    // Bumped whenever sleeping points move (the sleeping floes catch up only at decisions), so a pass
    // that follows only the awake points' motion (the ice-ice list's rebuild test) knows when to look at all.
    std::uint64_t sleeper_moves = 0;
    std::vector<std::int32_t> deforming;  // while some_rigid: the awake points not in a rigid floe, ascending
    PointRanges deforming_ranges;         // ranges_of(deforming, kMaxRange)
    // Whether the bond loop, the integrator and the hull contact visit a subset, and which (the
    // points that deform); deforming_subset() is null when every point deforms.
    bool some_rigid_or_asleep() const { return some_asleep || some_rigid; }
    const std::vector<std::int32_t>& deforming_points() const { return some_rigid ? deforming : awake; }
    const PointRanges* deforming_subset() const { return some_rigid ? &deforming_ranges : some_asleep ? &awake_ranges : nullptr; }
    PointFilter awake_points() const { return {some_asleep ? asleep_flag.data() : nullptr, false}; }
    PointFilter asleep_points() const { return {some_asleep ? asleep_flag.data() : nullptr, true}; }
  } active;

  // Builds families and stiffnesses for the points already filled in.
  void build_bonds() {
    bonds = find_families(points, family);
    apply_material(points, family, material, stiffness, bonds);
    // The point arrays and the slice starts grew by push_back: give back the slack (the bond
    // arrays are allocated at their size by find_families).
    points.shrink_to_fit();
    bonds.slice_start.shrink_to_fit();
    initial_bonds = bonds.size();
  }
  // Bond force density on every point (overwrites the force arrays).
  void compute_bond_forces() {
    if (active.some_rigid_or_asleep())
      peri::compute_bond_forces_of(material.law, points, bonds, fracture, active.deforming_points());
    else
      peri::compute_bond_forces(material.law, points, bonds, fracture);
  }
};

}  // namespace periship::peri
