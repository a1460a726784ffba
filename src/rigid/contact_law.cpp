#include "rigid/contact_law.hpp"

#include <algorithm>
#include <cmath>

namespace talus::rigid {

double damping_ratio(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

double restitution_of(double zeta) { return std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)); }

double contact_time(double K, double m, double zeta) {
  return M_PI / (std::sqrt(K / m) * std::sqrt(1 - zeta * zeta));
}

template <int D>
TangentialResult tangential_force(Vec<D>& xi, const Vec<D>& n, const Vec<D>& v_t, double h, double k_t,
                                  double c_t, double mu, double f_n, Vec<D>& f_t) {
  TangentialResult r;
  // Turn the stored displacement into the current tangent plane, keeping its length (the
  // contact plane turns with the bodies).
  const double len = xi.norm();
  Vec<D> x = xi - xi.dot(n) * n;
  const double lt = x.norm();
  x = lt > 0 ? Vec<D>(x * (len / lt)) : Vec<D>::Zero();
  x += h * v_t;
  const double limit = mu * std::max(f_n, 0.0);
  Vec<D> trial = -k_t * x - c_t * v_t;
  const double ft = trial.norm();
  if (ft > limit) {
    // Sliding: the force is the Coulomb limit along the trial direction; the spring holds what
    // the limit allows (without the dashpot part).
    r.sliding = true;
    f_t = ft > 0 ? Vec<D>(trial * (limit / ft)) : Vec<D>::Zero();
    x = k_t > 0 ? Vec<D>(-f_t / k_t) : Vec<D>::Zero();
  } else {
    f_t = trial;
  }
  xi = x;
  return r;
}

template TangentialResult tangential_force<2>(Vec<2>&, const Vec<2>&, const Vec<2>&, double, double, double,
                                              double, double, Vec<2>&);
template TangentialResult tangential_force<3>(Vec<3>&, const Vec<3>&, const Vec<3>&, double, double, double,
                                              double, double, Vec<3>&);

}  // namespace talus::rigid
