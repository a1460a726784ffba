// Shepard-corrected kernel interpolation at a point, f(x) = sum_j f_j W(x - x_j) V_j /
// sum_j W(x - x_j) V_j with V_j = m_j / rho_j. Used by the in-run point probes and by
// `talus measure`, so both give the same numbers. A point whose kernel sum sum_j W V_j is below
// `kclimit` (default 0.5, as DualSPHysics' MeasureTool) is reported as empty (NaN).
#pragma once
#include <cmath>
#include <limits>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/particle_set.hpp"

namespace talus {

// A range visitor over the whole set, for shepard_sample without a grid.
template <int D>
auto all_particles(const ParticleSet<D>& g) {
  return [n = static_cast<std::uint32_t>(g.size())](const Vec<D>&, auto&& f) {
    if (n) f(0u, n);
  };
}
// The range visitor of a grid the set was sorted with.
template <int D>
auto grid_ranges(const CellGrid<D>& grid) {
  return [&grid](const Vec<D>& x, auto&& f) { grid.for_each_range(x, f); };
}

template <int D>
struct PointSample {
  double kernel_sum = 0;
  Vec<D> vel = Vec<D>::Constant(std::numeric_limits<double>::quiet_NaN());
  double rho = std::numeric_limits<double>::quiet_NaN();
  double p = std::numeric_limits<double>::quiet_NaN();
  bool valid() const { return std::isfinite(rho); }
};

// `ranges(x, f)` calls f(begin, end) for index ranges that hold every particle within the
// kernel support of x: a CellGrid's for_each_range (the set sorted by that grid), or
// all_particles() for a brute-force pass. `press` may be null (then p stays NaN). `per`: the
// domain's periodicity (core/periodic.hpp), so that a point near the seam sees both sides.
template <int D, class K, class Ranges>
PointSample<D> shepard_sample(const ParticleSet<D>& g, const Ranges& ranges, const K& kernel,
                              const Vec<D>& x, const std::vector<double>* press,
                              double kclimit = 0.5, const Periodic& per = Periodic{}) {
  const auto& pos = g.pos();
  const auto& vel = g.vel();
  const auto& rho = g.rho();
  const auto& mass = g.mass();
  const double r2max = kernel.support() * kernel.support();
  double ws = 0, sr = 0, sp = 0;
  Vec<D> sv = Vec<D>::Zero();
  ranges(x, [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t j = b; j < e; ++j) {
      const double r2 = per.delta(x, pos[j]).squaredNorm();  // minimum image if periodic
      if (r2 >= r2max) continue;
      const double wv = kernel.W(std::sqrt(r2)) * mass[j] / rho[j];
      ws += wv;
      sr += wv * rho[j];
      sv += wv * vel[j];
      if (press) sp += wv * (*press)[j];
    }
  });
  PointSample<D> s;
  s.kernel_sum = ws;
  if (ws >= kclimit && ws > 0) {
    s.rho = sr / ws;
    s.vel = sv / ws;
    if (press) s.p = sp / ws;
  }
  return s;
}

}  // namespace talus
