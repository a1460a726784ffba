// The SPH terms that fluid and soil share (core/sph_terms.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/sph_terms.hpp"

namespace {

// Monaghan's viscosity: zero for separating pairs, the formula for approaching ones, the same
// expression in float.
TEST(SphTerms, MonaghanViscosity) {
  const double h = 0.015, eta2 = 0.01 * h * h, r2 = 1e-4;
  const double vdx = -2e-3;  // approaching
  const double mu = talus::monaghan_mu(h, vdx, r2, eta2);
  EXPECT_DOUBLE_EQ(mu, h * vdx / (r2 + eta2));
  EXPECT_LT(mu, 0.0);
  const double alpha = 0.1, beta = 0.2, c = 30.0, ri = 1000.0, rj = 1010.0;
  const double pi = talus::monaghan_pi(vdx, mu, -alpha * c, beta, ri, rj);
  EXPECT_DOUBLE_EQ(pi, (-alpha * c * mu + beta * mu * mu) * 2.0 / (ri + rj));
  EXPECT_GT(pi, 0.0);  // a repulsive pressure-like term
  EXPECT_EQ(talus::monaghan_pi(+2e-3, -mu, -alpha * c, beta, ri, rj), 0.0);
  EXPECT_EQ(talus::monaghan_pi(0.0, 0.0, -alpha * c, beta, ri, rj), 0.0);
  const float pif = talus::monaghan_pi(float(vdx), float(mu), float(-alpha * c), float(beta), float(ri), float(rj));
  EXPECT_NEAR(pif, pi, 1e-6 * pi);
}

// The per-particle step bound: the smaller of the force and the viscous-acoustic criterion.
TEST(SphTerms, ParticleTimeStep) {
  const double h = 0.015, c = 30.0;
  EXPECT_DOUBLE_EQ(talus::particle_dt(h, 0.0, c, 0.0), h / c);                  // no force
  EXPECT_DOUBLE_EQ(talus::particle_dt(h, 1e6, c, 0.0), std::sqrt(h / 1e6));     // force-bound
  EXPECT_DOUBLE_EQ(talus::particle_dt(h, 9.81, c, 5.0), h / (c + h * 5.0));     // acoustic
  EXPECT_LT(talus::particle_dt(h, 9.81, c, 5.0), talus::particle_dt(h, 9.81, c, 0.0));
}

}  // namespace
