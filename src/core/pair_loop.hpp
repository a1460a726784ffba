// The pair loop every continuum module shares: each pair (i, j) of one group is visited once,
// from its lower index i, so a module adds the pair's reaction to j itself. The particles are
// split among threads in static chunks, and each thread accumulates into its own arrays
// (which the module sums in thread order afterwards): the result is bitwise reproducible for a
// given thread count.
//
// Neighbours of i are found by a branchless pass over the candidate ranges of the cell grid:
// a branch on r < support per candidate is mispredicted about half the time and costs more
// than the pair terms (docs/performance.md).
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/cell_grid.hpp"

namespace talus {

// Calls init(t) once per thread t, then body(t, i, nb, nb_r2, count) for every particle i,
// where nb[0..count) are the neighbours j > i with |x_i - x_j|^2 < r2max and nb_r2 their
// squared distances (x_i - x_j by the grid's minimum image, core/periodic.hpp).
template <int D, class Init, class Body>
void for_each_half_pair(const CellGrid<D>& grid, const Vec<D>* x, std::size_t n, double r2max,
                        int threads, Init&& init, Body&& body) {
  const Periodic per = grid.periodic();
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    init(t);
    std::vector<std::uint32_t> nb(256);
    std::vector<double> nb_r2(256);
#pragma omp for schedule(static, 128)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<D> xi = x[i];
      std::uint32_t cnt = 0;
      const std::uint32_t first = static_cast<std::uint32_t>(i) + 1;
      grid.for_each_range(xi, [&](std::uint32_t b, std::uint32_t e) {
        b = std::max(b, first);  // j > i only: each pair once
        if (b >= e) return;
        if (cnt + (e - b) > nb.size()) {
          nb.resize(2 * (cnt + (e - b)));
          nb_r2.resize(nb.size());
        }
        std::uint32_t* out = nb.data();
        double* out_r2 = nb_r2.data();
        // The periodic flag is tested once per range, so the plain loop stays as it was.
        if (!per.on) {
          for (std::uint32_t j = b; j < e; ++j) {
            const double r2 = (xi - x[j]).squaredNorm();
            out[cnt] = j;
            out_r2[cnt] = r2;
            cnt += static_cast<std::uint32_t>(r2 < r2max);
          }
        } else {
          for (std::uint32_t j = b; j < e; ++j) {
            const double r2 = per.delta(xi, x[j]).squaredNorm();
            out[cnt] = j;
            out_r2[cnt] = r2;
            cnt += static_cast<std::uint32_t>(r2 < r2max);
          }
        }
      });
      body(t, i, nb.data(), nb_r2.data(), cnt);
    }
  }
}

// Per-thread copies of an accumulator array, zeroed before each pass and summed after it.
template <class T>
struct ThreadArrays {
  std::vector<std::vector<T>> per_thread;
  void prepare(int threads) {
    if (static_cast<int>(per_thread.size()) < threads) per_thread.resize(threads);
  }
  std::vector<T>& zeroed(int t, std::size_t n, const T& zero) {
    per_thread[t].assign(n, zero);
    return per_thread[t];
  }
  // out[i] += the threads' values, in thread order (the same sum whatever the schedule).
  void add_to(std::vector<T>& out, int threads) const {
    const std::size_t n = out.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      T v = out[i];
      for (int t = 0; t < threads; ++t) v += per_thread[t][i];
      out[i] = v;
    }
  }
};

}  // namespace talus
