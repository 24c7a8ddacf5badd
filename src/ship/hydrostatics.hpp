#pragma once
// Hull hydrostatics at any pose: the hull is clipped at the water plane z = level (world) and
// the underwater part integrated exactly (piecewise-linear surface, divergence theorem).
//
// Volume: V = oint x n_x dA = oint y n_y dA = oint z n_z dA over the closed underwater surface.
// The waterplane closes it, but its normal is +z and z = level on it, so it adds nothing to any
// of the three (z measured from the level); the three are computed apart as a check.
// Centre of buoyancy: int x dV = oint x z n_z dA, int y dV = oint y z n_z dA,
// int z dV = oint (z^2/2) n_z dA (again no waterplane term).
// Waterplane area and moments: oint f(x, y) n_z dA = 0 for any f of x and y alone, so
// int_wp f dA = -int_wetted f n_z dA.
// Per triangle, int f g dA = (A/12)(sum f_i g_i + sum f_i sum g_i) for linear f and g.
#include <Eigen/Dense>  // Core + cross products (Geometry) + determinants (LU)

#include "ship/hull_mesh.hpp"

namespace periship::ship {

// world = rotation * body + translation
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  Vec3 apply(const Vec3& body) const { return rotation * body + translation; }
};

struct Hydrostatics {
  double volume = 0.0;                     // from the z direction
  Vec3 volume_by_axis = Vec3::Zero();      // from x, y and z
  Vec3 centre_of_buoyancy = Vec3::Zero();  // world
  double wetted_area = 0.0;                // underwater hull surface
  double waterplane_area = 0.0;
  // Second moment of the waterplane about the world x axis through its centroid, for BM_T.
  double waterplane_ixx = 0.0;  // int (y - yc)^2 dA
};

Hydrostatics hydrostatics(const HullMesh& body_mesh, const Pose& pose, double level = 0.0);

// Buoyancy rho g V upward at the centre of buoyancy, and its moment about `about` (world).
struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};
Wrench buoyancy_wrench(const Hydrostatics& h, double water_density, double gravity, const Vec3& about);

// Mass properties of the closed mesh as a uniform solid of unit density (tetrahedra from the
// origin; covariance (det/120) A [[2,1,1],[1,2,1],[1,1,2]] A^T per tetrahedron).
struct SolidProperties {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centroid, per unit density
};
SolidProperties solid_properties(const HullMesh& mesh);

}  // namespace periship::ship
