// The tabulated artificial-stress factor (src/core/artificial_stress_factor.hpp) against
// std::pow((W(r) / W(dp))^n) over the whole support, for both kernels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/kernel.hpp"
#include "core/artificial_stress_factor.hpp"

using namespace talus;

namespace {

template <class K>
double worst_error(const K& k, double dp, double n) {
  const ArtificialStressFactor f(k, dp, n);
  const double wdp = k.W(dp), f0 = std::pow(k.W(0) / wdp, n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, k.support());
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double r = i < 2 ? (i == 0 ? 0.0 : k.support()) : u(rng);
    const double exact = std::pow(k.W(r) / wdp, n);
    worst = std::max(worst, std::abs(f(r) - exact) / f0);
  }
  return worst;
}

}  // namespace

// Tolerance 1e-9 of f(0): the Hermite error bound step^4 max|f''''| / 384 at 1024 intervals is
// about 1e-9 for the Wendland kernel at n = 2.17.
TEST(ArtificialStressFactor, MatchesPowOverTheSupport) {
  const double dp = 0.1;
  {
    const WendlandC2<2> k(1.5 * dp);
    const double n = k.W(0) / k.W(dp);
    const double e = worst_error(k, dp, n);
    std::printf("[art stress table] Wendland C2 2D, h 1.5 dp, n %.4f: largest error %.2e of f(0)\n", n, e);
    EXPECT_LT(e, 1e-9);
  }
  {
    const CubicSpline<2> k(1.2 * dp);
    const double n = k.W(0) / k.W(dp);
    const double e = worst_error(k, dp, n);
    std::printf("[art stress table] cubic spline 2D, h 1.2 dp, n %.4f: largest error %.2e of f(0)\n", n, e);
    EXPECT_LT(e, 1e-9);
  }
  {
    const WendlandC2<3> k(2.0 * dp);
    const double e = worst_error(k, dp, 4.0);
    std::printf("[art stress table] Wendland C2 3D, h 2 dp, n 4: largest error %.2e of f(0)\n", e);
    EXPECT_LT(e, 1e-9);
  }
}
