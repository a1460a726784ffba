// The skin of a rock particle (src/soil/rock_skin.hpp): the soil's elastic Jaumann rate driven
// by the particle's velocity gradient, a pure law.
#include <gtest/gtest.h>

#include <cmath>

#include "soil/rock_skin.hpp"

using namespace talus;
using namespace talus::soil;

namespace {
const ElasticModuli kEl = elastic_moduli(15e6, 0.25);  // the T-Case 2 clay: K 10 MPa, G 6 MPa
}

// A skin that its body carries without deforming (L the body's spin) keeps its stress and
// turns with it: the rate is omega sigma - sigma omega, zero for an isotropic stress.
TEST(RockSkin, RigidSpinOnlyTurnsTheStress) {
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 1) = -0.2;
  L(1, 0) = 0.2;  // a counter-clockwise spin of 0.2 rad/s
  const Sym3 iso = Sym3::isotropic(-1e5);
  const Sym3 r_iso = skin_stress_rate(iso, L, kEl);
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(r_iso.c[c], 0.0, 1e-9);
  // sigma_xx = -2e5, sigma_yy = -1e5: with omega_xy = -0.2 the turn gives
  // (omega sigma - sigma omega)_xy = omega_xy (sigma_yy - sigma_xx), and no normal rates.
  const Sym3 s{{-2e5, -1e5, -1e5, 0, 0, 0}};
  const Sym3 r = skin_stress_rate(s, L, kEl);
  EXPECT_NEAR(r.c[3], -0.2 * (s.c[1] - s.c[0]), 1e-6);
  EXPECT_NEAR(r.c[0], 0.0, 1e-9);
  EXPECT_NEAR(r.c[1], 0.0, 1e-9);
}

// Soil sheared past the skin (L_xy = gamma_dot) loads it elastically, d sigma_xy / dt =
// G gamma_dot (the spin turns nothing of a pure shear stress's xy part), and never yields,
// however large the stress.
TEST(RockSkin, ShearLoadsItElasticallyWithoutYield) {
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 1) = 1e-3;
  const Sym3 r = skin_stress_rate(Sym3{}, L, kEl);
  EXPECT_NEAR(r.c[3], kEl.G * 1e-3, 1e-6);
  const Sym3 big{{0, 0, 0, 1e9, 0, 0}};  // far beyond any cone of the soil
  const Sym3 r_big = skin_stress_rate(big, L, kEl);
  EXPECT_NEAR(r_big.c[3], kEl.G * 1e-3, 1e-6);  // the shear keeps loading it
}

// Compression: d sigma / dt = K tr(eps_dot) I + 2 G dev(eps_dot).
TEST(RockSkin, CompressionByTheBulkAndShearModuli) {
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(1, 1) = -1e-3;
  const Sym3 r = skin_stress_rate(Sym3{}, L, kEl);
  EXPECT_NEAR(r.c[1], kEl.K * -1e-3 + 2 * kEl.G * (-1e-3 * 2.0 / 3.0), 1e-6);
  EXPECT_NEAR(r.c[0], kEl.K * -1e-3 + 2 * kEl.G * (1e-3 / 3.0), 1e-6);
}
