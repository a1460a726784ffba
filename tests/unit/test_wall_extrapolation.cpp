// The Adami et al. 2012 wall sums and formulas (core/wall_extrapolation.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/kernel.hpp"
#include "core/particle_set.hpp"
#include "core/periodic.hpp"
#include "core/wall_extrapolation.hpp"

namespace {

using V2 = talus::Vec<2>;

// A fluid at rest in gravity: the Eq. 27 wall pressure below a hydrostatic column is the
// pressure of the column at the wall's depth, sum p W / sum W plus the weight between the
// particles and the wall.
TEST(WallExtrapolation, HydrostaticPressureAtTheWall) {
  const double rho = 1000.0, g = 9.81;
  const V2 grav(0.0, -g);
  // Particles at heights y_f above a wall particle at y = 0, each with p = rho g (H - y_f).
  const double H = 1.0;
  double sw = 0, sp = 0;
  talus::WallSums<2> sum;
  for (int k = 1; k <= 3; ++k)
    for (int i = -3; i <= 3; ++i) {
      const V2 xf(0.01 * i, 0.01 * k);
      const V2 dx = V2::Zero() - xf;
      const double W = std::exp(-dx.squaredNorm() / 1e-4);  // any positive weights
      const double pf = rho * g * (H - xf.y());
      sum.add_velocity(W, V2::Zero());
      sum.add_hydrostatic(W, rho, dx);
      sw += W;
      sp += pf * W;
    }
  EXPECT_DOUBLE_EQ(sum.w, sw);
  const double pw = talus::adami_wall_pressure<2>(sp, grav, sum.rho_r, sum.w);
  EXPECT_NEAR(pw, rho * g * H, 1e-9 * rho * g * H);
  // A wall accelerating upwards at g feels twice the weight term; in free fall, none.
  const double extra = talus::adami_wall_pressure<2>(0.0, grav - V2(0.0, g), sum.rho_r, sum.w);
  EXPECT_NEAR(extra, 2.0 * (pw - sp / sw), 1e-9 * rho * g * H);
  EXPECT_DOUBLE_EQ(talus::adami_wall_pressure<2>(0.0, grav - grav, sum.rho_r, sum.w), 0.0);
}

// No-slip: the mean of the continuum's and the wall's shown velocity is the wall's own.
// Free-slip: the tangential part passes unchanged, the normal part relative to the wall turns.
TEST(WallExtrapolation, NoSlipAndFreeSlipVelocities) {
  const V2 vw(0.2, -0.1), vavg(1.5, 0.7), n(0.0, 1.0);
  const V2 ns = talus::noslip_wall_velocity<2>(vw, vavg);
  EXPECT_LT((0.5 * (ns + vavg) - vw).norm(), 1e-15);
  const V2 fs = talus::freeslip_wall_velocity<2>(vw, vavg, n);
  EXPECT_DOUBLE_EQ(fs.x(), vavg.x());
  EXPECT_DOUBLE_EQ(fs.y() - vw.y(), -(vavg.y() - vw.y()));
}

// for_each_in_support visits exactly the particles within the kernel support, with the
// kernel's weight and the offset x_w - x_f.
TEST(WallExtrapolation, VisitsThePointsInTheSupport) {
  const double h = 0.015, dp = 0.01;
  const talus::WendlandC2<2> kernel(h);
  talus::ParticleSet<2> set("test");
  set.resize(13 * 13);
  for (int i = 0; i < 13; ++i)
    for (int j = 0; j < 13; ++j) set.pos()[13 * i + j] = V2(dp * (i - 6), dp * (j - 6));
  talus::CellGrid<2> grid;
  grid.setup(V2::Constant(-0.07), V2::Constant(0.07), kernel.support(), talus::kCellSplit);
  grid.sort(set);
  const std::vector<V2> x(set.pos().begin(), set.pos().end());
  const V2 xw(0.003, -0.002);
  std::size_t seen = 0;
  double sum_w = 0;
  talus::for_each_in_support<2>(grid, kernel, talus::NotPeriodic{}, xw, x.data(),
                                [&](std::uint32_t f, double W, const V2& dx) {
                                  ++seen;
                                  sum_w += W;
                                  EXPECT_LT((dx - (xw - x[f])).norm(), 1e-15);
                                  EXPECT_DOUBLE_EQ(W, kernel.W(dx.norm()));
                                });
  std::size_t expect = 0;
  double expect_w = 0;
  for (const V2& p : x)
    if ((xw - p).squaredNorm() < kernel.support() * kernel.support()) {
      ++expect;
      expect_w += kernel.W((xw - p).norm());
    }
  EXPECT_EQ(seen, expect);
  EXPECT_GT(seen, 0u);
  EXPECT_NEAR(sum_w, expect_w, 1e-12 * expect_w);
}

}  // namespace
