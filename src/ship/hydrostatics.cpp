#include "ship/hydrostatics.hpp"

#include <array>

namespace periship::ship {
namespace {

struct Sums {
  Vec3 vol = Vec3::Zero();                 // oint x n_x, y n_y, z n_z
  Vec3 first = Vec3::Zero();               // int x dV, int y dV, int z dV (z from the level)
  double wet = 0, a = 0, ay = 0, ayy = 0;  // waterplane integrals
};

// int f g dA over a triangle with area A: (A/12)(sum f_i g_i + sum f sum g).
double quad(const std::array<double, 3>& f, const std::array<double, 3>& g) {
  return (f[0] * g[0] + f[1] * g[1] + f[2] * g[2] + (f[0] + f[1] + f[2]) * (g[0] + g[1] + g[2])) / 12.0;
}

void add_triangle(const Vec3& p0, const Vec3& p1, const Vec3& p2, Sums& s) {
  const Vec3 a = 0.5 * (p1 - p0).cross(p2 - p0);  // outward area vector n dA
  const double area = a.norm();
  if (area == 0.0) return;
  const std::array<double, 3> x{p0.x(), p1.x(), p2.x()}, y{p0.y(), p1.y(), p2.y()}, z{p0.z(), p1.z(), p2.z()};
  const Vec3 mean = (p0 + p1 + p2) / 3.0;
  s.vol += Vec3(a.x() * mean.x(), a.y() * mean.y(), a.z() * mean.z());
  const double nz = a.z() / area;  // quad() wants A; the n_z factor is constant on the triangle
  s.first += area * nz * Vec3(quad(x, z), quad(y, z), 0.5 * quad(z, z));
  s.wet += area;
  s.a -= a.z();
  s.ay -= a.z() * mean.y();
  s.ayy -= area * nz * quad(y, y);
}

}  // namespace

Hydrostatics hydrostatics(const HullMesh& m, const Pose& pose, double level) {
  std::vector<Vec3> w(m.vertices.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = pose.apply(m.vertices[i]) - Vec3(0, 0, level);
  Sums s;
  for (const auto& t : m.triangles) {
    // Sutherland-Hodgman against z <= 0: at most 4 corners remain; then a fan.
    std::array<Vec3, 4> poly;
    int n = 0;
    for (int e = 0; e < 3; ++e) {
      const Vec3& a = w[t[e]];
      const Vec3& b = w[t[(e + 1) % 3]];
      const bool a_in = a.z() <= 0.0, b_in = b.z() <= 0.0;
      if (a_in) poly[n++] = a;
      if (a_in != b_in) {
        Vec3 c = a + (b - a) * (a.z() / (a.z() - b.z()));
        c.z() = 0.0;
        poly[n++] = c;
      }
    }
    for (int k = 1; k + 1 < n; ++k) add_triangle(poly[0], poly[k], poly[k + 1], s);
  }
  Hydrostatics h;
  h.volume_by_axis = s.vol;
  h.volume = s.vol.z();
  if (h.volume > 0) h.centre_of_buoyancy = s.first / h.volume + Vec3(0, 0, level);
  h.wetted_area = s.wet;
  h.waterplane_area = s.a;
  if (s.a > 0) h.waterplane_ixx = s.ayy - s.a * (s.ay / s.a) * (s.ay / s.a);  // about the centroid's y
  return h;
}

Wrench buoyancy_wrench(const Hydrostatics& h, double rho, double g, const Vec3& about) {
  Wrench w;
  w.force = Vec3(0, 0, rho * g * h.volume);
  w.torque = (h.centre_of_buoyancy - about).cross(w.force);
  return w;
}

SolidProperties solid_properties(const HullMesh& m) {
  SolidProperties p;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d J;
  J << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  Vec3 first = Vec3::Zero();
  for (const auto& t : m.triangles) {
    Eigen::Matrix3d A;
    A << m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]];
    const double det = A.determinant();
    p.volume += det / 6.0;
    first += det / 6.0 * (A.col(0) + A.col(1) + A.col(2)) / 4.0;
    cov += det / 120.0 * A * J * A.transpose();
  }
  p.centroid = first / p.volume;
  cov -= p.volume * p.centroid * p.centroid.transpose();  // about the centroid
  p.inertia = cov.trace() * Eigen::Matrix3d::Identity() - cov;
  return p;
}

}  // namespace periship::ship
