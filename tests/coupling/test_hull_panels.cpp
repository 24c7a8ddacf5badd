// The ice load on hull panels: the panel areas against a box's closed form and the mesh's total
// area, the grid's F_max between brute-force maxima over windows of side a and a/2, a uniform
// pressure, a point load, the run's peaks, the contact list of the force pass, and the
// published pressure-area curve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "coupling/coupling_support.hpp"
#include "coupling/hull_panels.hpp"
#include "ship/wigley_hull.hpp"
#include "tolerance.hpp"

using namespace periship;
using coupling::HullContactPoint;
using coupling::HullPanels;
using periship::test::near_rel;
using ship::Vec3;

namespace {

constexpr double kL = 7.3, kB = 2.9, kD = 4.1;  // no face of the box on a cell edge (checked below)

// The box [-L/2, L/2] x [-B/2, B/2] x [0, D]: centre plane y = 0, keel at z = 0.
ship::HullMesh centred_box() {
  ship::HullMesh m = test::box_hull(kL, kB, kD);
  for (Vec3& v : m.vertices) v -= Vec3(kL / 2, kB / 2, 0);
  return m;
}

// n points spread over the triangles `use` accepts, by area, each with a force of random size
// along the inward normal (the push of ice on the plating).
std::vector<HullContactPoint> contacts_on(const ship::HullMesh& m, int n, std::mt19937& rng,
                                          bool (*use)(const Vec3& outward_normal)) {
  std::vector<double> cumulative;
  std::vector<std::size_t> which;
  double total = 0.0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 a = m.area_vector(t);
    if (!use(a.normalized())) continue;
    total += a.norm();
    cumulative.push_back(total);
    which.push_back(t);
  }
  std::uniform_real_distribution<double> u(0.0, 1.0), size(500.0, 2000.0);
  std::vector<HullContactPoint> out;
  for (int k = 0; k < n; ++k) {
    const std::size_t pick = std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total) - cumulative.begin();
    const std::size_t t = which[std::min(pick, which.size() - 1)];
    double r1 = u(rng), r2 = u(rng);
    if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
    const auto& tri = m.triangles[t];
    const Vec3 &a = m.vertices[tri[0]], &b = m.vertices[tri[1]], &c = m.vertices[tri[2]];
    out.push_back({a + r1 * (b - a) + r2 * (c - a), -size(rng) * m.area_vector(t).normalized()});
  }
  return out;
}

// The largest |sum of forces| over every window [X, X + s) x [Z, Z + s) on one side. When the
// forces on a side have pairwise non-negative dot products, |sum| only grows with the set, so
// the maximum over all positions is reached with the window's low edges at contacts' x and z:
// the enumeration below is exact.
double brute_max(const std::vector<HullContactPoint>& all, int side, double s) {
  std::vector<HullContactPoint> c;
  for (const auto& k : all)
    if ((k.on_hull.y() >= 0.0) == (side == 0)) c.push_back(k);
  double best = 0.0;
  for (const auto& cx : c)
    for (const auto& cz : c) {
      const double x = cx.on_hull.x(), z = cz.on_hull.z();
      Vec3 sum = Vec3::Zero();
      for (const auto& k : c)
        if (k.on_hull.x() >= x && k.on_hull.x() < x + s && k.on_hull.z() >= z && k.on_hull.z() < z + s) sum += k.force;
      best = std::max(best, sum.norm());
    }
  return best;
}

// The precondition of brute_max's exactness and of the lower bound: pairwise dot >= 0 per side.
bool forces_agree_per_side(const std::vector<HullContactPoint>& c) {
  for (const auto& p : c)
    for (const auto& q : c)
      if ((p.on_hull.y() >= 0.0) == (q.on_hull.y() >= 0.0) && p.force.dot(q.force) < 0.0) return false;
  return true;
}

bool contains(const coupling::HullPanel& p, const Vec3& q) {
  return (q.y() >= 0.0) == (p.side == 0) && q.x() >= p.x_low && q.x() < p.x_high && q.z() >= p.z_low && q.z() < p.z_high;
}

double overlap(double lo, double hi, double a, double b) { return std::max(0.0, std::min(hi, b) - std::max(lo, a)); }

// The grid's F_max against the brute force, per size and side: grid <= brute(a) always (a
// panel is one of the windows, and skipping panels only lowers the grid's maximum); grid >=
// brute(a/2) when no panel is skipped and the forces agree (every window of side a/2 lies in
// a panel, whose set of contacts is then larger). Returns the tightest margins seen.
void check_bounds(const ship::HullMesh& mesh, const std::vector<HullContactPoint>& contacts, double& upper_margin,
                  double& lower_margin) {
  ASSERT_TRUE(forces_agree_per_side(contacts));
  coupling::HullPanelOptions all;
  all.min_area_fraction = 0.0;
  HullPanels grid(mesh, all), skipping(mesh);
  grid.add_step(0.0, contacts);
  skipping.add_step(0.0, contacts);
  for (std::size_t k = 0; k < grid.sizes(); ++k) {
    const double a = std::sqrt(grid.nominal_area(k));
    double per_side[2] = {0.0, 0.0};
    for (const auto& p : grid.panels(k)) {
      Vec3 sum = Vec3::Zero();
      for (const auto& c : contacts)
        if (contains(p, c.on_hull)) sum += c.force;
      if (p.kept) per_side[p.side] = std::max(per_side[p.side], sum.norm());
    }
    const double big = std::max(brute_max(contacts, 0, a), brute_max(contacts, 1, a));
    const double small = std::max(brute_max(contacts, 0, a / 2), brute_max(contacts, 1, a / 2));
    const double f = grid.last_step()[k].force;
    // The binned sum against a direct sum over each panel's window: the same contacts, summed
    // in another order; 1e-12 for that rounding.
    EXPECT_TRUE(near_rel(f, std::max(per_side[0], per_side[1]), 1e-12)) << "A = " << grid.nominal_area(k);
    // 1e-12: rounding of sums of up to a few hundred forces of 2 kN
    EXPECT_LE(f, big * (1 + 1e-12)) << "A = " << grid.nominal_area(k);
    EXPECT_LE(skipping.last_step()[k].force, f * (1 + 1e-12));
    EXPECT_GE(f, small * (1 - 1e-12)) << "A = " << grid.nominal_area(k);
    EXPECT_GT(small, 0.0);
    upper_margin = std::min(upper_margin, big / f);
    lower_margin = std::min(lower_margin, f / small);
  }
}

}  // namespace

// Each panel's area against the box's closed form: the side face's part in the window, plus
// half the bottom's width (B/2) along the window when it holds z = 0 (and the deck likewise),
// plus B/2 along z for each end face the window holds. Clipping is exact for the mesh: measured
// 2.6e-15 relative; 1e-12 for rounding.
TEST(HullPanels, PanelAreasOnABoxMatchTheClosedForm) {
  const HullPanels panels(centred_box());
  for (std::size_t k = 0; k < panels.sizes(); ++k) {
    const double h = 0.5 * std::sqrt(panels.nominal_area(k));
    // Precondition of the closed form: no face lies within 1e-6 h of a window edge.
    for (const double length : {kL, kD}) {
      const double cells = length / h + 0.5;
      ASSERT_GT(std::abs(cells - std::round(cells)), 1e-6) << "A = " << panels.nominal_area(k);
    }
    int full = 0;
    for (const auto& p : panels.panels(k)) {
      const double ox = overlap(p.x_low, p.x_high, -kL / 2, kL / 2), oz = overlap(p.z_low, p.z_high, 0.0, kD);
      double expected = ox * oz;
      auto holds = [](double lo, double hi, double v) { return v >= lo && v < hi; };
      if (holds(p.z_low, p.z_high, 0.0)) expected += ox * kB / 2;
      if (holds(p.z_low, p.z_high, kD)) expected += ox * kB / 2;
      if (holds(p.x_low, p.x_high, -kL / 2)) expected += oz * kB / 2;
      if (holds(p.x_low, p.x_high, kL / 2)) expected += oz * kB / 2;
      EXPECT_TRUE(near_rel(p.area, expected, 1e-12, 1e-12)) << p.x_low << " " << p.z_low << " side " << p.side;
      EXPECT_EQ(p.kept, expected >= 0.1 * panels.nominal_area(k));
      full += near_rel(p.area, 4 * h * h, 1e-12) ? 1 : 0;
    }
    EXPECT_GT(full, 0);
  }
}

// Every cell is in four panels, so the panels' areas sum to 4x the mesh's surface: on the
// Wigley hull (curved, cut by the centre plane along its keel and stems) measured 2.3e-14
// relative; 1e-12 for rounding.
TEST(HullPanels, PanelAreasConserveTheSurfaceOfAWigleyHull) {
  ship::WigleyParams w;
  w.length = 20, w.breadth = 2, w.draft = 1.25, w.depth = 1.9, w.triangle_size = 0.1;
  const ship::HullMesh mesh = ship::wigley_hull(w);
  const HullPanels panels(mesh);
  for (std::size_t k = 0; k < panels.sizes(); ++k) {
    double total = 0.0;
    for (const auto& p : panels.panels(k)) total += p.area;
    EXPECT_TRUE(near_rel(total, 4 * ship::surface_area(mesh), 1e-12)) << "A = " << panels.nominal_area(k);
  }
}

// Random contacts (150 per side) on the box's sides, bottom and bow end (their inward forces
// agree: pairwise dot >= 0), and on the Wigley hull's sides below the deck. Measured over all
// sizes and cases: brute(a) / grid >= 1.000 (the grid reaches the maximum in some) and
// grid / brute(a/2) >= 1.016.
TEST(HullPanels, GridMaximumIsBetweenBruteForceMaximaOfSidesAAndHalfA) {
  std::mt19937 rng(17);
  double upper = 1e9, lower = 1e9;
  const ship::HullMesh box = centred_box();
  for (int trial = 0; trial < 3; ++trial) {
    const auto contacts = contacts_on(box, 300, rng, [](const Vec3& n) { return n.z() < 0.5 && n.x() > -0.5; });
    check_bounds(box, contacts, upper, lower);
  }
  ship::WigleyParams w;
  w.length = 20, w.breadth = 2, w.draft = 1.25, w.depth = 1.9, w.triangle_size = 0.1;
  const ship::HullMesh wigley = ship::wigley_hull(w);
  for (int trial = 0; trial < 3; ++trial) {
    const auto contacts = contacts_on(wigley, 300, rng, [](const Vec3& n) { return n.z() < 0.5; });
    check_bounds(wigley, contacts, upper, lower);
  }
  std::printf("brute(a) / grid >= %.6f, grid / brute(a/2) >= %.6f\n", upper, lower);
}

// A uniform pressure p over the side y = B/2, as contacts on a lattice of spacing d: a panel
// inside the face holds floor(a/d)^2 or up to ceil(a/d)^2 of them, so F_max lies between
// p d^2 floor(a/d)^2 and p d^2 ceil(a/d)^2 (-4 %..+4 % of p A at A = 0.5 m^2, -0.2 %..+1.1 % at
// 10 m^2), and the largest pressure, on a panel of surface a^2 inside the face, between those
// over a^2. Measured F_max / (p A): 1.037, 1.000, 1.008, 1.004, 0.999 for A = 0.5 ... 10 m^2.
TEST(HullPanels, UniformPressureOnAFlatSideGivesPressureTimesArea) {
  const double p = 1.0e6, d = 0.02;
  std::vector<HullContactPoint> contacts;
  for (double x = -kL / 2 + d / 2; x < kL / 2; x += d)
    for (double z = d / 2; z < kD; z += d) contacts.push_back({Vec3(x, kB / 2, z), Vec3(0, -p * d * d, 0)});
  HullPanels panels(centred_box());
  const auto& loads = panels.add_step(1.0, contacts);
  for (std::size_t k = 0; k < panels.sizes(); ++k) {
    const double a = std::sqrt(panels.nominal_area(k));
    const double lo = std::floor(a / d), hi = std::ceil(a / d);
    // 1e-9: the sums of up to 25000 equal forces round
    EXPECT_GE(loads[k].force, p * d * d * lo * lo * (1 - 1e-9)) << "A = " << a * a;
    EXPECT_LE(loads[k].force, p * d * d * hi * hi * (1 + 1e-9)) << "A = " << a * a;
    EXPECT_GE(loads[k].pressure, p * d * d * lo * lo / (a * a) * (1 - 1e-9));
    EXPECT_LE(loads[k].pressure, p * d * d * hi * hi / (a * a) * (1 + 1e-9));
    std::printf("A = %4.1f m^2: F_max / (p A) = %.4f, max pressure / p = %.4f\n", a * a, loads[k].force / (p * a * a),
                loads[k].pressure / p);
  }
}

// One contact: it is in four panels of every size, so F_max is its force exactly, and the
// largest pressure is its force over the smallest kept panel holding it. On the side face and
// on the bottom next to the centre plane.
TEST(HullPanels, APointLoadAppearsInEverySize) {
  HullPanels panels(centred_box());
  for (const Vec3& at : {Vec3(1.234, kB / 2, 2.345), Vec3(-2.1, 0.01, 0.0)}) {
    const Vec3 force = at.z() > 0 ? Vec3(300, -5e4, 0) : Vec3(0, 0, 5e4);
    const auto& loads = panels.add_step(0.0, {{at, force}});
    for (std::size_t k = 0; k < panels.sizes(); ++k) {
      EXPECT_EQ(loads[k].force, force.norm()) << "A = " << panels.nominal_area(k);
      ASSERT_GE(loads[k].force_panel, 0);
      EXPECT_TRUE(contains(panels.panels(k)[static_cast<std::size_t>(loads[k].force_panel)], at));
      double smallest = 1e9;
      int holding = 0;
      for (const auto& p : panels.panels(k))
        if (p.kept && contains(p, at)) smallest = std::min(smallest, p.area), ++holding;
      EXPECT_EQ(holding, 4);
      // measured 0: the same quotient; 1e-15 for one rounding
      EXPECT_TRUE(near_rel(loads[k].pressure, force.norm() / smallest, 1e-15));
    }
  }
}

// The peaks keep the largest F_max and pressure with their time and panel; the curve's point
// is the peak F_max over A.
TEST(HullPanels, TheRunKeepsThePeaksAndTheirTimes) {
  HullPanels panels(centred_box());
  const Vec3 at(0.5, kB / 2, 1.5);
  panels.add_step(0.1, {{at, Vec3(0, -1e4, 0)}});
  panels.add_step(0.2, {{at, Vec3(0, -3e4, 0)}});
  panels.add_step(0.3, {});
  for (std::size_t k = 0; k < panels.sizes(); ++k) {
    EXPECT_EQ(panels.last_step()[k].force, 0.0);
    EXPECT_EQ(panels.last_step()[k].force_panel, -1);
    const auto& peak = panels.peaks()[k];
    EXPECT_EQ(peak.force, 3e4);
    EXPECT_EQ(peak.force_time, 0.2);
    EXPECT_EQ(peak.pressure_time, 0.2);
    EXPECT_TRUE(contains(panels.panels(k)[static_cast<std::size_t>(peak.force_panel)], at));
    EXPECT_EQ(peak.nominal_pressure(), 3e4 / panels.nominal_area(k));
  }
}

// The filtered panel force is each panel's force averaged over the filter's window: a spike one
// step long counts as its force over the window's steps, a sustained load as itself, and the
// filter's state carries through a checkpoint so a restored run ends where the unbroken one does.
TEST(HullPanels, TheFilteredForceIsThePanelsAverageOverTheWindow) {
  coupling::HullPanelOptions o;
  o.filter_steps = 80;  // blocks of 10 steps, 8 to the window
  HullPanels panels(centred_box(), o);
  EXPECT_EQ(panels.block_steps(), 10);
  EXPECT_EQ(panels.window_blocks(), 8);
  const Vec3 at(0.5, kB / 2, 1.5);
  // Steps 1-100: a 1e6 N spike at step 5 and nothing else; then 200 steps of a steady 2e3 N.
  for (int n = 1; n <= 300; ++n) {
    std::vector<HullContactPoint> c;
    if (n == 5) c.push_back({at, Vec3(0, -1e6, 0)});
    if (n > 100) c.push_back({at, Vec3(0, -2e3, 0)});
    panels.add_step(0.01 * n, c);
    if (n == 150) {  // a checkpoint mid-run, restored into a fresh object
      HullPanels copy(centred_box(), o);
      copy.restore(panels.state());
      for (int m = 151; m <= 300; ++m) copy.add_step(0.01 * m, {{at, Vec3(0, -2e3, 0)}});
      for (std::size_t k = 0; k < copy.sizes(); ++k)
        EXPECT_EQ(copy.peaks()[k].filtered_force, 1e6 / 80.0 > 2e3 ? 1e6 / 80.0 : 2e3);
    }
  }
  for (std::size_t k = 0; k < panels.sizes(); ++k) {
    const auto& peak = panels.peaks()[k];
    EXPECT_EQ(peak.force, 1e6);  // the raw peak is the spike
    // The spike over the window's 80 steps: 12,500 N, above the steady 2,000 N; exact sums of
    // integers in doubles, so equal.
    EXPECT_EQ(peak.filtered_force, 1e6 / 80.0);
    EXPECT_EQ(peak.filtered_time, 0.8);  // the first full window (steps 1-80) holds the spike
    EXPECT_EQ(peak.filtered_nominal_pressure(), 1e6 / 80.0 / panels.nominal_area(k));
  }
  // Without the spike, the steady load is its own average once a window lies inside it.
  HullPanels steady(centred_box(), o);
  for (int n = 1; n <= 200; ++n)
    steady.add_step(0.01 * n, n > 100 ? std::vector<HullContactPoint>{{at, Vec3(0, -2e3, 0)}} : std::vector<HullContactPoint>{});
  for (const auto& peak : steady.peaks()) EXPECT_NEAR(peak.filtered_force, 2e3, 1e-9);
  // No filter asked for: nothing filtered, the raw peaks as before.
  HullPanels raw(centred_box());
  raw.add_step(0.1, {{at, Vec3(0, -1e6, 0)}});
  EXPECT_EQ(raw.peaks()[0].filtered_force, 0.0);
  EXPECT_EQ(raw.peaks()[0].force, 1e6);
}

// The force pass lists its contacts when asked: one per point in contact, on the hull surface
// (body frame) at the contact's distance from the point, with forces (body frame) summing to
// the reaction on the ship (world frame); the pass's results are the same to the bit.
TEST(HullPanels, TheForcePassListsItsContactsWithoutChangingItsResults) {
  const ship::HullMesh box = centred_box();
  coupling::HullContact contact(box, {}, 1e12, 0.25, 900.0);
  ship::Pose pose;
  pose.rotation = Eigen::AngleAxisd(0.4, Vec3(0.1, 0.2, 1.0).normalized()).toRotationMatrix();
  pose.translation = Vec3(5, -2, 0.3);
  std::mt19937 rng(5);
  peri::Particles ice;
  std::uniform_real_distribution<double> gap(0.01, 0.2);
  for (const auto& c : contacts_on(box, 200, rng, [](const Vec3&) { return true; })) {
    const Vec3 q = c.on_hull - gap(rng) * c.force.normalized();  // outside, some beyond the radius
    const Vec3 w = pose.apply(q);
    ice.add(w.x(), w.y(), w.z(), 0.25, 0);
  }
  peri::Particles plain = ice, listed = ice;
  EXPECT_TRUE(contact.contacts().empty());
  const auto r0 = contact.add_forces(plain, pose, Vec3(1, 0, 0), Vec3(0, 0, 0.05));
  EXPECT_TRUE(contact.contacts().empty());  // off by default
  coupling::HullContact listing(box, {}, 1e12, 0.25, 900.0);
  listing.keep_contacts(true);
  const auto r1 = listing.add_forces(listed, pose, Vec3(1, 0, 0), Vec3(0, 0, 0.05));
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(r0.on_ship.force[d], r1.on_ship.force[d]);
    EXPECT_EQ(r0.on_ship.torque[d], r1.on_ship.torque[d]);
  }
  EXPECT_EQ(r0.potential_energy, r1.potential_energy);
  EXPECT_EQ(plain.fx, listed.fx);
  EXPECT_EQ(plain.fz, listed.fz);
  ASSERT_EQ(listing.contacts().size(), r1.points_in_contact);
  ASSERT_GT(r1.points_in_contact, 50u);
  Vec3 sum = Vec3::Zero();
  std::int64_t previous = -1;
  for (const auto& c : listing.contacts()) {
    // The ice point's side: its index (in point order) and the force the pass added to it,
    // V_i f, to the bit; the hull's force is minus it rotated to the body frame.
    ASSERT_GT(c.point, previous);
    ASSERT_LT(c.point, static_cast<std::int64_t>(ice.size()));
    previous = c.point;
    const auto i = static_cast<std::size_t>(c.point);
    EXPECT_EQ(c.on_point.x(), ice.volume[i] * listed.fx[i]);
    EXPECT_EQ(c.on_point.y(), ice.volume[i] * listed.fy[i]);
    EXPECT_EQ(c.on_point.z(), ice.volume[i] * listed.fz[i]);
    EXPECT_LT((pose.rotation * c.force + c.on_point).norm(), 1e-12 * c.on_point.norm());
    sum += pose.rotation * c.force;
    const Vec3& q = c.on_hull;
    // On the box's surface: one coordinate at a face. Measured 0; 1e-12 m for rounding.
    const double to_face = std::min(
        {std::abs(std::abs(q.x()) - kL / 2), std::abs(std::abs(q.y()) - kB / 2), std::abs(q.z()), std::abs(q.z() - kD)});
    EXPECT_LT(to_face, 1e-12);
  }
  // measured 2e-15 relative (the forces rotated to the body frame and back); 1e-12 for rounding
  EXPECT_TRUE(near_rel(sum.x(), r1.on_ship.force.x(), 1e-12, 1e-9 * r1.on_ship.force.norm()));
  EXPECT_TRUE(near_rel(sum.y(), r1.on_ship.force.y(), 1e-12, 1e-9 * r1.on_ship.force.norm()));
  EXPECT_TRUE(near_rel(sum.z(), r1.on_ship.force.z(), 1e-12, 1e-9 * r1.on_ship.force.norm()));
  // The listed contacts feed the panels: F_max is at most the sum of the contacts' sizes.
  double sizes = 0.0;
  for (const auto& c : listing.contacts()) sizes += c.force.norm();
  HullPanels panels(box);
  for (const auto& load : panels.add_step(0.0, listing.contacts())) {
    EXPECT_GT(load.force, 0.0);
    EXPECT_LE(load.force, sizes * (1 + 1e-12));
  }
}

// The published curve: 7.4 MPa at 1 m^2 (the fit's coefficient), 7.4 x 10^-0.7 = 1.48 MPa at
// 10 m^2 and held there beyond.
TEST(HullPanels, PublishedPressureAreaCurve) {
  EXPECT_TRUE(near_rel(coupling::masterson_frederking_pressure(1.0), 7.4e6, 1e-15));
  EXPECT_TRUE(near_rel(coupling::masterson_frederking_pressure(10.0), 1.48e6, 3e-3));  // 1.4765 MPa
  EXPECT_EQ(coupling::masterson_frederking_pressure(40.0), coupling::masterson_frederking_pressure(10.0));
  EXPECT_TRUE(near_rel(coupling::masterson_frederking_pressure(0.5), 7.4e6 * std::pow(2.0, 0.7), 1e-15));
  EXPECT_THROW(coupling::masterson_frederking_pressure(0.0), std::invalid_argument);
}
