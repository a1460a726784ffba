#include "rigid/mass_properties.hpp"

#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace talus::rigid {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Mass and density of a homogeneous shape of the given volume, from the MassSpec.
struct MassAndDensity {
  double mass, rho;
};

MassAndDensity resolve(const MassSpec& m, double volume, const char* shape) {
  if (!(std::isfinite(m.value) && m.value > 0))
    throw InputError(std::string(shape) +
                     (m.kind == MassSpec::Kind::Density ? ": density" : ": mass") +
                     " must be > 0, got " + std::to_string(m.value));
  if (m.kind == MassSpec::Kind::Density) return {m.value * volume, m.value};
  return {m.value, m.value / volume};
}

}  // namespace

template <int D>
MassProperties<D> box_mass_properties(const Vec<D>& lo, const Vec<D>& hi, const MassSpec& m) {
  const Vec<D> a = hi - lo;
  for (int k = 0; k < D; ++k)
    if (!(std::isfinite(a[k]) && a[k] > 0)) throw InputError("box: max must exceed min on every axis");
  MassProperties<D> p;
  p.volume = a.prod();
  p.mass = resolve(m, p.volume, "box").mass;
  p.com = 0.5 * (lo + hi);
  if constexpr (D == 2) {
    p.inertia = p.mass * (a[0] * a[0] + a[1] * a[1]) / 12.0;
  } else {
    const Vec<3> s = a.cwiseProduct(a);
    p.inertia = (p.mass / 12.0 * Vec<3>(s[1] + s[2], s[2] + s[0], s[0] + s[1])).asDiagonal();
  }
  return p;
}

template <int D>
MassProperties<D> ball_mass_properties(const Vec<D>& center, double radius, const MassSpec& m) {
  if (!(std::isfinite(radius) && radius > 0)) throw InputError(D == 2 ? "circle: radius must be > 0" : "sphere: radius must be > 0");
  MassProperties<D> p;
  const double r2 = radius * radius;
  p.volume = D == 2 ? kPi * r2 : 4.0 / 3.0 * kPi * r2 * radius;
  p.mass = resolve(m, p.volume, D == 2 ? "circle" : "sphere").mass;
  p.com = center;
  if constexpr (D == 2) {
    p.inertia = 0.5 * p.mass * r2;
  } else {
    p.inertia = 0.4 * p.mass * r2 * Eigen::Matrix3d::Identity();
  }
  return p;
}

MassProperties<2> polygon_mass_properties(const std::vector<Vec<2>>& v, const MassSpec& m) {
  const std::size_t n = v.size();
  if (n < 3) throw InputError("polygon: needs at least 3 vertices, got " + std::to_string(n));
  // Reference point: the vertex mean (see the header: keeps J_o - A |C|^2 from cancelling).
  Vec<2> ref = Vec<2>::Zero(), lo = v[0], hi = v[0];
  for (const auto& p : v) {
    if (!p.allFinite()) throw InputError("polygon: a vertex is not finite");
    ref += p;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  ref /= static_cast<double>(n);
  double a2 = 0, cx = 0, cy = 0, ixx = 0, iyy = 0;  // 2A, 6A C, 12 I_xx, 12 I_yy (all signed)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2> p = v[i] - ref, q = v[(i + 1) % n] - ref;
    const double c = p.x() * q.y() - q.x() * p.y();
    a2 += c;
    cx += (p.x() + q.x()) * c;
    cy += (p.y() + q.y()) * c;
    ixx += (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) * c;
    iyy += (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) * c;
  }
  const double ext = (hi - lo).maxCoeff();
  if (!(std::abs(a2) > 1e-12 * ext * ext)) throw InputError("polygon: the polygon has zero area");
  const Vec<2> c_rel(cx / (3.0 * a2), cy / (3.0 * a2));      // 6A = 3 (2A)
  const double jo_over_a = (ixx + iyy) / (6.0 * a2);         // (sum/12) / (2A/2)
  MassProperties<2> p;
  p.volume = 0.5 * std::abs(a2);
  p.mass = resolve(m, p.volume, "polygon").mass;
  p.com = ref + c_rel;
  p.inertia = p.mass * (jo_over_a - c_rel.squaredNorm());
  return p;
}

template <int D>
MassProperties<D> particle_mass_properties(const Vec<D>* pos, const double* mass, std::size_t n,
                                           double dp) {
  if (n == 0) throw InputError("rigid body: no particles");
  if (!(dp >= 0)) throw InputError("rigid body: dp must be >= 0");
  MassProperties<D> p;
  Vec<D> mx = Vec<D>::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    p.mass += mass[i];
    mx += mass[i] * pos[i];
  }
  if (!(p.mass > 0)) throw InputError("rigid body: the particle masses sum to <= 0");
  p.com = mx / p.mass;
  // Own inertia of a dp^D cell per unit mass, on the diagonal (2D: the polar moment).
  const double self = dp * dp / 6.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> r = pos[i] - p.com;
    if constexpr (D == 2) {
      p.inertia += mass[i] * (r.squaredNorm() + self);
    } else {
      p.inertia += mass[i] * ((r.squaredNorm() + self) * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
  }
  p.volume = static_cast<double>(n) * std::pow(dp, D);
  return p;
}

template MassProperties<2> box_mass_properties<2>(const Vec<2>&, const Vec<2>&, const MassSpec&);
template MassProperties<3> box_mass_properties<3>(const Vec<3>&, const Vec<3>&, const MassSpec&);
template MassProperties<2> ball_mass_properties<2>(const Vec<2>&, double, const MassSpec&);
template MassProperties<3> ball_mass_properties<3>(const Vec<3>&, double, const MassSpec&);
template MassProperties<2> particle_mass_properties<2>(const Vec<2>*, const double*, std::size_t, double);
template MassProperties<3> particle_mass_properties<3>(const Vec<3>*, const double*, std::size_t, double);

}  // namespace talus::rigid
