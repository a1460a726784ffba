#include "rigid/rigid_motion.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"

namespace talus::rigid {

namespace {

// exp of a rotation vector w (body or world, as the caller composes it): the unit quaternion
// of the rotation by |w| about w / |w|.
Eigen::Quaterniond quat_exp(const Eigen::Vector3d& w) {
  const double t = w.norm();
  // sin(t/2)/t, by its Taylor series where the quotient would lose digits.
  const double k = t < 1e-4 ? 0.5 - t * t / 48.0 : std::sin(0.5 * t) / t;
  return Eigen::Quaterniond(std::cos(0.5 * t), k * w.x(), k * w.y(), k * w.z());
}

// The principal moments of a 3D body-frame inertia, which the integrator requires diagonal.
Eigen::Vector3d principal_moments(const Eigen::Matrix3d& I) {
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2)) +
                     std::abs(I(1, 0)) + std::abs(I(2, 0)) + std::abs(I(2, 1));
  if (!(off <= 1e-12 * I.trace()))
    throw std::invalid_argument(
        "rigid body: the body-frame inertia must be diagonal (build the body with make_rigid_body)");
  return I.diagonal();
}

}  // namespace

Eigen::Matrix2d rotation_matrix(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

// The homogeneous form R = (1/|q|^2) (...) is a rotation for any non-zero q, so the round-off
// left in |q| after normalisation does not scale vectors; with q.normalized().toRotationMatrix()
// the round trip omega -> pi -> omega of every step made |L| drift 5x faster (8e-16 a step).
Eigen::Matrix3d rotation_matrix(const Eigen::Quaterniond& q) {
  const double s = 2.0 / q.squaredNorm(), w = q.w(), x = q.x(), y = q.y(), z = q.z();
  Eigen::Matrix3d R;
  R << 1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y),
       s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x),
       s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y);
  return R;
}

template <int D>
RigidBody<D> make_rigid_body(const MassProperties<D>& mp, const Vec<D>& v, const Angular<D>& omega) {
  if (!(mp.mass > 0)) throw InputError("rigid body: mass must be > 0");
  RigidBody<D> b;
  b.x = mp.com;
  b.v = v;
  b.omega = omega;
  b.mass = mp.mass;
  if constexpr (D == 2) {
    if (!(mp.inertia > 0)) throw InputError("rigid body: moment of inertia must be > 0");
    b.orientation = 0.0;
    b.inertia = mp.inertia;
  } else {
    const Eigen::Matrix3d& I = mp.inertia;
    if (!I.allFinite() || !((I - I.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * I.trace()))
      throw InputError("rigid body: the inertia tensor must be finite and symmetric");
    Eigen::Matrix3d P = Eigen::Matrix3d::Identity();  // principal -> world
    Eigen::Vector3d moments = I.diagonal();
    const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
    if (off > 1e-14 * I.trace()) {  // already diagonal: keep the world axes
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (I + I.transpose()));
      P = es.eigenvectors();
      if (P.determinant() < 0) P.col(2) *= -1.0;  // a rotation, not a reflection
      moments = es.eigenvalues();
    }
    if (!(moments.minCoeff() > 0))
      throw InputError("rigid body: the inertia tensor must be positive definite");
    b.orientation = Eigen::Quaterniond(P).normalized();
    b.inertia = moments.asDiagonal();
  }
  return b;
}

template <int D>
void body_points_to_world(const RigidBody<D>& b, const Vec<D>* offsets, std::size_t n, Vec<D>* pos,
                          Vec<D>* vel) {
  const Mat<D> R = rotation_matrix(b.orientation);
#pragma omp parallel for schedule(static) if (n > 20000)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> r = R * offsets[i];
    pos[i] = b.x + r;
    if (vel) vel[i] = point_velocity(b, r);
  }
}

template <int D>
void world_points_to_body(const RigidBody<D>& b, const Vec<D>* pos, std::size_t n, Vec<D>* offsets) {
  const Mat<D> Rt = rotation_matrix(b.orientation).transpose();
  for (std::size_t i = 0; i < n; ++i) offsets[i] = Rt * (pos[i] - b.x);
}

template <int D>
RigidLoads<D> sum_loads(const RigidBody<D>& b, const Vec<D>* pos, const Vec<D>* force, std::size_t n) {
  RigidLoads<D> L;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<D> r = pos[i] - b.x;
    L.force += force[i];
    if constexpr (D == 2) {
      L.torque += r.x() * force[i].y() - r.y() * force[i].x();
    } else {
      L.torque += r.cross(force[i]);
    }
  }
  return L;
}

template <int D>
Angular<D> angular_momentum(const RigidBody<D>& b) {
  if constexpr (D == 2) {
    return b.inertia * b.omega;
  } else {
    const Eigen::Matrix3d R = rotation_matrix(b.orientation);
    return R * (b.inertia * (R.transpose() * b.omega));
  }
}

template <int D>
double kinetic_energy(const RigidBody<D>& b) {
  if constexpr (D == 2) {
    return 0.5 * b.mass * b.v.squaredNorm() + 0.5 * b.inertia * b.omega * b.omega;
  } else {
    return 0.5 * b.mass * b.v.squaredNorm() + 0.5 * b.omega.dot(angular_momentum(b));
  }
}

void free_rotation(Eigen::Quaterniond& q, Eigen::Vector3d& pi, const Eigen::Vector3d& I, double h) {
  // a: the axis of the middle moment; b, c: the other two (see the header for the split).
  int ax[3] = {0, 1, 2};
  std::sort(ax, ax + 3, [&](int i, int j) { return I[i] < I[j]; });
  const int a = ax[1], b = ax[0], c = ax[2];
  const double inv_a = 1.0 / I[a];
  // |pi|^2 / (2 I_a): turn the body about pi (body frame) by h |pi| / I_a; pi is unchanged.
  q = q * quat_exp((h * inv_a) * pi);
  // pi_k^2 (1/I_k - 1/I_a) / 2 over s: turn the body about e_k by phi, pi by -phi about e_k.
  auto axis_flow = [&](int k, double s) {
    const double phi = pi[k] * s * (1.0 / I[k] - inv_a);
    if (phi == 0.0) return;  // a principal spin or a symmetric body: nothing to do, exactly
    const double ch = std::cos(0.5 * phi), sh = std::sin(0.5 * phi);
    Eigen::Quaterniond dq(ch, 0, 0, 0);
    dq.vec()[k] = sh;
    q = q * dq;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double cp = std::cos(phi), sp = std::sin(phi), pi_i = pi[i], pi_j = pi[j];
    pi[i] = cp * pi_i + sp * pi_j;
    pi[j] = -sp * pi_i + cp * pi_j;
  };
  axis_flow(b, 0.5 * h);
  axis_flow(c, h);
  axis_flow(b, 0.5 * h);
  q.normalize();
}

namespace {

// The first drift of a step: q <- Phi_h(q, L) for the body turning at omega (world); returns
// the body-frame angular momentum after it, R(q_new)^T L.
Eigen::Vector3d half_drift(Eigen::Quaterniond& q, const Eigen::Vector3d& omega, const Eigen::Vector3d& I,
                           double h) {
  Eigen::Vector3d pi = I.cwiseProduct(rotation_matrix(q).transpose() * omega);
  free_rotation(q, pi, I, h);
  return pi;
}

}  // namespace

template <int D>
void rigid_predict(RigidBody<D>& b, RigidBody<D>& start, const RigidLoads<D>& loads_n, double dt) {
  const double hdt = 0.5 * dt;
  start = b;
  b.x += hdt * b.v;
  b.v += (hdt / b.mass) * loads_n.force;
  if constexpr (D == 2) {
    b.orientation += hdt * b.omega;
    b.omega += (hdt / b.inertia) * loads_n.torque;
  } else {
    const Eigen::Vector3d I = principal_moments(b.inertia);
    Eigen::Vector3d pi = half_drift(b.orientation, b.omega, I, hdt);  // q', pi = R'^T L^n
    const Eigen::Matrix3d Rp = rotation_matrix(b.orientation);
    pi += hdt * (Rp.transpose() * loads_n.torque);                   // R'^T L'
    b.omega = Rp * pi.cwiseQuotient(I);
  }
}

template <int D>
void rigid_correct(RigidBody<D>& b, const RigidBody<D>& start, const RigidLoads<D>& loads_half,
                   double dt) {
  const double hdt = 0.5 * dt;
  const Vec<D> v_new = start.v + (dt / start.mass) * loads_half.force;
  b.x = start.x + hdt * (start.v + v_new);
  b.v = v_new;
  if constexpr (D == 2) {
    const double w_new = start.omega + (dt / start.inertia) * loads_half.torque;
    b.orientation = start.orientation + hdt * (start.omega + w_new);
    b.omega = w_new;
  } else {
    // Redo the predictor's first drift from the saved state (bitwise the same q' and R'^T L^n),
    // so that the corrector needs nothing but `start` and the loads, and L never goes through
    // world coordinates and back (fewer round-off round trips).
    const Eigen::Vector3d I = principal_moments(start.inertia);
    Eigen::Quaterniond q = start.orientation;
    Eigen::Vector3d pi = half_drift(q, start.omega, I, hdt);                  // q', R'^T L^n
    pi += dt * (rotation_matrix(q).transpose() * loads_half.torque);          // R'^T L^{n+1}
    free_rotation(q, pi, I, hdt);                                             // q^{n+1}, pi^{n+1}
    b.orientation = q;
    b.omega = rotation_matrix(q) * pi.cwiseQuotient(I);
  }
}

template RigidBody<2> make_rigid_body<2>(const MassProperties<2>&, const Vec<2>&, const double&);
template RigidBody<3> make_rigid_body<3>(const MassProperties<3>&, const Vec<3>&, const Eigen::Vector3d&);
template void body_points_to_world<2>(const RigidBody<2>&, const Vec<2>*, std::size_t, Vec<2>*, Vec<2>*);
template void body_points_to_world<3>(const RigidBody<3>&, const Vec<3>*, std::size_t, Vec<3>*, Vec<3>*);
template void world_points_to_body<2>(const RigidBody<2>&, const Vec<2>*, std::size_t, Vec<2>*);
template void world_points_to_body<3>(const RigidBody<3>&, const Vec<3>*, std::size_t, Vec<3>*);
template RigidLoads<2> sum_loads<2>(const RigidBody<2>&, const Vec<2>*, const Vec<2>*, std::size_t);
template RigidLoads<3> sum_loads<3>(const RigidBody<3>&, const Vec<3>*, const Vec<3>*, std::size_t);
template Angular<2> angular_momentum<2>(const RigidBody<2>&);
template Angular<3> angular_momentum<3>(const RigidBody<3>&);
template double kinetic_energy<2>(const RigidBody<2>&);
template double kinetic_energy<3>(const RigidBody<3>&);
template void rigid_predict<2>(RigidBody<2>&, RigidBody<2>&, const RigidLoads<2>&, double);
template void rigid_predict<3>(RigidBody<3>&, RigidBody<3>&, const RigidLoads<3>&, double);
template void rigid_correct<2>(RigidBody<2>&, const RigidBody<2>&, const RigidLoads<2>&, double);
template void rigid_correct<3>(RigidBody<3>&, const RigidBody<3>&, const RigidLoads<3>&, double);

}  // namespace talus::rigid
