#pragma once
// The water's force on four points at once (gravity, buoyancy, drag: water.hpp has the laws),
// written with GCC's vector extensions: one source that g++ compiles to AVX2 operations here
// and to narrower vectors or scalars on a machine without them (g++ does not vectorise the
// point-by-point loop, which mixes byte masks with doubles). Every lane computes every term and
// the switches become selects, so a point whose face is dry or bonded, or that the pass does not
// visit, adds exact zeros.
#include <cstdint>
#include <cstring>

namespace periship::forces::lanes {

using f64x4 = double __attribute__((vector_size(32)));
using i64x4 = std::int64_t __attribute__((vector_size(32)));  // comparisons give 0 or -1 per lane
using u8x4 = std::uint8_t __attribute__((vector_size(4)));

inline f64x4 load(const double* a) {
  f64x4 v;
  std::memcpy(&v, a, sizeof v);  // an unaligned vector load
  return v;
}
inline void store(double* a, f64x4 v) { std::memcpy(a, &v, sizeof v); }
inline i64x4 load_bytes(const std::uint8_t* a) {
  u8x4 v;
  std::memcpy(&v, a, sizeof v);
  return __builtin_convertvector(v, i64x4);
}
inline f64x4 splat(double x) { return f64x4{x, x, x, x}; }
inline i64x4 splat(std::int64_t x) { return i64x4{x, x, x, x}; }
inline f64x4 select(i64x4 mask, f64x4 if_set, f64x4 if_clear) { return mask ? if_set : if_clear; }
inline f64x4 abs(f64x4 v) { return reinterpret_cast<f64x4>(reinterpret_cast<i64x4>(v) & splat(INT64_MAX)); }

// The constants of the laws, read once per pass.
struct WaterConstants {
  double level;   // waterline z, m
  double weight;  // rho_i g, N/m^3 (eq 14)
  double rho_g;   // rho_w g (eqs 15-16)
  double form;    // 1/4 rho_w C_d
  double skin;    // rho_w k_s
  double current[3];
};

// Four points' inputs: height, velocity, spacing, 1 / volume, exposed faces (bit f for face f:
// -x, +x, -y, +y, -z, +z) and whether the pass visits them (-1) or not (0).
struct PointsX4 {
  f64x4 z, vx, vy, vz, spacing, inv_volume;
  i64x4 faces, visited;
};
struct ForcesX4 {
  f64x4 fx, fy, fz;  // force densities to add, N/m^3
  f64x4 drag_power;  // force . velocity of the drag, W
};

template <bool Gravity, bool Buoyancy, bool Drag>
inline ForcesX4 water_forces(const WaterConstants& c, const PointsX4& in) {
  const f64x4 zero = splat(0.0), one = splat(1.0), d = in.spacing;
  // Immersed length l_w (eq 16), clamped as immersed_length() does.
  const f64x4 l = c.level - (in.z - 0.5 * d);
  const f64x4 lw = select(l < zero, zero, select(l > d, d, l));
  f64x4 f0 = zero, f1 = zero, f2 = zero, power = zero;
  if constexpr (Gravity) f2 -= c.weight;           // eq 14
  if constexpr (Buoyancy) f2 += c.rho_g * lw / d;  // eqs 15-16
  if constexpr (Drag) {
    const f64x4 ux = in.vx - c.current[0], uy = in.vy - c.current[1], uz = in.vz - c.current[2];
    auto exposed = [&](int face) { return (in.faces & splat(std::int64_t{1} << face)) != 0; };
    auto count = [&](i64x4 mask) { return select(mask, one, zero); };
    // Wet area of the exposed faces along each axis: the side faces over l_w, the lower face
    // once the point touches water, the upper one only when it is fully under. Two exposed
    // faces of one axis count as twice the area, which is exact in binary.
    const i64x4 lower = exposed(4) & (lw > zero), upper = exposed(5) & (lw >= d);
    const f64x4 side = d * lw;
    const f64x4 area_x = side * (count(exposed(0)) + count(exposed(1)));
    const f64x4 area_y = side * (count(exposed(2)) + count(exposed(3)));
    const f64x4 area_z = d * d * (count(lower) + count(upper));
    // Form drag -1/4 rho_w C_d A |u_a| u_a per axis, and the skin drag on the wet lower face.
    const f64x4 skin_area = c.skin * d * d;
    const f64x4 force0 = zero - c.form * area_x * abs(ux) * ux - select(lower, skin_area * ux, zero);
    const f64x4 force1 = zero - c.form * area_y * abs(uy) * uy - select(lower, skin_area * uy, zero);
    const f64x4 force2 = zero - c.form * area_z * abs(uz) * uz;
    f0 += force0 * in.inv_volume;
    f1 += force1 * in.inv_volume;
    f2 += force2 * in.inv_volume;
    power = force0 * in.vx + force1 * in.vy + force2 * in.vz;
  }
  return {select(in.visited, f0, zero), select(in.visited, f1, zero), select(in.visited, f2, zero),
          select(in.visited, power, zero)};
}

}  // namespace periship::forces::lanes
