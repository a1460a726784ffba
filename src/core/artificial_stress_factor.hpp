// The artificial-stress factor f_ij^n = (W(r_ij) / W(dp))^n (Monaghan 2000; Bui et al. 2008,
// Eq. 31), tabulated in r and read by cubic Hermite interpolation.
//
// Why: n = W(0)/W(dp) is not an integer (2.17 for Wendland C2 at h = 1.5 dp, 2.55 for the cubic
// spline at 1.2 dp), so the pair loop paid one std::pow per pair and per wall pair. perf put
// pow at 24 % of a cohesive soil run. The table holds f and its derivative
// df/dr = n f W'(r) / W(r) at 1024 + 1 points over the support [0, 2h]; a lookup is two pairs of
// loads and a dozen flops. Its error is below 1e-9 of f(0) (unit test), far under the
// factor's own role (a small repulsion against tensile instability, scaled by eps = 0.5).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace talus {

class ArtificialStressFactor {
 public:
  static constexpr int kIntervals = 1024;

  ArtificialStressFactor() = default;
  // kernel: W(r), F(r) (grad W = F(r) x) and support(); n the exponent.
  template <class K>
  ArtificialStressFactor(const K& kernel, double dp, double n) {
    const double wdp = kernel.W(dp), rmax = kernel.support();
    step_ = rmax / kIntervals;
    inv_step_ = 1.0 / step_;
    node_.resize(kIntervals + 2);
    for (int k = 0; k <= kIntervals; ++k) {
      const double r = k * step_;
      const double w = kernel.W(r);
      const double f = w > 0 ? std::pow(w / wdp, n) : 0.0;
      // W'(r) = F(r) r; stored scaled by the step, as the Hermite basis wants it.
      const double dfdr = w > 0 ? n * f * kernel.F(r) * r / w : 0.0;
      node_[k] = {f, dfdr * step_};
    }
    node_[kIntervals + 1] = {0.0, 0.0};  // r at the support's edge reads the last interval
  }

  // f^n at distance r, 0 <= r <= 2h.
  double operator()(double r) const {
    const double s = r * inv_step_;
    const int k = std::min(static_cast<int>(s), kIntervals);
    const double t = s - k, u = 1.0 - t;
    const std::array<double, 2>& a = node_[k];
    const std::array<double, 2>& b = node_[k + 1];
    // Cubic Hermite basis: h00 = (1 + 2t) u^2, h10 = t u^2, h01 = t^2 (3 - 2t), h11 = -t^2 u.
    return (1.0 + 2.0 * t) * u * u * a[0] + t * u * u * a[1] + t * t * (3.0 - 2.0 * t) * b[0] - t * t * u * b[1];
  }

 private:
  double step_ = 0, inv_step_ = 0;
  std::vector<std::array<double, 2>> node_;
};

}  // namespace talus
