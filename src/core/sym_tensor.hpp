// Algebra of the symmetric 3x3 tensor Sym3 (core/vec.hpp) and of the spin tensor, as pure
// functions that the soil's constitutive laws, its pair loops and its wall terms share (unit
// tests in tests/unit/test_sym_tensor.cpp).
//
// Component order (xx, yy, zz, xy, yz, zx); in plane strain yz = zx = 0 and zz is kept, so an
// invariant is always that of the full 3x3 tensor. Each function is written component by
// component, in one fixed order of operations, so that every caller gets the same round-off.
#pragma once
#include <Eigen/Core>

#include "core/vec.hpp"

namespace talus {

// The spin (antisymmetric) tensor by its three independent components omega_xy, omega_yz,
// omega_zx; omega_yx = -omega_xy and so on. In 2D plane strain only xy is nonzero.
struct Spin3 {
  double xy = 0, yz = 0, zx = 0;
};

inline Eigen::Matrix3d to_matrix(const Sym3& s) {
  const auto& c = s.c;
  Eigen::Matrix3d m;
  m << c[0], c[3], c[5],
       c[3], c[1], c[4],
       c[5], c[4], c[2];
  return m;
}

inline Eigen::Matrix3d to_matrix(const Spin3& w) {
  Eigen::Matrix3d m;
  m << 0, w.xy, -w.zx,
       -w.xy, 0, w.yz,
       w.zx, -w.yz, 0;
  return m;
}

// The symmetric part of m, so that a product symmetric only up to round-off comes back exact.
inline Sym3 to_sym3(const Eigen::Matrix3d& m) {
  return Sym3{{m(0, 0), m(1, 1), m(2, 2), 0.5 * (m(0, 1) + m(1, 0)), 0.5 * (m(1, 2) + m(2, 1)),
               0.5 * (m(2, 0) + m(0, 2))}};
}

// a + k b.
inline Sym3 sym_axpy(const Sym3& a, double k, const Sym3& b) {
  Sym3 r;
  for (int i = 0; i < 6; ++i) r.c[i] = a.c[i] + k * b.c[i];
  return r;
}

// a + b (as a + 1 b, the same round-off as sym_axpy with k = 1).
inline Sym3 sym_add(const Sym3& a, const Sym3& b) { return sym_axpy(a, 1.0, b); }

// k a.
inline Sym3 sym_scale(const Sym3& a, double k) {
  Sym3 r;
  for (int i = 0; i < 6; ++i) r.c[i] = k * a.c[i];
  return r;
}

// a : b, the shear components counted twice (they stand for ab and ba).
inline double ddot(const Sym3& a, const Sym3& b) {
  const auto &x = a.c, &y = b.c;
  return x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + 2.0 * (x[3] * y[3] + x[4] * y[4] + x[5] * y[5]);
}

// s - (tr s / 3) I.
inline Sym3 deviator(const Sym3& s) {
  Sym3 d = s;
  const double m = s.mean();
  for (int i = 0; i < 3; ++i) d.c[i] -= m;
  return d;
}

// The strain rate (L + L^T) / 2 and the spin (L - L^T) / 2 of a velocity gradient
// L(a, b) = dv_a / dx_b.
inline Sym3 strain_rate(const Eigen::Matrix3d& grad_v) { return to_sym3(grad_v); }
inline Spin3 spin_rate(const Eigen::Matrix3d& grad_v) {
  return Spin3{0.5 * (grad_v(0, 1) - grad_v(1, 0)), 0.5 * (grad_v(1, 2) - grad_v(2, 1)),
               0.5 * (grad_v(2, 0) - grad_v(0, 2))};
}

// (T g)_a = sum_b T_ab g_b over the first D axes (plane strain: x, y): a stress acting on a
// kernel gradient. SymT is Sym3 or a Sym3-like type with a component array c; VecT a
// D-vector of the same real type.
template <int D, class SymT, class VecT>
inline VecT contract(const SymT& T, const VecT& g) {
  VecT out;
  for (int a = 0; a < D; ++a) {
    typename VecT::Scalar s = 0;
    for (int b = 0; b < D; ++b) s += T.c[kSymIndex[a][b]] * g[b];
    out[a] = s;
  }
  return out;
}

// M s M with M = I - 2 n n^T, the mirror image of s in the plane normal to n (a unit D-vector;
// n = 0 leaves s unchanged). It reverses the normal-tangential components and keeps the rest.
template <int D>
inline Sym3 reflect(const Sym3& s, const Vec<D>& n) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) M(a, b) -= 2.0 * n[a] * n[b];
  return to_sym3(M * to_matrix(s) * M);
}

}  // namespace talus
