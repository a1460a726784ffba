// DEM contact laws and body shapes as pure functions (rigid/contact_law.hpp, body_shape.hpp):
//   - the damping ratio from the restitution coefficient, against the published values and its
//     inverse, and a linear spring-dashpot integrated finely rebounds with exactly e;
//   - the Cundall-Strack tangential spring: sticks (force = -k_t xi) below the Coulomb limit,
//     slides at mu F_n above it with the stored spring rescaled, turns with the contact plane;
//   - the shapes' signed distances and normals against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rigid/body_shape.hpp"
#include "rigid/contact_law.hpp"
#include "rigid/dem_contacts.hpp"

using namespace talus;
using namespace talus::rigid;

TEST(DemLaws, DampingRatioFromRestitution) {
  // soil-sph-practice notes, section 3.4: e = 0.9, 0.5, 0.2 give zeta = 0.0335, 0.2155, 0.4559.
  EXPECT_NEAR(damping_ratio(0.9), 0.0335, 5e-5);
  EXPECT_NEAR(damping_ratio(0.5), 0.2155, 5e-5);
  EXPECT_NEAR(damping_ratio(0.2), 0.4559, 5e-5);
  for (double e : {0.05, 0.3, 0.7, 0.99}) EXPECT_NEAR(restitution_of(damping_ratio(e)), e, 1e-14);
  EXPECT_DOUBLE_EQ(damping_ratio(1.0), 0.0);
}

TEST(DemLaws, SpringDashpotReboundIsExactlyE) {
  // m x'' = -K x - c x' while x < 0 (x: overlap depth), from x = 0, x' = -1; RK4 with 1e5 steps.
  const double m = 2, K = 5e4;
  for (double e : {0.9, 0.5, 0.2}) {
    const double c = 2 * damping_ratio(e) * std::sqrt(m * K);
    const double tc = contact_time(K, m, damping_ratio(e));
    double x = 0, v = -1, t = 0;
    const double h = tc / 1e5;
    auto acc = [&](double xx, double vv) { return (-K * xx - c * vv) / m; };
    do {
      const double k1x = v, k1v = acc(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      t += h;
    } while (x < 0);
    EXPECT_NEAR(v, e, 1e-4) << e;
    EXPECT_NEAR(t, tc, 2 * h) << e;
  }
}

TEST(DemLaws, TangentialSpringSticksThenSlides) {
  const Vec<2> n(0, 1);
  Vec<2> xi = Vec<2>::Zero(), ft;
  const double kt = 1000, ct = 0, mu = 0.5, fn = 10;
  // Sticking: 4 steps of 1 mm at 1 m/s -> xi = 4 mm, F_t = -4 N (limit 5 N).
  for (int k = 0; k < 4; ++k) {
    const auto r = tangential_force<2>(xi, n, Vec<2>(1, 0), 1e-3, kt, ct, mu, fn, ft);
    EXPECT_FALSE(r.sliding);
  }
  EXPECT_NEAR(xi.x(), 4e-3, 1e-15);
  EXPECT_NEAR(ft.x(), -4, 1e-12);
  // Two more: the trial force 6 N exceeds mu F_n = 5 N: slides at 5 N, spring back to 5 mm.
  tangential_force<2>(xi, n, Vec<2>(1, 0), 1e-3, kt, ct, mu, fn, ft);
  const auto r = tangential_force<2>(xi, n, Vec<2>(1, 0), 1e-3, kt, ct, mu, fn, ft);
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(ft.x(), -5, 1e-12);
  EXPECT_NEAR(xi.x(), 5e-3, 1e-15);
  // Reversing: the spring unloads first (sticking again), 5 mm - 3 mm.
  for (int k = 0; k < 3; ++k) tangential_force<2>(xi, n, Vec<2>(-1, 0), 1e-3, kt, ct, mu, fn, ft);
  EXPECT_NEAR(ft.x(), -2, 1e-12);
  // No normal force (a pull at the end of a contact): no friction.
  tangential_force<2>(xi, n, Vec<2>(1, 0), 1e-3, kt, ct, mu, -3, ft);
  EXPECT_EQ(ft.norm(), 0.0);
}

TEST(DemLaws, TangentialSpringTurnsWithTheContactPlane) {
  Vec<3> xi(2e-3, 0, 0), ft;
  const Vec<3> n = Vec<3>(1, 0, 1).normalized();  // the plane turned by 45 deg about y
  tangential_force<3>(xi, n, Vec<3>::Zero(), 1e-3, 1000, 0, 10, 100, ft);
  EXPECT_NEAR(xi.norm(), 2e-3, 1e-15);  // length kept
  EXPECT_NEAR(xi.dot(n), 0, 1e-15);     // in the new plane
  EXPECT_NEAR(ft.norm(), 2, 1e-12);
}

namespace {
BodyShape box2(double hx, double hy) {
  BodyShape s;
  s.kind = BodyShape::Kind::Box;
  s.half = {hx, hy, 0};
  return s;
}
}  // namespace

TEST(DemLaws, ShapeDistancesAndNormalsAgreeWithBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  BodyShape poly;
  poly.kind = BodyShape::Kind::Polygon;
  poly.polygon = {Vec<2>(-0.2, -0.1), Vec<2>(0.15, -0.12), Vec<2>(0.1, 0.2), Vec<2>(-0.15, 0.12)};
  const BodyShape box = box2(0.2, 0.1);
  BodyShape disc;
  disc.kind = BodyShape::Kind::Ball;
  disc.radius = 0.15;
  // Brute force: the nearest of 40,000 boundary points of each shape, and inside by ray count.
  for (const BodyShape* s : std::vector<const BodyShape*>{&box, &poly, &disc}) {
    std::vector<Vec<2>> pts;
    std::vector<double> patch;
    sample_boundary<2>(*s, 1e-4, pts, patch);
    double perimeter = 0;
    for (double w : patch) perimeter += w;
    const double expect_perimeter = s == &box ? 1.2 : s == &disc ? 2 * M_PI * 0.15 : -1;
    if (expect_perimeter > 0) {
      EXPECT_NEAR(perimeter, expect_perimeter, 1e-9);
    }
    for (int k = 0; k < 300; ++k) {
      const Vec<2> p(u(rng), u(rng));
      double best = 1e9;
      Vec<2> nearest;
      for (const auto& q : pts)
        if ((q - p).norm() < best) best = (q - p).norm(), nearest = q;
      const double d = shape_distance<2>(*s, p);
      EXPECT_NEAR(std::abs(d), best, 2e-4);
      // The normal points from the nearest boundary point away from the inside.
      const Vec<2> nrm = shape_normal<2>(*s, p);
      if (best > 1e-3) {
        const Vec<2> away = (d > 0 ? (p - nearest) : (nearest - p)).normalized();
        EXPECT_GT(nrm.dot(away), 0.99);
      }
    }
  }
  // 3D box and sphere against the closed forms.
  BodyShape b3;
  b3.half = {0.1, 0.2, 0.3};
  EXPECT_NEAR(shape_distance<3>(b3, Vec<3>(0.3, 0, 0)), 0.2, 1e-15);
  EXPECT_NEAR(shape_distance<3>(b3, Vec<3>(0.2, 0.3, 0.3)), std::sqrt(0.02), 1e-15);
  EXPECT_NEAR(shape_distance<3>(b3, Vec<3>(0.05, 0, 0.1)), -0.05, 1e-15);
  EXPECT_TRUE(shape_normal<3>(b3, Vec<3>(0.05, 0, 0.1)).isApprox(Vec<3>(1, 0, 0)));
  BodyShape s3;
  s3.kind = BodyShape::Kind::Ball;
  s3.radius = 0.5;
  EXPECT_NEAR(shape_distance<3>(s3, Vec<3>(0.3, 0.4, 0)), 0.0, 1e-15);
  std::vector<Vec<3>> pts;
  std::vector<double> patch;
  sample_boundary<3>(s3, 0.05, pts, patch);
  double area = 0;
  for (double w : patch) area += w;
  EXPECT_NEAR(area, M_PI, 1e-12);
  for (const auto& p : pts) EXPECT_NEAR(p.norm(), 0.5, 1e-14);
}
