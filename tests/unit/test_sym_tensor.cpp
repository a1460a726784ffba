// The symmetric-tensor algebra (core/sym_tensor.hpp), checked against Eigen's 3x3 matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/sym_tensor.hpp"

namespace {

using talus::Sym3;

Sym3 random_sym(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Sym3 s;
  for (double& c : s.c) c = u(rng);
  return s;
}

double max_abs(const Eigen::Matrix3d& m) { return m.cwiseAbs().maxCoeff(); }

// Every component lands where kSymIndex says, and to_sym3 undoes to_matrix exactly.
TEST(SymTensor, MatrixRoundTripAndComponentOrder) {
  const Sym3 s{{1, 2, 3, 4, 5, 6}};
  const Eigen::Matrix3d m = talus::to_matrix(s);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_EQ(m(a, b), s.c[talus::kSymIndex[a][b]]);
  EXPECT_EQ(talus::to_sym3(m).c, s.c);
  // The symmetric part of a non-symmetric matrix.
  Eigen::Matrix3d n = m;
  n(0, 1) += 2.0;
  EXPECT_DOUBLE_EQ(talus::to_sym3(n).c[3], 5.0);
}

// a + k b, k a, a : b and the deviator against the matrix forms, for random tensors.
TEST(SymTensor, LinearAlgebraMatchesMatrices) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Sym3 a = random_sym(rng), b = random_sym(rng);
    const double k = std::uniform_real_distribution<double>(-3, 3)(rng);
    const Eigen::Matrix3d A = talus::to_matrix(a), B = talus::to_matrix(b);
    EXPECT_LT(max_abs(talus::to_matrix(talus::sym_axpy(a, k, b)) - (A + k * B)), 1e-15);
    EXPECT_LT(max_abs(talus::to_matrix(talus::sym_add(a, b)) - (A + B)), 1e-15);
    EXPECT_LT(max_abs(talus::to_matrix(talus::sym_scale(a, k)) - k * A), 1e-15);
    EXPECT_NEAR(talus::ddot(a, b), (A.array() * B.array()).sum(), 1e-14);
    const Eigen::Matrix3d dev = A - A.trace() / 3.0 * Eigen::Matrix3d::Identity();
    EXPECT_LT(max_abs(talus::to_matrix(talus::deviator(a)) - dev), 1e-15);
    EXPECT_NEAR(talus::deviator(a).trace(), 0.0, 1e-15);
  }
}

// L = strain rate + spin, each of the right symmetry, and the spin's matrix is antisymmetric.
TEST(SymTensor, VelocityGradientSplitsIntoStrainRateAndSpin) {
  Eigen::Matrix3d L;
  L << 1, 2, 3, -4, 5, 6, 7, -8, 9;
  const Eigen::Matrix3d E = talus::to_matrix(talus::strain_rate(L));
  const Eigen::Matrix3d W = talus::to_matrix(talus::spin_rate(L));
  EXPECT_LT(max_abs(E - E.transpose()), 1e-15);
  EXPECT_LT(max_abs(W + W.transpose()), 1e-15);
  EXPECT_LT(max_abs(E + W - L), 1e-15);
}

// (T g) over the first D axes: the in-plane block of the matrix product in 2D, all of it in 3D.
TEST(SymTensor, ContractIsTheMatrixVectorProduct) {
  const Sym3 s{{1, 2, 3, 4, 5, 6}};
  const Eigen::Matrix3d m = talus::to_matrix(s);
  const talus::Vec<3> g3(0.3, -0.7, 1.1);
  EXPECT_LT((talus::contract<3>(s, g3) - m * g3).cwiseAbs().maxCoeff(), 1e-15);
  const talus::Vec<2> g2(0.3, -0.7);
  EXPECT_LT((talus::contract<2>(s, g2) - m.topLeftCorner<2, 2>() * g2).cwiseAbs().maxCoeff(), 1e-15);
}

// A reflection in the plane normal to n reverses the traction's tangential part on that plane
// and keeps its normal part; applied twice it is the identity; n = 0 changes nothing.
TEST(SymTensor, ReflectionReversesTheShearOnItsPlane) {
  std::mt19937 rng(11);
  const double ang = 0.6;
  const talus::Vec<2> n(std::cos(ang), std::sin(ang)), t(-std::sin(ang), std::cos(ang));
  for (int trial = 0; trial < 20; ++trial) {
    Sym3 s = random_sym(rng);
    s.c[4] = s.c[5] = 0;  // plane strain
    const Sym3 r = talus::reflect<2>(s, n);
    const talus::Vec<2> tr = talus::contract<2>(s, n), trr = talus::contract<2>(r, n);
    // The reflected tensor's traction on the plane, written in the mirrored frame: its normal
    // part is the same, its tangential part reversed.
    EXPECT_NEAR(trr.dot(n), tr.dot(n), 1e-14);
    EXPECT_NEAR(trr.dot(t), -tr.dot(t), 1e-14);
    EXPECT_NEAR(r.c[2], s.c[2], 1e-15);
    const Sym3 back = talus::reflect<2>(r, n);
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(back.c[c], s.c[c], 1e-14);
  }
  const Sym3 s = random_sym(rng);
  EXPECT_EQ(talus::reflect<3>(s, talus::Vec<3>::Zero()).c, s.c);
}

}  // namespace
