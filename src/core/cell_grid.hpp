// Cell-linked list. The particle set is reordered by cell (stable counting sort, so the order is
// deterministic), so that each cell, and each row of neighbouring cells along x, is one
// contiguous index range: a pair loop walks one range per row with no indirection (the layout
// DualSPHysics uses on the CPU). With `split` = 2 the cells are half the search radius wide and
// the stencil 5 cells across: 56 candidate lattice sites per particle in 2D instead of 81 for
// cells as wide as the radius (bench/ measured the gain).
// A domain periodic along x (core/periodic.hpp) gets a whole number of cells along x, each at
// least radius / split wide, and its rows wrap: a row's candidate range near the seam is split
// in two. With at least 2 split + 1 cells along x the stencil's cells are distinct, so no
// candidate is visited twice; setup refuses shorter periods.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/particle_set.hpp"
#include "core/periodic.hpp"

namespace talus {

// Cells per search radius used by the solver's grids.
inline constexpr int kCellSplit = 2;

template <int D>
class CellGrid {
 public:
  // Covers the box [lo, hi] with cells of edge radius / split; for_each_range then visits every
  // particle within `radius` of a point.
  void setup(const Vec<D>& lo, const Vec<D>& hi, double radius, int split = 1,
             const Periodic& periodic = Periodic{}) {
    if (!(radius > 0) || split < 1) throw RunError("cell grid: bad search radius");
    span_ = split;
    const double cell = radius / split;
    lo_ = lo;
    cell_ = cell;
    periodic_ = periodic;
    std::size_t total = 1;
    for (int d = 0; d < D; ++d) {
      const double ext = hi[d] - lo[d];
      inv_cell_[d] = 1.0 / cell;
      n_[d] = std::max(1, static_cast<int>(std::ceil(ext * inv_cell_[d])));
      if (d == 0 && periodic.on) {
        // Whole cells along the period, none narrower than radius / split.
        n_[0] = static_cast<int>(std::floor(ext / cell * (1 + 1e-12)));
        if (n_[0] < 2 * split + 1)
          throw RunError("cell grid: the period along x, " + std::to_string(ext) +
                         " m, is shorter than the minimum " + std::to_string((2.0 + 1.0 / split) * radius) +
                         " m (twice the search radius " + std::to_string(radius) + " m plus one cell)");
        inv_cell_[0] = n_[0] / ext;
      }
      total *= static_cast<std::size_t>(n_[d]);
    }
    if (total > (std::size_t{1} << 31)) throw RunError("cell grid: too many cells for the domain");
    start_.assign(total + 1, 0);
  }

  int cells_along(int d) const { return n_[d]; }
  std::size_t num_cells() const { return start_.size() - 1; }
  double cell_size() const { return cell_; }
  const Periodic& periodic() const { return periodic_; }

  // Integer cell coordinate along d, clamped into the grid.
  int coord(double x, int d) const {
    const int c = static_cast<int>(std::floor((x - lo_[d]) * inv_cell_[d]));
    return std::clamp(c, 0, n_[d] - 1);
  }
  std::uint32_t cell_of(const Vec<D>& x) const {
    std::uint32_t c = static_cast<std::uint32_t>(coord(x[D - 1], D - 1));
    for (int d = D - 2; d >= 0; --d) c = c * static_cast<std::uint32_t>(n_[d]) + coord(x[d], d);
    return c;
  }

  // Reorders `set` by cell and rebuilds the cell ranges.
  void sort(ParticleSet<D>& set) {
    const std::size_t n = set.size();
    const auto& pos = set.pos();
    cell_id_.resize(n);
    std::fill(start_.begin(), start_.end(), 0u);
#pragma omp parallel for schedule(static) if (n > 20000)
    for (std::size_t i = 0; i < n; ++i) cell_id_[i] = cell_of(pos[i]);
    for (std::size_t i = 0; i < n; ++i) ++start_[cell_id_[i] + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    order_.resize(n);
    fill_ = start_;
    for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_id_[i]]++] = static_cast<std::uint32_t>(i);
    set.permute(order_);
    kind1_before_.clear();
  }

  // Reorders `set` by cell and, within each cell, by a two-valued kind (kind[i] is 0 or 1; the
  // order within a kind is kept): each cell then holds its kind-0 particles, then its kind-1
  // ones, and for_each_cell_range visits one kind alone. for_each_range still visits both.
  void sort(ParticleSet<D>& set, const std::vector<std::uint8_t>& kind) {
    const std::size_t n = set.size();
    const std::size_t cells = num_cells();
    const auto& pos = set.pos();
    cell_id_.resize(n);
#pragma omp parallel for schedule(static) if (n > 20000)
    for (std::size_t i = 0; i < n; ++i) cell_id_[i] = 2 * cell_of(pos[i]) + (kind[i] ? 1u : 0u);
    // A counting sort over 2 x cells buckets, (cell, kind) in that order.
    fill_.assign(2 * cells + 1, 0u);
    for (std::size_t i = 0; i < n; ++i) ++fill_[cell_id_[i] + 1];
    for (std::size_t c = 1; c < fill_.size(); ++c) fill_[c] += fill_[c - 1];
    kind1_before_.resize(cells + 1);
    kind1_before_[0] = 0;
    for (std::size_t c = 0; c < cells; ++c) {
      start_[c] = fill_[2 * c];
      kind1_before_[c + 1] = kind1_before_[c] + (fill_[2 * c + 2] - fill_[2 * c + 1]);
    }
    start_[cells] = fill_[2 * cells];
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_id_[i]]++] = static_cast<std::uint32_t>(i);
    set.permute(order_);
  }

  // Calls f(begin, end) for each contiguous index range of particles in the cells around x
  // (one range per row of cells). Every particle within the search radius of x is in them.
  template <class F>
  void for_each_range(const Vec<D>& x, F&& f) const {
    for_each_row(x, [&](std::size_t row, int x0, int x1) {
      const std::uint32_t b = start_[row + x0], e = start_[row + x1 + 1];
      if (b < e) f(b, e);
    });
  }

  // After sort(set, kind): calls f(begin, end) for the particles of one kind in the cells
  // around x, in the order for_each_range visits them. Every particle of that kind within the
  // search radius of x is in them. A row whose cells hold no kind-1 particle is one range of
  // kind 0 (and none of kind 1), as in for_each_range; a row with both kinds gives one range
  // per cell.
  template <class F>
  void for_each_cell_range(const Vec<D>& x, int kind, F&& f) const {
    for_each_row(x, [&](std::size_t row, int x0, int x1) {
      const std::size_t c0 = row + x0, c1 = row + x1 + 1;
      if (kind1_before_[c1] == kind1_before_[c0]) {
        if (kind == 0 && start_[c0] < start_[c1]) f(start_[c0], start_[c1]);
        return;
      }
      for (std::size_t c = c0; c < c1; ++c) {
        // The cell's kind-1 particles are its last (kind1_before_[c + 1] - kind1_before_[c]).
        const std::uint32_t split = start_[c + 1] - (kind1_before_[c + 1] - kind1_before_[c]);
        const std::uint32_t b = kind ? split : start_[c], e = kind ? start_[c + 1] : split;
        if (b < e) f(b, e);
      }
    });
  }

  // Whether the last sort ordered each cell by kind (for_each_cell_range may be called).
  bool sorted_by_kind() const { return !kind1_before_.empty(); }

 private:
  // Calls f(row, x0, x1) for each run of cells x0..x1 (row: the index of the row's first cell)
  // of the stencil around x: one run per row, and a second one where the row wraps across a
  // periodic seam.
  template <class F>
  void for_each_row(const Vec<D>& x, F&& f) const {
    int c[D];
    for (int d = 0; d < D; ++d) c[d] = coord(x[d], d);
    const int s = span_;
    // The row's cells x0..x1 and, across a periodic seam, a second run w0..w1 (w0 > w1: none).
    int x0 = c[0] - s, x1 = c[0] + s, w0 = 1, w1 = 0;
    if (periodic_.on) {
      if (x0 < 0) {
        w0 = x0 + n_[0];
        w1 = n_[0] - 1;
      } else if (x1 > n_[0] - 1) {
        w0 = 0;
        w1 = x1 - n_[0];
      }
    }
    x0 = std::max(x0, 0);
    x1 = std::min(x1, n_[0] - 1);
    auto row_ranges = [&](std::size_t row) {
      f(row, x0, x1);
      if (w0 <= w1) f(row, w0, w1);
    };
    if constexpr (D == 2) {
      for (int y = std::max(c[1] - s, 0); y <= std::min(c[1] + s, n_[1] - 1); ++y)
        row_ranges(static_cast<std::size_t>(y) * n_[0]);
    } else {
      for (int z = std::max(c[2] - s, 0); z <= std::min(c[2] + s, n_[2] - 1); ++z)
        for (int y = std::max(c[1] - s, 0); y <= std::min(c[1] + s, n_[1] - 1); ++y)
          row_ranges((static_cast<std::size_t>(z) * n_[1] + y) * n_[0]);
    }
  }

  Vec<D> lo_ = Vec<D>::Zero();
  double cell_ = 1;
  std::array<double, D> inv_cell_{};
  Periodic periodic_;
  int span_ = 1;
  std::array<int, D> n_{};
  std::vector<std::uint32_t> start_, fill_, cell_id_, order_;
  // After sort(set, kind): the number of kind-1 particles in the cells before each cell (empty
  // after sort(set)).
  std::vector<std::uint32_t> kind1_before_;
};

}  // namespace talus
