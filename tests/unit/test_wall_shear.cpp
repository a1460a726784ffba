// The shear traction term of the wall stress (soil/wall_shear.hpp): for a linear stress field in
// equilibrium, the Shepard average plus Adami's isotropic term plus the shear term must give the
// field's own traction at the wall particle.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "soil/wall_shear.hpp"

namespace {

using talus::Sym3;
using talus::Vec;
using talus::kSymIndex;
using talus::soil::admissible_shear_fraction;
using talus::soil::tangential_stress_divergence;
using talus::soil::wall_shear_term;

constexpr double kRho = 2000, kG = 9.81, kDp = 0.01, kH = 1.5 * kDp;

// Wendland-like weight of support 2h; any positive weight fits a linear field exactly.
double weight(double r) {
  const double q = r / (2 * kH);
  return q >= 1 ? 0 : std::pow(1 - q, 4) * (1 + 4 * q);
}

struct WallStress {
  Sym3 adami;    // Shepard average and the isotropic hydrostatic term
  Sym3 shear;    // the shear term
  bool fitted = false;
};

// The sums that soil_module.cpp's wall extrapolation forms over the soil neighbours of one
// wall particle, and what it makes of them.
template <int D>
struct Moments {
  double sw = 0;
  Sym3 ss;
  Vec<D> srr = Vec<D>::Zero(), sd = Vec<D>::Zero();
  Eigen::Matrix<double, D, D> sdd = Eigen::Matrix<double, D, D>::Zero();
  std::array<Vec<D>, 6> ssd = [] {
    std::array<Vec<D>, 6> a;
    a.fill(Vec<D>::Zero());
    return a;
  }();

  // A soil neighbour at the offset d = x_w - x_f with stress s.
  void add(const Vec<D>& d, const Sym3& s) {
    const double W = weight(d.norm());
    if (W <= 0) return;
    sw += W;
    for (int c = 0; c < 6; ++c) ss.c[c] += W * s.c[c];
    srr += kRho * W * d;
    sd += W * d;
    sdd += W * d * d.transpose();
    for (int c = 0; c < 6; ++c) ssd[c] += (W * s.c[c]) * d;
  }

  WallStress extrapolate(const Vec<D>& n, const Vec<D>& g) const {
    WallStress out;
    const double dpress = g.dot(srr) / sw;
    for (int c = 0; c < 6; ++c) out.adami.c[c] = ss.c[c] / sw - (c < 3 ? dpress : 0.0);
    const Vec<D> m = sd / sw;
    std::array<Vec<D>, 6> cross;
    for (int c = 0; c < 6; ++c) cross[c] = ssd[c] / sw - (ss.c[c] / sw) * m;
    Vec<D> div_t;
    out.fitted = tangential_stress_divergence<D>(n, sdd / sw - m * m.transpose(), cross, 0.04 * kH * kH, div_t);
    if (out.fitted) out.shear = wall_shear_term<D>(n, g, srr.dot(n) / sw, m.dot(n), div_t);
    return out;
  }
};

// The extrapolation for one wall particle at xw with normal n, over soil particles on a dp
// lattice where inside(x), with the stress field sigma(x).
WallStress extrapolate(const Vec<2>& xw, const Vec<2>& n, const Vec<2>& g,
                       const std::function<bool(const Vec<2>&)>& inside,
                       const std::function<Sym3(const Vec<2>&)>& sigma) {
  Moments<2> mom;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      const Vec<2> xf((i + 0.5) * kDp, (j + 0.5) * kDp);
      if (inside(xf)) mom.add(xw - xf, sigma(xf));
    }
  return mom.extrapolate(n, g);
}

// The floor of an infinite slope: gravity tilted by beta, sigma_xy = rho g sin(beta) d and
// sigma_yy = -rho g cos(beta) d at the depth d = top - y, the normal stresses equal. The
// wall's traction must be the field's at the wall particle, where Adami alone gives the first
// rows' shear stress.
TEST(WallShear, InfiniteSlopeFloorGetsTheLayersShearTraction) {
  const double beta = 25 * M_PI / 180, top = 0.2;
  const Vec<2> g(kG * std::sin(beta), -kG * std::cos(beta));
  auto sigma = [&](const Vec<2>& x) {
    const double d = top - x[1];
    Sym3 s;
    s.c[0] = s.c[1] = s.c[2] = -kRho * kG * std::cos(beta) * d;
    s.c[3] = kRho * kG * std::sin(beta) * d;
    return s;
  };
  for (double yw : {-0.5 * kDp, -1.5 * kDp}) {  // the wall layers within 2h of the soil
    const Vec<2> xw(0.0, yw);
    const WallStress ws = extrapolate(xw, Vec<2>(0, 1), g, [](const Vec<2>& x) { return x[1] > 0; }, sigma);
    ASSERT_TRUE(ws.fitted) << "yw = " << yw;
    const Sym3 exact = sigma(xw);
    const double scale = kRho * kG * top;
    EXPECT_NEAR(ws.adami.c[1], exact.c[1], 1e-12 * scale) << "sigma_yy, yw = " << yw;
    EXPECT_NEAR(ws.adami.c[3] + ws.shear.c[3], exact.c[3], 1e-12 * scale) << "sigma_xy, yw = " << yw;
    EXPECT_NEAR(ws.shear.c[1], 0.0, 1e-12 * scale);  // the normal traction stays Adami's
    // Adami alone falls short by rho g sin(beta) times the distance from the soil's centroid.
    EXPECT_GT(exact.c[3] - ws.adami.c[3], 0.4 * kRho * kG * std::sin(beta) * kDp);
  }
}

// A vertical wall beside soil at rest under vertical gravity, sigma_yy = -rho g d and
// sigma_xx = K0 sigma_yy: the weight goes into d sigma_yy / dy, the wall's shear traction is
// zero at every depth, and the correction must vanish (the two terms of tau cancel).
TEST(WallShear, VerticalWallBesideSoilAtRestGetsNoShear) {
  const Vec<2> g(0, -kG);
  const double top = 0.2, k0 = 0.6;
  auto sigma = [&](const Vec<2>& x) {
    const double d = top - x[1];
    Sym3 s;
    s.c[1] = -kRho * kG * d;
    s.c[0] = s.c[2] = k0 * s.c[1];
    return s;
  };
  const WallStress ws = extrapolate(Vec<2>(-0.5 * kDp, 0.1), Vec<2>(1, 0), g,
                                    [](const Vec<2>& x) { return x[0] > 0; }, sigma);
  ASSERT_TRUE(ws.fitted);
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(ws.shear.c[c], 0.0, 1e-10 * kRho * kG * top) << "component " << c;
}

TEST(WallShear, NoNormalNoTermAndNoSpreadNoFit) {
  const Sym3 none = wall_shear_term<2>(Vec<2>::Zero(), Vec<2>(3, -9), -50.0, -0.01, Vec<2>(1, 0));
  for (double c : none.c) EXPECT_EQ(c, 0.0);
  // One neighbour: no spread along the wall, no fit.
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  std::array<Vec<2>, 6> cross;
  cross.fill(Vec<2>::Zero());
  Vec<2> div(7, 7);
  EXPECT_FALSE(tangential_stress_divergence<2>(Vec<2>(0, 1), cov, cross, 1e-6, div));
  EXPECT_EQ(div, Vec<2>(7, 7));
  // A spread that would fit, but no wall normal.
  cov << 1, 0, 0, 1;
  EXPECT_FALSE(tangential_stress_divergence<2>(Vec<2>::Zero(), cov, cross, 1e-6, div));
  EXPECT_EQ(div, Vec<2>(7, 7));
}

// 3D: the same floor with gravity tilted in x and z; the shear traction in both directions.
TEST(WallShear, InfiniteSlopeFloor3D) {
  const Vec<3> g(2.0, -9.0, 1.5);
  const double top = 0.1;
  auto sigma = [&](const Vec<3>& x) {
    const double d = top - x[1];
    Sym3 s;
    s.c[0] = s.c[1] = s.c[2] = g[1] * kRho * d;
    s.c[kSymIndex[0][1]] = kRho * g[0] * d;
    s.c[kSymIndex[2][1]] = kRho * g[2] * d;
    return s;
  };
  const Vec<3> xw(0, -0.5 * kDp, 0), n(0, 1, 0);
  Moments<3> mom;
  for (int i = -6; i <= 6; ++i)
    for (int j = 0; j <= 6; ++j)
      for (int k = -6; k <= 6; ++k) {
        const Vec<3> xf((i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp);
        mom.add(xw - xf, sigma(xf));
      }
  const WallStress ws = mom.extrapolate(n, g);
  ASSERT_TRUE(ws.fitted);
  const Sym3 exact = sigma(xw);
  for (int a : {0, 2}) {
    const int c = kSymIndex[a][1];
    EXPECT_NEAR(mom.ss.c[c] / mom.sw + ws.shear.c[c], exact.c[c], 1e-12 * kRho * kG * top) << "component " << c;
  }
}

// The shear term scaled back to the cone: with phi = 30 deg, psi = 0 in plane strain under flow
// (alpha_phi = sin phi / 3, k_c = 0) and an isotropic sigma0 = -p I, a shear tau on the floor
// is admissible up to tau = p sin phi (sqrt J2 = tau, I1 = -3 p). The fraction must stop the
// term exactly there, keep a term that stays inside whole, and add nothing to a stress that is
// already on the cone or in tension without cohesion.
TEST(WallShear, ShearTermScaledBackToTheCone) {
  const talus::soil::DpConstants dp =
      talus::soil::dp_constants(0.0, talus::soil::deg_to_rad(30.0), 0.0, talus::soil::DpFit::PlaneStrainFlow);
  ASSERT_NEAR(dp.alpha_phi, 0.5 / 3.0, 1e-12);
  const double p = 1000.0;
  Sym3 sigma0;
  sigma0.c[0] = sigma0.c[1] = sigma0.c[2] = -p;
  auto shear = [](double tau) {
    Sym3 s;
    s.c[kSymIndex[0][1]] = tau;
    return s;
  };
  EXPECT_EQ(admissible_shear_fraction(sigma0, shear(0.4 * p), dp), 1.0);
  const double lambda = admissible_shear_fraction(sigma0, shear(p), dp);
  EXPECT_NEAR(lambda, 0.5, 1e-12);  // sin 30 deg = 0.5 of the unit ratio
  Sym3 on = sigma0;
  on.c[kSymIndex[0][1]] = lambda * p;
  EXPECT_NEAR(talus::soil::yield_f(on, dp), 0.0, 1e-9 * p);
  // On the cone already: nothing more. In tension with c = 0: nothing.
  EXPECT_EQ(admissible_shear_fraction(on, shear(0.1 * p), dp), 0.0);
  Sym3 tension;
  tension.c[0] = tension.c[1] = tension.c[2] = 10.0;
  EXPECT_EQ(admissible_shear_fraction(tension, shear(0.1 * p), dp), 0.0);
  // A term that first lowers J2 (opposite to the shear there) may run further than the cone's
  // radius from the isotropic state: from tau0 = 0.3 p, a term of -1.2 p stops at -0.5 p.
  Sym3 pre = sigma0;
  pre.c[kSymIndex[0][1]] = 0.3 * p;
  EXPECT_NEAR(admissible_shear_fraction(pre, shear(-1.2 * p), dp), 0.8 / 1.2, 1e-12);
}

}  // namespace
