// Neighbour search: the cell grid finds exactly the brute-force pairs, before and after the set
// is reordered, keeps every column aligned through the reordering, and, sorted by kind, visits
// each kind alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "core/cell_grid.hpp"

using namespace talus;

namespace {

template <int D>
void fill_random(ParticleSet<D>& s, std::size_t n, double L, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, L);
  s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) s.pos()[i][d] = u(rng);
    s.id()[i] = static_cast<std::uint32_t>(i);
    s.rho()[i] = 1000.0 + i;  // a column to check alignment
  }
}

template <int D>
std::set<std::pair<std::uint32_t, std::uint32_t>> grid_pairs(const ParticleSet<D>& s,
                                                             const CellGrid<D>& g, double r) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    g.for_each_range(s.pos()[i], [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t j = b; j < e; ++j)
        if (j != i && (s.pos()[i] - s.pos()[j]).norm() < r) out.insert({s.id()[i], s.id()[j]});
    });
  return out;
}

template <int D>
std::set<std::pair<std::uint32_t, std::uint32_t>> brute_pairs(const ParticleSet<D>& s, double r) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = 0; j < s.size(); ++j)
      if (j != i && (s.pos()[i] - s.pos()[j]).norm() < r) out.insert({s.id()[i], s.id()[j]});
  return out;
}

template <int D>
void check_same_pairs(int split) {
  ParticleSet<D> s("test");
  const double L = 1.0, r = 0.11;
  fill_random<D>(s, D == 2 ? 2000 : 3000, L, 42);
  const auto expected = brute_pairs<D>(s, r);
  ASSERT_GT(expected.size(), 1000u);
  CellGrid<D> g;
  g.setup(Vec<D>::Zero(), Vec<D>::Constant(L), r, split);
  g.sort(s);
  EXPECT_EQ(grid_pairs<D>(s, g, r), expected);
  // Columns stay aligned: rho was set from the original index, which is the id.
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s.rho()[i], 1000.0 + s.id()[i]);
}

}  // namespace

TEST(CellGrid, SamePairsAsBruteForce2D) {
  check_same_pairs<2>(1);
  check_same_pairs<2>(2);
}

TEST(CellGrid, SamePairsAsBruteForce3D) {
  check_same_pairs<3>(1);
  check_same_pairs<3>(2);
}

TEST(CellGrid, SortIsByCellAndStable) {
  ParticleSet<2> s("test");
  fill_random<2>(s, 500, 1.0, 7);
  CellGrid<2> g;
  g.setup(Vec<2>::Zero(), Vec<2>::Constant(1.0), 0.1, 2);
  g.sort(s);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const auto c0 = g.cell_of(s.pos()[i - 1]), c1 = g.cell_of(s.pos()[i]);
    ASSERT_LE(c0, c1);
    if (c0 == c1) {
      EXPECT_LT(s.id()[i - 1], s.id()[i]);  // stable: original order kept
    }
  }
}

// With a grid built for radius r + skin, queries from the current positions still find every
// pair within r while no particle has moved more than the skin since the sort: the basis of
// the solver's re-sort criterion (fluid/wcsph_module.cpp).
TEST(CellGrid, SkinCoversDisplacedParticles) {
  ParticleSet<2> s("test");
  const double r = 0.1, skin = 0.02;
  fill_random<2>(s, 2000, 1.0, 3);
  CellGrid<2> g;
  g.setup(Vec<2>::Zero(), Vec<2>::Constant(1.0), r + skin, 2);
  g.sort(s);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(0, 6.283185307179586);
  for (auto& x : s.pos()) {
    const double a = ang(rng);
    x += 0.999 * skin * Vec<2>(std::cos(a), std::sin(a));
    x = x.cwiseMax(0.0).cwiseMin(1.0);
  }
  EXPECT_EQ(grid_pairs<2>(s, g, r), brute_pairs<2>(s, r));
}

namespace {

// Sorted by cell and kind: each kind's pairs through for_each_cell_range are exactly the brute
// force pairs with a partner of that kind; for_each_range still finds all pairs; within a cell
// kind 0 precedes kind 1 and each kind keeps its order; and the kind ranges visit their
// particles in the order for_each_range visits them (so a loop split by kind sums in that
// order when only one kind is present).
template <int D>
void check_kind_split(int split, double kind1_fraction, const Periodic& per = Periodic{}) {
  ParticleSet<D> s("test");
  const double L = 1.0, r = 0.11;
  fill_random<D>(s, D == 2 ? 2000 : 3000, L, 11);
  std::mt19937 rng(13);
  std::bernoulli_distribution is1(kind1_fraction);
  std::vector<std::uint8_t> kind(s.size());
  std::vector<std::uint8_t> kind_of_id(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) kind_of_id[i] = kind[i] = is1(rng) ? 1 : 0;
  CellGrid<D> g;
  g.setup(Vec<D>::Zero(), Vec<D>::Constant(L), r, split, per);
  g.sort(s, kind);
  ASSERT_TRUE(g.sorted_by_kind());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s.rho()[i], 1000.0 + s.id()[i]);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const auto c0 = g.cell_of(s.pos()[i - 1]), c1 = g.cell_of(s.pos()[i]);
    ASSERT_LE(c0, c1);
    if (c0 == c1) {
      const int k0 = kind_of_id[s.id()[i - 1]], k1 = kind_of_id[s.id()[i]];
      ASSERT_LE(k0, k1);
      if (k0 == k1) {
        EXPECT_LT(s.id()[i - 1], s.id()[i]);
      }
    }
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected[2], found[2], all;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = 0; j < s.size(); ++j)
      if (j != i && per.delta(s.pos()[i], s.pos()[j]).norm() < r)
        expected[kind_of_id[s.id()[j]]].insert({s.id()[i], s.id()[j]});
  ASSERT_GT(expected[0].size(), 100u);
  if (kind1_fraction > 0) {
    ASSERT_GT(expected[1].size(), 100u);
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::vector<std::uint32_t> order_all, order_kind[2];
    g.for_each_range(s.pos()[i], [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t j = b; j < e; ++j) {
        order_all.push_back(j);
        if (j != i && per.delta(s.pos()[i], s.pos()[j]).norm() < r) all.insert({s.id()[i], s.id()[j]});
      }
    });
    for (int k = 0; k < 2; ++k)
      g.for_each_cell_range(s.pos()[i], k, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) {
          EXPECT_EQ(kind_of_id[s.id()[j]], k);
          order_kind[k].push_back(j);
          if (j != i && per.delta(s.pos()[i], s.pos()[j]).norm() < r) found[k].insert({s.id()[i], s.id()[j]});
        }
      });
    // Each kind's visiting order is for_each_range's order with the other kind taken out.
    for (int k = 0; k < 2; ++k) {
      std::vector<std::uint32_t> sub;
      for (std::uint32_t j : order_all)
        if (kind_of_id[s.id()[j]] == k) sub.push_back(j);
      ASSERT_EQ(order_kind[k], sub);
    }
  }
  EXPECT_EQ(found[0], expected[0]);
  EXPECT_EQ(found[1], expected[1]);
  std::set<std::pair<std::uint32_t, std::uint32_t>> both = expected[0];
  both.insert(expected[1].begin(), expected[1].end());
  EXPECT_EQ(all, both);
}

}  // namespace

TEST(CellGrid, KindSplitFindsEachPairTypeAlone) {
  check_kind_split<2>(1, 0.3);
  check_kind_split<2>(2, 0.3);
  check_kind_split<3>(2, 0.3);
  // Sparse kind 1 (most rows hold none), all kind 0, and a domain periodic along x.
  check_kind_split<2>(2, 0.01);
  check_kind_split<2>(2, 0.0);
  check_kind_split<2>(2, 0.3, Periodic::along_x(0.0, 1.0));
}
