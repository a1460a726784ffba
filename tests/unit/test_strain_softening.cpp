// The strain-softening law (soil/strain_softening.hpp): c and phi fall linearly from peak to
// residual between eps_start and eps_end of accumulated plastic strain.
#include <gtest/gtest.h>

#include "soil/strain_softening.hpp"

namespace {

using talus::soil::SofteningLaw;

SofteningLaw law() {
  SofteningLaw l;
  l.c_peak = 20e3;
  l.c_res = 5e3;
  l.phi_peak = 0.6;
  l.phi_res = 0.4;
  l.eps_start = 0.01;
  l.eps_end = 0.11;
  return l;
}

TEST(StrainSoftening, PeakBeforeResidualAfterLinearBetween) {
  const SofteningLaw l = law();
  EXPECT_EQ(talus::soil::softening_fraction(l, 0.0), 0.0);
  EXPECT_EQ(talus::soil::softening_fraction(l, 0.01), 0.0);
  EXPECT_NEAR(talus::soil::softening_fraction(l, 0.035), 0.25, 1e-15);
  EXPECT_NEAR(talus::soil::softening_fraction(l, 0.06), 0.5, 1e-15);
  EXPECT_EQ(talus::soil::softening_fraction(l, 0.11), 1.0);
  EXPECT_EQ(talus::soil::softening_fraction(l, 5.0), 1.0);
  EXPECT_EQ(talus::soil::softened_cohesion(l, 0.0), 20e3);
  EXPECT_NEAR(talus::soil::softened_cohesion(l, 0.06), 12.5e3, 1e-9);
  EXPECT_EQ(talus::soil::softened_cohesion(l, 1.0), 5e3);
  EXPECT_NEAR(talus::soil::softened_friction(l, 0.035), 0.55, 1e-15);
  EXPECT_EQ(talus::soil::softened_friction(l, 1.0), 0.4);
  // Monotone: never stronger with more plastic strain.
  double c_prev = 1e300;
  for (double e = 0; e < 0.2; e += 0.001) {
    const double c = talus::soil::softened_cohesion(l, e);
    EXPECT_LE(c, c_prev);
    c_prev = c;
  }
}

}  // namespace
