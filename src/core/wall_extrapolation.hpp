// The wall boundary of Adami, Hu & Adams 2012: a solid (wall or rock) particle takes the state
// of the continuum around it, as kernel-weighted sums, so that a continuum particle next to it
// sees a full kernel. The fluid extrapolates the pressure, the soil the whole stress tensor;
// both use these sums and formulas (unit tests in tests/unit/test_wall_extrapolation.cpp).
#pragma once
#include <cmath>
#include <cstdint>

#include "core/vec.hpp"

namespace talus {

// The sums over the continuum particles f within the support of one solid particle w:
// sum_f W_wf (the Shepard sum), sum_f v_f W_wf and sum_f rho_f r_wf W_wf, r_wf = x_w - x_f.
template <int D>
struct WallSums {
  double w = 0;
  Vec<D> v = Vec<D>::Zero();
  Vec<D> rho_r = Vec<D>::Zero();

  void add_velocity(double W, const Vec<D>& vf) {
    w += W;
    v += W * vf;
  }
  void add_hydrostatic(double W, double rho_f, const Vec<D>& dx) { rho_r += (rho_f * W) * dx; }
};

// Calls fn(f, W, dx) for each particle f of the continuum whose grid is `grid` within the kernel
// support of x_w: dx = x_w - x_f as the periodicity P gives it, W = W(|dx|).
template <int D, class Grid, class K, class P, class Fn>
inline void for_each_in_support(const Grid& grid, const K& kernel, const P& per, const Vec<D>& xw,
                                const Vec<D>* x, Fn&& fn) {
  const double r2max = kernel.support() * kernel.support();
  grid.for_each_range(xw, [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t f = b; f < e; ++f) {
      const Vec<D> dx = per.delta(xw, x[f]);
      const double r2 = dx.squaredNorm();
      if (r2 >= r2max) continue;
      fn(f, kernel.W(std::sqrt(r2)), dx);
    }
  });
}

// Adami et al. 2012, Eq. 27: the wall pressure
//   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf,
// with a_w the solid particle's acceleration (0 for a fixed wall). The second term is the
// pressure that the body force adds between the continuum and the wall; a stress
// extrapolation passes sum_pW = 0 for that increment alone. sum_W > 0.
template <int D>
inline double adami_wall_pressure(double sum_pW, const Vec<D>& g_minus_a, const Vec<D>& sum_rho_rW,
                                  double sum_W) {
  return (sum_pW + g_minus_a.dot(sum_rho_rW)) / sum_W;
}

// Adami et al. 2012, Eq. 22: the velocity a no-slip wall shows the continuum, the extrapolated
// continuum velocity v_avg = sum_f v_f W / sum_f W reversed relative to the wall's own v_w, so
// that the velocity at the wall face is v_w.
template <int D>
inline Vec<D> noslip_wall_velocity(const Vec<D>& v_w, const Vec<D>& v_avg) {
  return 2.0 * v_w - v_avg;
}

// The free-slip counterpart: only the normal part of v_avg - v_w is reversed (n the unit wall
// normal), so the continuum slides along the wall but does not enter it.
template <int D>
inline Vec<D> freeslip_wall_velocity(const Vec<D>& v_w, const Vec<D>& v_avg, const Vec<D>& n) {
  return v_avg - (2.0 * (v_avg - v_w).dot(n)) * n;
}

}  // namespace talus
