// The shear traction that equilibrium adds to the stress extrapolated into a no-slip wall
// (`wall_shear="equilibrium"` on <soil>).
//
// Adami et al. (2012, Eq. 27) extrapolate a fluid's pressure into a wall with the hydrostatic
// term (g - a_w) . sum_f rho_f r_wf W / sum_f W, r_wf = x_w - x_f. Applied to soil as an
// isotropic stress it sets the normal traction only. Equilibrium, div sigma = rho (a - g)
// (tension positive), also fixes how the shear traction on planes along the wall changes
// towards it: with n the wall normal (towards the soil) and div_t the divergence along the wall,
//
//   d(sigma n)/d(n . x) = rho (a - g) - div_t sigma.
//
// Its tangential part is missing from the isotropic term. Without it the wall's shear stress is
// the first soil row's, and where that part is not zero the first row must carry it alone: on
// the floor of an infinite slope (gravity along the wall, div_t sigma = 0) the first row reaches
// the yield cone while the layer above carries only tan(beta). At a vertical wall beside soil at
// rest the two terms cancel (the weight goes into d sigma_tt / dt), and the correction vanishes.
//
// The Taylor step from the soil to the wall, with the Shepard-weighted offsets
// rho_rn = sum_f rho_f r_wf . n W / sum_f W and r_n = sum_f r_wf . n W / sum_f W (both < 0):
//
//   tau = rho_rn (a - g)_t - r_n (div_t sigma)_t,    delta sigma = tau (x) n + n (x) tau,
//
// so that delta sigma n = tau (tau . n = 0). The normal part stays Adami's.
//
// The Taylor step assumes a stress field that is smooth across the kernel. At the edge of a
// loaded body (a footing's corner) it is not: the fit along the wall sees the jump from the
// loaded soil below the body to the free surface beside it, and the step can carry the wall
// stress outside the yield cone, which no soil stress can be. The term is therefore scaled back
// to the cone (admissible_shear_fraction), as the soil's own stress is.
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/vec.hpp"
#include "soil/drucker_prager.hpp"

namespace talus::soil {

// An orthonormal basis of the plane normal to the unit vector n, as the columns of a D x (D-1)
// matrix.
template <int D>
Eigen::Matrix<double, D, D - 1> tangent_basis(const Vec<D>& n) {
  Eigen::Matrix<double, D, D - 1> t;
  if constexpr (D == 2) {
    t.col(0) = Vec<D>(-n[1], n[0]);
  } else {
    const Vec<D> a = std::abs(n[0]) < 0.9 ? Vec<D>::UnitX() : Vec<D>::UnitY();
    const Vec<D> t1 = n.cross(a).normalized();
    t.col(0) = t1;
    t.col(1) = n.cross(t1);
  }
  return t;
}

// The tangential part of div_t sigma at a wall particle, from a weighted linear fit of the soil
// stresses along the wall. The moments are over the soil neighbours f with weights W and offsets
// d_f = x_w - x_f: cov = sum W (d - m)(d - m)^T / sum W (m the weighted mean offset) and
// cross[c] = sum W (sigma_c - sigma_mean)(d - m) / sum W for each stress component c (Sym3
// order). The fit uses the tangential directions only, so a thin slice of soil next to the wall
// still gives it. Returns false (and leaves `out`) where the offsets along the wall spread less
// than min_var in some tangential direction (an edge, a corner, a lone particle), or where n is
// not a unit normal.
template <int D>
bool tangential_stress_divergence(const Vec<D>& n, const Eigen::Matrix<double, D, D>& cov,
                                  const std::array<Vec<D>, 6>& cross, double min_var, Vec<D>& out) {
  if (n.squaredNorm() < 0.25) return false;  // no wall normal: no plane to fit along
  const Eigen::Matrix<double, D, D - 1> T = tangent_basis<D>(n);
  const Eigen::Matrix<double, D - 1, D - 1> ct = T.transpose() * cov * T;
  double lmin = ct(0, 0);
  if constexpr (D == 3) {
    const double tr = ct(0, 0) + ct(1, 1), det = ct(0, 0) * ct(1, 1) - ct(0, 1) * ct(1, 0);
    lmin = 0.5 * tr - std::sqrt(std::max(0.25 * tr * tr - det, 0.0));
  }
  if (!(lmin >= min_var)) return false;
  const Eigen::Matrix<double, D - 1, D - 1> ct_inv = ct.inverse();
  // d sigma_c / d t_k = -(cross_c^T T ct^-1)_k: the offsets point from the soil to the wall.
  Vec<D> div = Vec<D>::Zero();
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) {
      const Eigen::Matrix<double, 1, D - 1> grad = -(cross[kSymIndex[a][b]].transpose() * T) * ct_inv;
      for (int k = 0; k < D - 1; ++k) div[a] += grad[k] * T(b, k);
    }
  out = div - div.dot(n) * n;
  return true;
}

// delta sigma = tau (x) n + n (x) tau with tau = -rho_rn (g - a)_t - r_n div_t (tangential),
// for the unit normal n; a zero normal (a solid particle with no surface of its own) gets none.
template <int D>
Sym3 wall_shear_term(const Vec<D>& n, const Vec<D>& g_minus_a, double rho_rn, double r_n,
                     const Vec<D>& div_t) {
  Sym3 out;
  if (n.squaredNorm() < 0.25) return out;
  const Vec<D> gt = g_minus_a - g_minus_a.dot(n) * n;
  const Vec<D> tau = -rho_rn * gt - r_n * div_t;
  for (int a = 0; a < D; ++a)
    for (int b = a; b < D; ++b) out.c[kSymIndex[a][b]] = tau[a] * n[b] + n[a] * tau[b];
  return out;
}

// The largest lambda in [0, 1] for which sigma0 + lambda dsig lies inside the Drucker-Prager cone
// f = alpha_phi I1 + sqrt(J2) - k_c <= 0 (seed Eq. 7), for a trace-free dsig (the shear term:
// tau . n = 0), which leaves I1 as it is. Then J2(sigma0 + lambda dsig) = J2(sigma0)
// + lambda s0 : dsig + lambda^2 dsig : dsig / 2, and lambda is the root of J2 = (k_c - alpha_phi
// I1)^2. 1 where the whole term is admissible, 0 where sigma0 is already on or outside the cone.
inline double admissible_shear_fraction(const Sym3& sigma0, const Sym3& dsig, const DpConstants& dp) {
  const double r = dp.k_c - dp.alpha_phi * invariant_I1(sigma0);
  if (r <= 0) return 0.0;
  const double j2_0 = invariant_J2(sigma0);
  const double c = j2_0 - r * r;
  if (c >= 0) return 0.0;
  const double a = 0.5 * ddot(dsig, dsig);
  const double b = ddot(deviator(sigma0), dsig);
  if (a + b + c <= 0) return 1.0;  // J2 at lambda = 1 within the cone
  // Here a > 0 (a = 0 means dsig = 0, so b = 0 and a + b + c = c < 0), and the quadratic runs
  // from c < 0 at lambda = 0 to a + b + c > 0 at 1: its larger root lies in (0, 1).
  const double lambda = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  return std::clamp(lambda, 0.0, 1.0);
}

}  // namespace talus::soil
