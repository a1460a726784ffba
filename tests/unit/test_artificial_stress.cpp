// The artificial stress R (src/core/artificial_stress.hpp) against its definition: in the
// principal axes of the in-plane stress, R = -eps / rho^2 times each principal stress in
// tension and 0 for one in compression, rotated back (the reference below uses Eigen's
// eigen-decomposition). Tolerance: 1e-12 of eps |sigma| / rho^2, round-off of the closed form.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "core/artificial_stress.hpp"

using namespace talus;

namespace {

Eigen::Matrix2d reference(double sxx, double syy, double sxy, double rho, double eps) {
  Eigen::Matrix2d m;
  m << sxx, sxy, sxy, syy;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m);
  Eigen::Vector2d r = es.eigenvalues();
  for (int a = 0; a < 2; ++a) r[a] = r[a] > 0 ? -eps / (rho * rho) * r[a] : 0.0;
  return es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

TEST(ArtificialStress, PlaneStrainMatchesEigenDecomposition) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1e5, 1e5);
  const double rho = 1800, eps = 0.5;
  double worst = 0;
  int tension = 0;
  for (int k = 0; k < 100000; ++k) {
    Sym3 s;
    s.c[0] = u(rng);
    s.c[1] = u(rng);
    s.c[2] = u(rng);  // sigma_zz: no part in the in-plane R
    s.c[3] = k % 10 == 0 ? 0.0 : u(rng);
    if (k % 97 == 0) s.c[1] = s.c[0];  // isotropic in the plane when s_xy is 0 too
    const Sym3 R = artificial_stress<2>(s, rho, eps);
    const Eigen::Matrix2d ref = reference(s.c[0], s.c[1], s.c[3], rho, eps);
    const double scale = eps * 1e5 / (rho * rho);
    worst = std::max({worst, std::abs(R.c[0] - ref(0, 0)) / scale,
                      std::abs(R.c[1] - ref(1, 1)) / scale, std::abs(R.c[3] - ref(0, 1)) / scale});
    EXPECT_EQ(R.c[2], 0.0);
    tension += R.c[0] != 0 || R.c[1] != 0;
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(tension, 50000);  // both branches are exercised
}

TEST(ArtificialStress, CompressionAndZeroEpsGiveNone) {
  Sym3 s;
  s.c[0] = -3e4;
  s.c[1] = -1e4;
  s.c[3] = 1e4;  // principal stresses -2e4 -+ 1.41e4: both in compression
  const Sym3 R = artificial_stress<2>(s, 1800, 0.5);
  for (double c : R.c) EXPECT_EQ(c, 0.0);
  s.c[0] = 3e4;
  const Sym3 R0 = artificial_stress<2>(s, 1800, 0.0);
  for (double c : R0.c) EXPECT_EQ(c, 0.0);
}
