// A domain periodic along x: the wrapped cell grid finds exactly the pairs of a brute-force
// minimum-image search, with particles on the seam, at the shortest period the grid accepts and
// in 2D and 3D; no candidate is visited twice; the pair loop sees each pair once; and a grid
// with a skin stays exact when particles drift and wrap across the seam after the sort.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "core/cell_grid.hpp"
#include "core/pair_loop.hpp"
#include "core/periodic.hpp"

using namespace talus;

namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

// n random particles in [0, Lx) x [0, H)^(D-1), and `seam` more on the seam itself: at x = 0,
// just below x = Lx and within 1e-12 of either side.
template <int D>
void fill(ParticleSet<D>& s, std::size_t n, double Lx, double H, unsigned seed, std::size_t seam) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, Lx), uh(0.0, H);
  s.resize(n + seam);
  for (std::size_t i = 0; i < n + seam; ++i) {
    s.pos()[i][0] = ux(rng);
    for (int d = 1; d < D; ++d) s.pos()[i][d] = uh(rng);
    if (i >= n) {
      const double at[4] = {0.0, Lx * (1 - 1e-15), 1e-12, Lx - 1e-12};
      s.pos()[i][0] = at[i % 4];
    }
    s.id()[i] = static_cast<std::uint32_t>(i);
  }
}

template <int D>
PairSet brute(const ParticleSet<D>& s, const Periodic& per, double r) {
  PairSet out;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = 0; j < s.size(); ++j)
      if (j != i && per.delta(s.pos()[i], s.pos()[j]).norm() < r) out.insert({s.id()[i], s.id()[j]});
  return out;
}

// The grid's pairs within r, and the largest number of times one candidate appeared for one
// query (1: never twice).
template <int D>
PairSet grid_pairs(const ParticleSet<D>& s, const CellGrid<D>& g, double r, int& max_repeat) {
  PairSet out;
  max_repeat = 0;
  const Periodic& per = g.periodic();
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::map<std::uint32_t, int> seen;
    g.for_each_range(s.pos()[i], [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t j = b; j < e; ++j) {
        max_repeat = std::max(max_repeat, ++seen[j]);
        if (j != i && per.delta(s.pos()[i], s.pos()[j]).norm() < r) out.insert({s.id()[i], s.id()[j]});
      }
    });
  }
  return out;
}

template <int D>
void check(double Lx, double r, int split, std::size_t n, unsigned seed) {
  ParticleSet<D> s("test");
  const double H = 0.6;
  fill<D>(s, n, Lx, H, seed, 40);
  const Periodic per = Periodic::along_x(0.0, Lx);
  const PairSet expected = brute<D>(s, per, r);
  // Pairs across the seam exist, so the test exercises the wrap.
  std::size_t across = 0;
  for (const auto& [a, b] : expected)
    if (std::abs(s.pos()[a][0] - s.pos()[b][0]) > 0.5 * Lx) ++across;
  ASSERT_GT(across, 10u);
  Vec<D> hi = Vec<D>::Constant(H);
  hi[0] = Lx;
  CellGrid<D> g;
  g.setup(Vec<D>::Zero(), hi, r, split, per);
  g.sort(s);
  int repeat = 0;
  EXPECT_EQ(grid_pairs<D>(s, g, r, repeat), expected) << "Lx " << Lx << " split " << split;
  EXPECT_EQ(repeat, 1) << "a candidate visited twice, Lx " << Lx << " split " << split;
}

}  // namespace

TEST(Periodic, ImageDeltaAndWrap) {
  const Periodic p = Periodic::along_x(-0.1, 0.3);  // L = 0.4
  EXPECT_DOUBLE_EQ(p.image(0.15), 0.15);
  EXPECT_DOUBLE_EQ(p.image(0.25), 0.25 - 0.4);
  EXPECT_DOUBLE_EQ(p.image(-0.39), -0.39 + 0.4);
  const Vec<2> d = p.delta(Vec<2>(0.29, 1.0), Vec<2>(-0.09, 0.5));
  EXPECT_NEAR(d[0], -0.02, 1e-15);
  EXPECT_DOUBLE_EQ(d[1], 0.5);
  Vec<2> x(0.31, 2.0);
  EXPECT_DOUBLE_EQ(p.wrap(x), -0.4);
  EXPECT_NEAR(x[0], -0.09, 1e-15);
  x[0] = -0.1;  // the seam itself is inside
  EXPECT_EQ(p.wrap(x), 0.0);
  const Periodic off;
  EXPECT_DOUBLE_EQ(off.image(0.39), 0.39);
}

TEST(PeriodicGrid, SamePairsAsMinimumImage2D) {
  const double r = 0.11;
  check<2>(1.0, r, 2, 1500, 1);
  check<2>(1.0, r, 1, 1500, 2);
  // The shortest periods the grid accepts (2 split + 1 cells along x), and one cell more.
  check<2>(2.5 * r, r, 2, 400, 3);
  check<2>(3.0 * r, r, 1, 400, 4);
  check<2>(2.5 * r * 1.0001, r, 2, 400, 5);
  check<2>(3.0 * r * 1.3, r, 2, 400, 6);
}

TEST(PeriodicGrid, SamePairsAsMinimumImage3D) {
  const double r = 0.15;
  check<3>(1.0, r, 2, 3000, 7);
  check<3>(2.5 * r, r, 2, 800, 8);
  check<3>(3.0 * r, r, 1, 800, 9);
}

TEST(PeriodicGrid, RefusesAPeriodShorterThanTheStencil) {
  CellGrid<2> g;
  const double r = 0.1;
  EXPECT_THROW(g.setup(Vec<2>::Zero(), Vec<2>(0.249, 1.0), r, 2, Periodic::along_x(0, 0.249)), RunError);
  EXPECT_THROW(g.setup(Vec<2>::Zero(), Vec<2>(0.299, 1.0), r, 1, Periodic::along_x(0, 0.299)), RunError);
  EXPECT_NO_THROW(g.setup(Vec<2>::Zero(), Vec<2>(0.25, 1.0), r, 2, Periodic::along_x(0, 0.25)));
  // Without periodicity a short domain is fine.
  EXPECT_NO_THROW(g.setup(Vec<2>::Zero(), Vec<2>(0.1, 1.0), r, 2));
}

// for_each_half_pair: every unordered pair within r exactly once, with its minimum-image r^2.
TEST(PeriodicGrid, HalfPairLoopSeesEachPairOnce) {
  ParticleSet<2> s("test");
  const double Lx = 0.3, r = 0.11;
  fill<2>(s, 600, Lx, 0.5, 11, 40);
  const Periodic per = Periodic::along_x(0.0, Lx);
  CellGrid<2> g;
  g.setup(Vec<2>::Zero(), Vec<2>(Lx, 0.5), r, 2, per);
  g.sort(s);
  PairSet expected;
  for (const auto& [a, b] : brute<2>(s, per, r)) expected.insert({std::min(a, b), std::max(a, b)});
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  bool r2_ok = true;
  for_each_half_pair<2>(
      g, s.pos().data(), s.size(), r * r, 1, [](int) {},
      [&](int, std::size_t i, const std::uint32_t* nb, const double* nb_r2, std::uint32_t cnt) {
        for (std::uint32_t k = 0; k < cnt; ++k) {
          const std::uint32_t a = s.id()[i], b = s.id()[nb[k]];
          ++count[{std::min(a, b), std::max(a, b)}];
          r2_ok = r2_ok && std::abs(nb_r2[k] - per.delta(s.pos()[i], s.pos()[nb[k]]).squaredNorm()) < 1e-15;
        }
      });
  PairSet got;
  int most = 0;
  for (const auto& [p, c] : count) {
    got.insert(p);
    most = std::max(most, c);
  }
  EXPECT_EQ(got, expected);
  EXPECT_EQ(most, 1);
  EXPECT_TRUE(r2_ok);
}

// A grid for r + skin, sorted, then every particle moved by up to the skin and wrapped across
// the seam (the solver wraps after each step but re-sorts only when the skin is used up): the
// stale cells still hold every pair within r.
TEST(PeriodicGrid, SkinCoversParticlesThatWrappedAfterTheSort) {
  ParticleSet<2> s("test");
  const double Lx = 0.5, r = 0.1, skin = 0.02;
  fill<2>(s, 1200, Lx, 0.6, 13, 40);
  const Periodic per = Periodic::along_x(0.0, Lx);
  CellGrid<2> g;
  g.setup(Vec<2>::Zero(), Vec<2>(Lx, 0.6), r + skin, 2, per);
  g.sort(s);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> ang(0, 6.283185307179586);
  int wrapped = 0;
  for (auto& x : s.pos()) {
    const double a = ang(rng);
    x += 0.999 * skin * Vec<2>(std::cos(a), std::sin(a));
    x[1] = std::clamp(x[1], 0.0, 0.6);
    wrapped += per.wrap(x) != 0;
  }
  ASSERT_GT(wrapped, 5);
  int repeat = 0;
  EXPECT_EQ(grid_pairs<2>(s, g, r, repeat), brute<2>(s, per, r));
}
