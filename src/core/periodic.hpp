// A domain periodic along x: the x extent L = hi.x - lo.x is the period. Every pair
// displacement the physics uses goes through Periodic::delta (or image for one x component),
// which applies the minimum image; a particle that leaves through x = hi re-enters at x = lo
// (wrap). The hot pair loops are compiled twice (with_periodic): with Periodic, and with
// NotPeriodic, whose image is the identity at compile time, so a case that is not periodic pays
// nothing per pair (bench/periodic_overhead.py).
#pragma once
#include <cmath>

#include "core/vec.hpp"

namespace talus {

struct Periodic {
  bool on = false;
  double lo = 0, hi = 0;  // the seam: x = lo and x = hi are the same line
  double L = 0, half = 0;

  static Periodic along_x(double lo_x, double hi_x) {
    Periodic p;
    p.on = true;
    p.lo = lo_x;
    p.hi = hi_x;
    p.L = hi_x - lo_x;
    p.half = 0.5 * p.L;
    return p;
  }

  // The minimum image of an x separation dx, |dx| < 1.5 L (positions are wrapped every step, so
  // |dx| < L up to one step's drift): a compare, not a division, so that pair loops vectorise.
  template <class T>
  T image(T dx) const {
    if (!on) return dx;
    const T l = static_cast<T>(L), hl = static_cast<T>(half);
    return dx - l * (static_cast<T>(dx > hl) - static_cast<T>(dx < -hl));
  }
  // x_i - x_j by the minimum image (an Eigen vector of any scalar and size >= 1).
  template <class V>
  V delta(const V& xi, const V& xj) const {
    V d = xi - xj;
    d[0] = image(d[0]);
    return d;
  }
  // Puts x back into [lo, hi) along x; returns the shift applied (0, +L or -L).
  template <class V>
  double wrap(V& x) const {
    if (!on) return 0.0;
    double s = 0;
    if (x[0] >= hi)
      s = -L;
    else if (x[0] < lo)
      s = L;
    x[0] += s;
    return s;
  }
};

// The non-periodic stand-in for Periodic, whose flag is a compile-time false: pair loops are
// instantiated for both (with_periodic), so a case that is not periodic runs the plain x_i - x_j
// with no test at all.
struct NotPeriodic {
  static constexpr bool on = false;
  template <class T>
  T image(T dx) const { return dx; }
  template <class V>
  V delta(const V& xi, const V& xj) const { return xi - xj; }
};

// Calls f(p) if p is on, else f(NotPeriodic{}).
template <class F>
decltype(auto) with_periodic(const Periodic& p, F&& f) {
  if (p.on) return f(p);
  return f(NotPeriodic{});
}

}  // namespace talus
