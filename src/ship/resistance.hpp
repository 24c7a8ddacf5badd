#pragma once
// Open-water (calm-water) resistance R(V) of the hull in surge, and the speed where a thrust
// balances it.
//   ittc1957:  R = 1/2 rho S V^2 (1 + k) C_F,  C_F = 0.075 / (log10 Re - 2)^2,  Re = V L / nu
//              (ITTC 1957 model-ship correlation line with a form factor k, ITTC 7.5-02-02-02).
//   table:     piecewise-linear R(V) through the user's points, R(0) = 0, beyond the last point
//              R grows as V^2 from it.
//   quadratic: R = R_ref (V / V_ref)^2.
// R is odd in V (it opposes the motion).
#include <vector>

namespace periship::ship {

enum class ResistanceKind { Ittc1957, Table, Quadratic };

struct ResistanceModel {
  ResistanceKind kind = ResistanceKind::Ittc1957;
  // ittc1957
  double water_density = 1000.0;           // kg/m^3
  double wetted_area = 0.0;                // S, m^2
  double length = 0.0;                     // L for Re (the waterline length), m
  double form_factor = 0.0;                // k
  double kinematic_viscosity = 1.1386e-6;  // m^2/s: fresh water at 15 C (ITTC 7.5-02-01-03)
  // table
  std::vector<double> speeds, forces;
  // quadratic
  double reference_speed = 1.0, reference_force = 0.0;

  double operator()(double speed) const;
  // Friction coefficient of the ITTC 1957 line at this Reynolds number (Re below 1e4 is held
  // at 1e4, where the line has no meaning anyway and R ~ V^2 is negligible).
  static double ittc1957_cf(double reynolds);
  // The speed V >= 0 where R(V) = thrust (bisection; R is increasing in V). 0 for thrust <= 0.
  double balance_speed(double thrust) const;
};

// A piecewise-linear function of time through (t_i, f_i), t non-decreasing (a repeated time
// makes a step), held at the end values outside the table.
struct TimeCurve {
  std::vector<double> times, values;
  double operator()(double t) const;
};

}  // namespace periship::ship
