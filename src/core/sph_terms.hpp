// SPH terms that the fluid and the soil share, as pure functions (unit tests in
// tests/unit/test_sph_terms.cpp). Templates on the real type, so that a pair loop in another
// precision uses the same expression.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

namespace talus {

// Monaghan (1992) artificial viscosity of a pair i, j with relative velocity v_ij and offset
// x_ij = x_i - x_j: mu_ij = h v_ij . x_ij / (r^2 + eta^2), eta^2 = 0.01 h^2 keeping it finite.
template <class Real>
inline Real monaghan_mu(Real h, Real vdx, Real r2, Real eta2) {
  return h * vdx / (r2 + eta2);
}

// Pi_ij = (-alpha c mu_ij + beta mu_ij^2) 2 / (rho_i + rho_j) for a pair that approaches
// (v_ij . x_ij < 0), else 0. The caller gives -alpha c (c: the sound speed, or the soil's
// P-wave speed) once per loop.
template <class Real>
inline Real monaghan_pi(Real vdx, Real mu, Real minus_alpha_c, Real beta, Real rho_i, Real rho_j) {
  return vdx < 0 ? (minus_alpha_c * mu + beta * mu * mu) * Real(2) / (rho_i + rho_j) : Real(0);
}

// The time-step bound of one particle (Monaghan & Kos 1999, DualSPHysics' variable step): the
// force criterion sqrt(h / |a|) and the viscous-acoustic one h / (c + h max_j |mu_ij|); the
// step multiplies the smallest by the CFL number.
inline double particle_dt(double h, double amag, double c, double max_mu) {
  const double dt_f = amag > 0 ? std::sqrt(h / amag) : std::numeric_limits<double>::infinity();
  const double dt_cv = h / (c + h * max_mu);
  return std::min(dt_f, dt_cv);
}

}  // namespace talus
