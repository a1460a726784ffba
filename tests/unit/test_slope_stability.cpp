// Bishop's simplified method and the critical-circle search (src/post/slope_stability), on
// profiles given directly: the ground profile from lattice columns, phi = 0 against the exact
// circular segment, the Bishop iteration against its equation, the infinite-slope limit
// tan(phi)/tan(beta) of a frictional slope, strength reduction, and the admissibility rules
// (rigid base, walls at the ends of the soil, m_alpha <= 0.2); and soil in layers (SoilColumns).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "core/errors.hpp"
#include "post/slope_stability.hpp"

using namespace talus;

namespace {

const double kPi = std::acos(-1.0);
double deg(double d) { return d * kPi / 180; }

SlopeProfile polyline(std::vector<double> x, std::vector<double> y, double y_base) {
  SlopeProfile p;
  p.x = std::move(x);
  p.y = std::move(y);
  p.y_base = y_base;
  return p;
}

// Griffiths & Lane Example 1 drawn exactly: crest y = 10 over x = 0...20, the 2:1 face down to
// the toe (40, 0), on a rigid base at toe level.
SlopeProfile gl_profile() { return polyline({0, 20, 40}, {10, 10, 0}, 0); }

// A plane slope y = -x tan(beta), far from its ends and its base.
SlopeProfile plane_slope(double beta) {
  return polyline({-60, 60}, {60 * std::tan(beta), -60 * std::tan(beta)}, -200);
}

// The circle whose chord on the plane slope is centred on the origin, at distance d from it.
SlipCircle circle_over_plane(double beta, double d, double r) {
  return {d * std::sin(beta), d * std::cos(beta), r};
}

}  // namespace

TEST(SlopeStability, ProfileFromLatticeColumns) {
  // A 2:1 slope on the lattice dp = 0.5: crest y = 2 over x = 0...2, face to the toe (6, 0).
  const double dp = 0.5;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = (i + 0.5) * dp, y = (j + 0.5) * dp;
      const double ys = x <= 2 ? 2 : 2 - (x - 2) / 2;
      if (y <= ys) pts.emplace_back(x, y);
    }
  double spread = -1;
  const SlopeProfile p = profile_from_particles(pts, dp, &spread);
  EXPECT_DOUBLE_EQ(p.y_base, 0);
  EXPECT_DOUBLE_EQ(spread, 0);
  // The ends at the soil's edges: the back wall at x = 0 keeps the crest height, the last
  // column (x = 5.25, one particle) thins out onto the base, so the surface ends on it.
  ASSERT_EQ(p.x.size(), 11u + 2u);  // 11 columns hold particles
  EXPECT_DOUBLE_EQ(p.x.front(), 0);
  EXPECT_DOUBLE_EQ(p.y.front(), 2);
  EXPECT_DOUBLE_EQ(p.x.back(), 5.5);
  EXPECT_DOUBLE_EQ(p.y.back(), 0);
  // Column tops: max y + dp/2, within dp/2 of the drawn surface.
  for (std::size_t k = 1; k + 1 < p.x.size(); ++k) {
    const double ys = p.x[k] <= 2 ? 2 : 2 - (p.x[k] - 2) / 2;
    EXPECT_LE(std::abs(p.y[k] - ys), 0.5 * dp + 1e-12) << p.x[k];
  }
  EXPECT_DOUBLE_EQ(p.ground(0.25), 2);
  EXPECT_DOUBLE_EQ(p.height(), 2);

  // Two soil bodies with a gap between them: no single ground surface.
  std::vector<Eigen::Vector2d> gap = {{0.25, 0.25}, {0.75, 0.25}, {1.75, 0.25}};
  EXPECT_THROW(profile_from_particles(gap, dp), InputError);
  EXPECT_THROW(profile_from_particles({}, dp), InputError);
}

TEST(SlopeStability, PhiZeroMatchesCircularSegment) {
  // phi = 0: m_alpha = cos(alpha) and F = c L R / (W e), exact for a circle: L = 2 R theta the
  // arc length, W = gamma R^2 (theta - sin theta cos theta) the weight of the circular segment
  // below the plane slope, e = g sin(beta) the lever arm of its centroid, which lies at
  // g = 2 R sin^3 theta / (3 (theta - sin theta cos theta)) from the centre, normal to the chord.
  const double beta = deg(30), c = 20e3, gamma = 19e3;
  const double d = 8, r = 10, th = std::acos(d / r);
  const double area = r * r * (th - std::sin(th) * std::cos(th));
  const double g = 2 * r * std::pow(std::sin(th), 3) / (3 * (th - std::sin(th) * std::cos(th)));
  const double exact = c * 2 * r * th * r / (gamma * area * g * std::sin(beta));
  const SlopeProfile p = plane_slope(beta);
  const SlipCircle s = circle_over_plane(beta, d, r);
  const BishopResult b = bishop_fos(p, s, c, 0, gamma, 2000);
  ASSERT_EQ(b.status, SlipStatus::Ok);
  EXPECT_NEAR(b.fos / exact, 1, 1e-6) << b.fos << " vs " << exact;
  EXPECT_NEAR(b.weight / (gamma * area), 1, 1e-6);
  EXPECT_EQ(b.dir, 1);  // the face looks towards +x
  // The chord ends on the slope, 2 R sin(theta) apart; the entry is the upslope end.
  EXPECT_NEAR(b.x2 - b.x1, 2 * r * std::sin(th) * std::cos(beta), 1e-9);
  EXPECT_LT(b.entry().x(), b.exit().x());
  // 100 slices (the default): mid-point rule, error O(1/n^2).
  EXPECT_NEAR(bishop_fos(p, s, c, 0, gamma, 100).fos / exact, 1, 1e-3);

  // The mirrored slope (face towards -x) gives the same factor, moving the other way.
  const SlopeProfile m = polyline({-60, 60}, {-60 * std::tan(beta), 60 * std::tan(beta)}, -200);
  const BishopResult bm = bishop_fos(m, {-s.xc, s.yc, r}, c, 0, gamma, 2000);
  ASSERT_EQ(bm.status, SlipStatus::Ok);
  EXPECT_NEAR(bm.fos, b.fos, 1e-9 * b.fos);
  EXPECT_EQ(bm.dir, -1);
  EXPECT_GT(bm.entry().x(), bm.exit().x());
}

TEST(SlopeStability, IterationSolvesBishopsEquation) {
  // One slice: the Bishop equation F = (c b + W t) / ((cos a + sin a t / F) W sin a) solves to
  // F = (c b + W t cos^2 a) / (W sin a cos a), which is also the ordinary method's value.
  // Three slices: the returned F satisfies F sum W sin a = sum (c b + W t) / m_a(F), with the
  // slices rebuilt here; the ordinary method's start is not a solution, so it has iterated.
  const SlopeProfile p = gl_profile();
  const SlipCircle s{36, 25, 24.8};
  const double c = 10e3, phi = deg(20), gamma = 20e3, t = std::tan(phi);
  for (int n : {1, 3}) {
    const BishopResult b = bishop_fos(p, s, c, phi, gamma, n);
    ASSERT_EQ(b.status, SlipStatus::Ok);
    const double bw = (b.x2 - b.x1) / n;
    double lhs = 0, rhs = 0, oms = 0;
    for (int i = 0; i < n; ++i) {
      const double xm = b.x1 + (i + 0.5) * bw;
      const double ya = s.yc - std::sqrt(s.r * s.r - (xm - s.xc) * (xm - s.xc));
      const double W = gamma * bw * (p.ground(xm) - ya);
      const double sa = (s.xc - xm) / s.r, ca = std::sqrt(1 - sa * sa);
      lhs += W * sa;
      rhs += (c * bw + W * t) / (ca + sa * t / b.fos);
      oms += c * bw / ca + W * ca * t;
      if (n == 1) {
        EXPECT_NEAR(b.fos, (c * bw + W * t * ca * ca) / (W * sa * ca), 1e-9);
      }
    }
    EXPECT_NEAR(b.fos, rhs / lhs, 1e-6) << n;
    if (n == 3) {
      EXPECT_GT(b.iterations, 1);
      EXPECT_GT(std::abs(oms / lhs - b.fos), 1e-3);
    }
  }
}

TEST(SlopeStability, FrictionalShallowCircleTendsToInfiniteSlope) {
  // c = 0: a shallow circle under a plane face has alpha close to beta on every slice, and
  // Bishop's F tends to the infinite-slope value tan(phi)/tan(beta).
  const double beta = std::atan(0.5), phi = deg(30), inf_slope = std::tan(phi) / std::tan(beta);
  const SlopeProfile p = plane_slope(beta);
  const double r = 200, half_chord = 1;
  const BishopResult b =
      bishop_fos(p, circle_over_plane(beta, std::sqrt(r * r - half_chord * half_chord), r), 0,
                 phi, 18e3, 100);
  ASSERT_EQ(b.status, SlipStatus::Ok);
  EXPECT_NEAR(b.fos / inf_slope, 1, 1e-4);
  // A deeper circle is safer: the curvature adds resisting slices at small alpha.
  const BishopResult deep = bishop_fos(p, circle_over_plane(beta, 6, 10), 0, phi, 18e3, 100);
  ASSERT_EQ(deep.status, SlipStatus::Ok);
  EXPECT_GT(deep.fos, 1.02 * inf_slope);
}

TEST(SlopeStability, FrictionalSlopeSearchFindsInfiniteSlopeLimit) {
  // The search on a cohesionless slope converges to shallow circles under the face:
  // F -> tan(phi)/tan(beta) = 1.1547 for phi = 30 deg on the 2:1 face; never below it, and
  // within 1 % of it.
  const double phi = deg(30), inf_slope = std::tan(phi) / 0.5;
  const FosSearchResult r = search_critical_circle(gl_profile(), 0, phi, 20e3);
  ASSERT_TRUE(r.found);
  std::printf("[ fos      ] c = 0: FoS %.5f, tan(phi)/tan(beta) %.5f, circle (%.2f, %.2f) r %.2f\n",
              r.best.fos, inf_slope, r.circle.xc, r.circle.yc, r.circle.r);
  EXPECT_GE(r.best.fos, inf_slope * (1 - 1e-6));
  EXPECT_LE(r.best.fos, inf_slope * 1.01) << r.best.fos << " vs " << inf_slope;
}

TEST(SlopeStability, StrengthReductionDividesFos) {
  // Bishop's equation is homogeneous in (c, tan(phi), F): dividing c and tan(phi) by F_r
  // divides F by F_r, on every circle (m_alpha is unchanged). For phi = 0 F is linear in c.
  const SlopeProfile p = gl_profile();
  const SlipCircle s{36, 25, 24.8};
  const double gamma = 20e3, fr = 1.7;
  ASSERT_EQ(bishop_check(p, s), SlipStatus::Ok);
  const double f0 = bishop_fos(p, s, 30e3, 0, gamma).fos;
  EXPECT_NEAR(bishop_fos(p, s, 30e3 / fr, 0, gamma).fos, f0 / fr, 1e-12 * f0);
  const double phi = deg(20);
  const double f1 = bishop_fos(p, s, 10e3, phi, gamma).fos;
  EXPECT_NEAR(bishop_fos(p, s, 10e3 / fr, std::atan(std::tan(phi) / fr), gamma).fos, f1 / fr, 2e-6);
  // And the searched minimum: the same critical circle, F / F_r to the search's tolerance.
  const FosSearchResult a = search_critical_circle(p, 30e3, 0, gamma);
  const FosSearchResult b = search_critical_circle(p, 30e3 / fr, 0, gamma);
  ASSERT_TRUE(a.found && b.found);
  EXPECT_NEAR(b.best.fos * fr / a.best.fos, 1, 1e-4);
}

TEST(SlopeStability, AdmissibleCirclesOnly) {
  const SlopeProfile p = gl_profile();
  // Tangent to the base: admissible; a little deeper: it enters the rigid base.
  EXPECT_EQ(bishop_check(p, {36, 25, 25}), SlipStatus::Ok);
  EXPECT_EQ(bishop_check(p, {36, 25, 25.01}), SlipStatus::BelowBase);
  // Centre beyond the toe: admissible up to the circle through the toe (40, 0).
  const double rt = std::hypot(2.0, 20.0);
  EXPECT_EQ(bishop_check(p, {42, 20, rt - 1e-6}), SlipStatus::Ok);
  EXPECT_EQ(bishop_check(p, {42, 20, rt + 0.01}), SlipStatus::BelowBase);
  // Through the back wall at x = 0 (below the crest): not admissible.
  EXPECT_EQ(bishop_check(p, {10, 15, 12}), SlipStatus::NoSlipMass);
  // Missing the ground, or meeting it with the upper half of the circle.
  EXPECT_EQ(bishop_check(p, {30, 30, 5}), SlipStatus::NoSlipMass);
  EXPECT_EQ(bishop_check(p, {30, 4, 3}), SlipStatus::NoSlipMass);
  // m_alpha <= 0.2: circles across a valley, leaving it up the far slope with their bases
  // steeply against the motion, in a soil of high friction. The rejected circles report it,
  // the admitted ones stay above the limit.
  const SlopeProfile valley = polyline({0, 20, 30, 50}, {20, 10, 10, 20}, -20);
  int small = 0, ok = 0;
  for (double yc = 15; yc <= 35; yc += 1)
    for (double xc = 10; xc <= 30; xc += 1)
      for (double r = 5; r <= 30; r += 1) {
        const BishopResult b = bishop_fos(valley, {xc, yc, r}, 1e3, deg(45), 20e3);
        if (b.status == SlipStatus::SmallMAlpha) {
          ++small;
          EXPECT_LE(b.min_malpha, 0.2);
        } else if (b.status == SlipStatus::Ok) {
          ++ok;
          EXPECT_GT(b.min_malpha, 0.2);
        }
      }
  EXPECT_GT(small, 0);
  EXPECT_GT(ok, 0);
}

namespace {

// Griffiths & Lane's profile in two materials: `lower` below y = y_if, `upper` above it, as
// lattice columns of spacing dp over x = 0...40.
SoilColumns two_layers(const SlopeProfile& p, const SoilStrength& lower, const SoilStrength& upper,
                       double y_if, double dp = 0.5) {
  SoilColumns sc;
  sc.dp = dp;
  sc.first = 0;
  sc.materials = {lower, upper};
  for (int k = 0; k * dp < p.x1(); ++k) {
    const double top = p.ground((k + 0.5) * dp);
    std::vector<SoilColumns::Run> runs;
    if (top > y_if) runs.push_back({y_if, 1});
    runs.push_back({-std::numeric_limits<double>::infinity(), 0});
    sc.columns.push_back(runs);
  }
  return sc;
}

}  // namespace

TEST(SlopeStability, LayersFromLatticeParticles) {
  // Two columns at dp = 0.5: the left one has 2 particles of material 1 over 2 of material 0;
  // the right one only material 0. The interface lies midway between the two particles.
  const double dp = 0.5;
  std::vector<Eigen::Vector2d> pts{{0.25, 0.25}, {0.25, 0.75}, {0.25, 1.25}, {0.25, 1.75}, {0.75, 0.25}};
  const std::vector<int> mat{0, 0, 1, 1, 0};
  const SoilColumns sc = columns_from_particles(pts, mat, {{1e3, 0.1, 10}, {2e3, 0.2, 30}}, dp);
  ASSERT_EQ(sc.columns.size(), 2u);
  ASSERT_EQ(sc.columns[0].size(), 2u);
  EXPECT_DOUBLE_EQ(sc.columns[0][0].y_bottom, 1.0);
  EXPECT_EQ(sc.columns[0][0].mat, 1);
  EXPECT_EQ(sc.columns[0][1].mat, 0);
  EXPECT_EQ(sc.columns[1].size(), 1u);
  // Weight from y = 0.5 to the ground at 2: 30 x 1 (material 1) + 10 x 0.5 (material 0).
  EXPECT_DOUBLE_EQ(sc.weight_between(0.3, 0.5, 2.0), 35.0);
  EXPECT_DOUBLE_EQ(sc.weight_between(0.3, 1.5, 2.0), 15.0);
  EXPECT_DOUBLE_EQ(sc.weight_between(0.7, 0.5, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(sc.at(0.3, 1.2).c, 2e3);
  EXPECT_DOUBLE_EQ(sc.at(0.3, 0.8).c, 1e3);
  EXPECT_DOUBLE_EQ(sc.at(0.7, 1.2).c, 1e3);
  // Beyond the soil's ends the outer column holds.
  EXPECT_DOUBLE_EQ(sc.at(-1.0, 1.2).c, 2e3);
  EXPECT_DOUBLE_EQ(sc.at(5.0, 1.2).c, 1e3);
}

TEST(SlopeStability, IdenticalLayersGiveTheHomogeneousFos) {
  // The same soil in two layers is the homogeneous soil: a slice's weight is split at the
  // interface and summed again, its base has the same strength.
  const SlopeProfile p = gl_profile();
  const SoilStrength soil{10e3, deg(20), 20e3};
  const SoilColumns sc = two_layers(p, soil, soil, 5.0);
  for (const SlipCircle& s : {SlipCircle{36, 25, 24.8}, SlipCircle{30, 20, 19}}) {
    const BishopResult h = bishop_fos(p, s, soil.c, soil.phi, soil.gamma);
    const BishopResult l = bishop_fos(p, s, sc);
    ASSERT_EQ(h.status, SlipStatus::Ok);
    ASSERT_EQ(l.status, SlipStatus::Ok);
    EXPECT_NEAR(l.fos, h.fos, 1e-12 * h.fos);
    EXPECT_NEAR(l.weight, h.weight, 1e-12 * h.weight);
  }
  const FosSearchResult rh = search_critical_circle(p, soil.c, soil.phi, soil.gamma);
  const FosSearchResult rl = search_critical_circle(p, sc);
  ASSERT_TRUE(rh.found && rl.found);
  EXPECT_NEAR(rl.best.fos, rh.best.fos, 1e-9 * rh.best.fos);
}

TEST(SlopeStability, LayeredIterationSolvesBishopsEquation) {
  // Two layers, interface y = 5: a firm crust (c 20 kPa, phi 25 deg, 19 kN/m^3) over clay
  // (10 kPa, 15 deg, 21 kN/m^3). Rebuilt here by hand for 3 and 40 slices: each slice weighs
  // gamma_crust times its height above y = 5 plus gamma_clay times its height below it, and
  // its base has the strength of the layer it lies in. The returned F solves
  // F sum W sin a = sum (c b + W tan phi) / (cos a + sin a tan phi / F).
  const SlopeProfile p = gl_profile();
  const SoilStrength clay{10e3, deg(15), 21e3}, crust{20e3, deg(25), 19e3};
  const double y_if = 5;
  const SoilColumns sc = two_layers(p, clay, crust, y_if, 0.01);
  const SlipCircle s{36, 25, 24.8};
  for (int n : {3, 40}) {
    const BishopResult b = bishop_fos(p, s, sc, n);
    ASSERT_EQ(b.status, SlipStatus::Ok);
    const double bw = (b.x2 - b.x1) / n;
    double lhs = 0, rhs = 0;
    int in_crust = 0;
    for (int i = 0; i < n; ++i) {
      const double xm = b.x1 + (i + 0.5) * bw;
      const double ya = s.yc - std::sqrt(s.r * s.r - (xm - s.xc) * (xm - s.xc));
      const double ys = p.ground(xm);
      const double W = bw * (crust.gamma * std::max(0.0, ys - std::max(y_if, ya)) +
                             clay.gamma * std::max(0.0, std::min(y_if, ys) - ya));
      const SoilStrength& base = ya >= y_if ? crust : clay;
      in_crust += ya >= y_if;
      const double t = std::tan(base.phi);
      const double sa = (s.xc - xm) / s.r, ca = std::sqrt(1 - sa * sa);
      lhs += W * sa;
      rhs += (base.c * bw + W * t) / (ca + sa * t / b.fos);
    }
    EXPECT_NEAR(b.fos, rhs / lhs, 1e-6 * b.fos) << n;
    if (n == 40) {
      EXPECT_GT(in_crust, 0);  // the arc crosses the interface
    }
  }
}

TEST(SlopeStability, LayeredFosLiesBetweenItsMaterials) {
  // Bishop's F rises with every slice's c and tan(phi) at equal weights, so a slope of a weak
  // and a strong layer lies between the slope all weak and the slope all strong.
  const SlopeProfile p = gl_profile();
  const SoilStrength weak{8e3, deg(15), 20e3}, strong{25e3, deg(25), 20e3};
  const double fw = search_critical_circle(p, weak.c, weak.phi, weak.gamma).best.fos;
  const double fs = search_critical_circle(p, strong.c, strong.phi, strong.gamma).best.fos;
  for (const auto& [lo, hi] : {std::pair{weak, strong}, std::pair{strong, weak}}) {
    const FosSearchResult r = search_critical_circle(p, two_layers(p, lo, hi, 5.0));
    ASSERT_TRUE(r.found);
    std::printf("[layered] weak %.4f < layered %.4f < strong %.4f\n", fw, r.best.fos, fs);
    EXPECT_GT(r.best.fos, fw * (1 + 1e-3));
    EXPECT_LT(r.best.fos, fs * (1 - 1e-3));
  }
}
