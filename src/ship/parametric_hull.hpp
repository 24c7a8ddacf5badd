#pragma once
// A parametric hull of the paper's standard container ship (Table 1: Lpp 230 m, B 32.2 m,
// T 10.8 m; model 4.3671 m), block coefficient about 0.65, with a raked stem, a transom and a
// V-keel with full (power-law) sections. The lines are ours, not the real ship's: the paper
// gives only the main dimensions. The depth (19 m at full scale) is assumed.
//
// Shape, in a length parameter u in [0, 1] at each height z:
//   waterline breadth fraction X: run  1 - (1 - X_t) r^p_a  over the aft run_fraction,
//                                 1 over the parallel middle body,
//                                 entrance 1 - s^p_f over the forward entrance_fraction;
//   sections: y = -(B/2) X Z(z), Z = 1 - (1 - z/T)^q below the waterline, 1 above it;
//   the stem x_stem(z) = Lpp/2 + (z - T) tan(rake): the FP at the waterline, raked forward
//   above it and receding below it, and the entrance stretches to it at every height.
#include "ship/hull_mesh.hpp"

namespace periship::ship {

struct ContainerHullParams {
  double length = 230.0;  // Lpp
  double breadth = 32.2;
  double draft = 10.8;  // design draft T
  double depth = 19.0;  // keel to deck (assumed: not in Table 1)
  double triangle_size = 2.0;
  double stem_rake_deg = 30.0;  // from the vertical
  double entrance_fraction = 0.40;
  double run_fraction = 0.44;
  double entrance_exponent = 1.8;
  double run_exponent = 1.7;
  double transom_fraction = 0.25;  // half-breadth at the transom / (B/2)
  double section_exponent = 10.0;  // q
  // These give CB 0.65 (0.652 with 1.5 m triangles at full scale), C_WP 0.735, LCB 1.8 % Lpp aft.
  // Bow segment only: the hull forward of x = Lpp/2 - bow_length (0: whole hull), closed by a
  // flat cut. bow_length must be at least the entrance length.
  double bow_length = 0.0;

  // The same hull at another length: every dimension scaled by length / 230 m.
  static ContainerHullParams table1(double length, double triangle_size);
};

// Throws std::invalid_argument for inconsistent parameters (e.g. a bow cut inside the entrance).
HullMesh container_hull(const ContainerHullParams& p);

}  // namespace periship::ship
