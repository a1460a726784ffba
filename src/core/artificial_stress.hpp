// The artificial stress of Gray, Monaghan & Swift 2001 (Bui et al. 2008, Eq. 25-27): for each
// principal stress in tension, R' = -eps sigma' / rho^2, rotated back to the axes; a principal
// stress in compression gets none. The pair loop adds f_ij^n (R_i + R_j) to the stress term
// (artificial_stress_factor.hpp).
#pragma once
#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/sym_tensor.hpp"
#include "core/vec.hpp"

namespace talus {

// In plane strain (D = 2) R acts only through the in-plane pair terms, so only the in-plane
// principal stresses count (sigma_zz is a principal stress of its own and gets none). They are
// s_1,2 = m +- rad with m = (s_xx + s_yy) / 2, rad = sqrt(((s_xx - s_yy) / 2)^2 + s_xy^2), and
// the projector on the direction of s_1 is P = (I + (s - m I) / rad) / 2, so
// R = r_2 I + (r_1 - r_2) P without an angle: no atan2, sine or cosine, and a particle in
// compression (s_1 <= 0, most of a slope) returns at once.
template <int D>
Sym3 artificial_stress(const Sym3& s, double rho, double eps) {
  Sym3 R;
  if (eps <= 0) return R;
  const double k = -eps / (rho * rho);
  if constexpr (D == 2) {
    const double sxx = s.c[0], syy = s.c[1], sxy = s.c[3];
    const double m = 0.5 * (sxx + syy), d = 0.5 * (sxx - syy);
    const double rad = std::sqrt(d * d + sxy * sxy);
    const double s1 = m + rad, s2 = m - rad;
    if (!(s1 > 0)) return R;
    const double r1 = k * s1, r2 = s2 > 0 ? k * s2 : 0.0;
    // cos 2 theta and sin 2 theta of the direction of s_1 (theta = 0 for an isotropic stress).
    const double c2 = rad > 0 ? d / rad : 1.0, s2t = rad > 0 ? sxy / rad : 0.0;
    const double mean = 0.5 * (r1 + r2), half = 0.5 * (r1 - r2);
    R.c[0] = mean + half * c2;
    R.c[1] = mean - half * c2;
    R.c[3] = half * s2t;
  } else {
    Eigen::Matrix3d m;
    m << s.c[0], s.c[3], s.c[5], s.c[3], s.c[1], s.c[4], s.c[5], s.c[4], s.c[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
    Eigen::Vector3d r = es.eigenvalues();
    for (int a = 0; a < 3; ++a) r[a] = r[a] > 0 ? k * r[a] : 0.0;
    const Eigen::Matrix3d Rm = es.eigenvectors() * r.asDiagonal() * es.eigenvectors().transpose();
    R = to_sym3(Rm);
  }
  return R;
}

}  // namespace talus
