// Fixed-size vectors and the symmetric 3x3 stress used everywhere in Talus.
// Dimension D (2 or 3) is a template parameter; 2D is plane strain in the x-y plane, y up.
#pragma once
#include <Eigen/Core>
#include <array>

namespace talus {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Symmetric 3x3 tensor stored as (xx, yy, zz, xy, yz, zx). In 2D plane strain yz = zx = 0 but
// zz is kept. Sign convention: tension positive (Bui et al. 2008), so a fluid has sigma = -p I.
struct Sym3 {
  std::array<double, 6> c{0, 0, 0, 0, 0, 0};
  static Sym3 isotropic(double s) { return Sym3{{s, s, s, 0, 0, 0}}; }
  double trace() const { return c[0] + c[1] + c[2]; }
  double mean() const { return trace() / 3.0; }
};

// kSymIndex[a][b]: where component (a, b) sits in Sym3::c (xx, yy, zz, xy, yz,
// zx); pair loops use it to contract a stress with a D-vector.
inline constexpr int kSymIndex[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};

}  // namespace talus
