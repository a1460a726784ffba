// Prescribed rigid-body motion; the equations are in prescribed_motion.hpp.
#include "rigid/prescribed_motion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace talus::rigid {

namespace {

// Angular velocity of a segment as the dimension's type (2D: the z component).
template <int D>
Angular<D> angular_of(const Eigen::Vector3d& w) {
  if constexpr (D == 2)
    return w[2];
  else
    return w;
}

// The rotation by Omega tau as an orientation increment and as a matrix.
inline double turn(double omega, double tau) { return omega * tau; }
inline Eigen::Quaterniond turn(const Vec<3>& omega, double tau) {
  const double n = omega.norm();
  if (n == 0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(n * tau, omega / n));
}
inline double compose(double turn, double q) { return turn + q; }
inline Eigen::Quaterniond compose(const Eigen::Quaterniond& turn, const Eigen::Quaterniond& q) {
  return (turn * q).normalized();
}
inline Eigen::Matrix2d matrix_of(double turn) { return rotation_matrix(turn); }
inline Eigen::Matrix3d matrix_of(const Eigen::Quaterniond& turn) { return rotation_matrix(turn); }

// The state at tau into segment s, which starts at (xs, qs).
template <int D>
Kinematics<D> in_segment(const MotionSegment& s, const Vec<D>& xs, const Orientation<D>& qs,
                         double tau) {
  Kinematics<D> k;
  k.driven = true;
  switch (s.kind) {
    case MotionSegment::Kind::Rect:
      k.v = s.vel.head<D>();
      k.x = xs + tau * k.v;
      k.orientation = qs;
      break;
    case MotionSegment::Kind::Rot: {
      const Vec<D> c = s.has_center ? Vec<D>(s.center.head<D>()) : xs;
      const Angular<D> w = angular_of<D>(s.omega);
      const auto dq = turn(w, tau);
      const Vec<D> r = matrix_of(dq) * (xs - c);
      k.x = c + r;
      k.orientation = compose(dq, qs);
      k.omega = w;
      k.v = cross_omega(w, r);
      k.a = cross_omega(w, k.v);
      break;
    }
    case MotionSegment::Kind::Table: {
      const auto& T = s.times;
      Vec<D> x = xs;
      double theta = 0;
      std::size_t i = 0;
      // Whole intervals before tau, each integrated exactly (trapezoid of a linear velocity).
      while (i + 2 < T.size() && T[i + 1] <= tau) {
        const double h = T[i + 1] - T[i];
        x += 0.5 * h * Vec<D>((s.table_vel[i] + s.table_vel[i + 1]).head<D>());
        theta += 0.5 * h * (s.table_omega[i] + s.table_omega[i + 1]);
        ++i;
      }
      const double h = T[i + 1] - T[i];
      const double u = std::clamp(tau - T[i], 0.0, h);
      const Vec<D> v0 = s.table_vel[i].head<D>(), v1 = s.table_vel[i + 1].head<D>();
      const double w0 = s.table_omega[i], w1 = s.table_omega[i + 1];
      k.a = (v1 - v0) / h;
      k.v = v0 + u * k.a;
      k.x = x + u * v0 + 0.5 * u * u * k.a;
      const double alpha = (w1 - w0) / h;
      theta += u * w0 + 0.5 * u * u * alpha;
      if constexpr (D == 2) {
        k.orientation = qs + theta;
        k.omega = w0 + u * alpha;
        k.alpha = alpha;
      } else {
        k.orientation = qs;  // the reader allows no angular columns in 3D tables
      }
      break;
    }
  }
  return k;
}

}  // namespace

template <int D>
Kinematics<D> prescribed_state(const BodyMotion& m, const Vec<D>& x0, const Orientation<D>& q0,
                               double t) {
  Kinematics<D> k;
  k.driven = true;
  k.x = x0;
  k.orientation = q0;
  if (t <= m.start) return k;  // held where the case put it
  double ts = m.start;
  for (const MotionSegment& s : m.segments) {
    if (t <= ts + s.duration) return in_segment<D>(s, k.x, k.orientation, t - ts);
    const Kinematics<D> end = in_segment<D>(s, k.x, k.orientation, s.duration);
    k.x = end.x;
    k.orientation = end.orientation;
    k.v = end.v;
    k.omega = end.omega;
    ts += s.duration;
  }
  // After the last segment: held at rest, or released with the velocity it ended with.
  if (m.release) {
    k.driven = false;
  } else {
    k.v = Vec<D>::Zero();
    k.omega = RigidTypes<D>::zero();
  }
  k.a = Vec<D>::Zero();
  k.alpha = RigidTypes<D>::zero();
  return k;
}

template Kinematics<2> prescribed_state<2>(const BodyMotion&, const Vec<2>&, const Orientation<2>&, double);
template Kinematics<3> prescribed_state<3>(const BodyMotion&, const Vec<3>&, const Orientation<3>&, double);

}  // namespace talus::rigid
