// Rigid-body state, kinematics and time integration for 2D and 3D bodies. Pure functions:
// the rigid/bodies module will sum the soil's reactions on
// a body's surface particles into RigidLoads, step the body with rigid_predict/rigid_correct
// beside the core's symplectic_predict/symplectic_correct, and move the particles with
// body_points_to_world.
//
// Frames. The body frame is fixed to the body with its origin at the centre of mass; a point
// with body-frame offset r_b sits at x + R r_b, R = rotation_matrix(orientation).
//   2D: orientation = angle theta (rad, counter-clockwise about +z), omega = d theta / dt,
//       inertia = scalar moment about z through the centre (per metre of depth, like mass and
//       force).
//   3D: orientation = unit quaternion q (body -> world), omega = angular velocity in the world
//       frame, inertia = body-frame tensor, which must be diagonal: the body frame is the
//       principal frame (make_rigid_body<3> finds it from a world-frame tensor).
//
// Time integration: the scheme of src/core/integrator.hpp (position Verlet with a half-step
// predictor; Leimkuhler et al. 1996; DualSPHysics, Dominguez et al. 2022, Eqs. 30-32) applied
// to the body as a whole, drift(dt/2) - kick(dt) - drift(dt/2):
//   predictor (loads F^n, T^n at the start of the step; the predicted velocities only feed the
//   force evaluation at the half step, exactly as v' in the core):
//     x'  = x^n + dt/2 V^n,                V'  = V^n + dt/2 F^n / M
//     2D  theta' = theta^n + dt/2 omega^n,  omega' = omega^n + dt/2 T^n / I
//     3D  q' = Phi_{dt/2}(q^n, L^n),        L' = L^n + dt/2 T^n,  omega' = R' I^-1 R'^T L'
//   corrector (loads F', T' evaluated on the predicted state):
//     V^{n+1} = V^n + dt F'/M,              x^{n+1} = x^n + dt/2 (V^n + V^{n+1})
//     2D  omega^{n+1} = omega^n + dt T'/I,  theta^{n+1} = theta^n + dt/2 (omega^n + omega^{n+1})
//     3D  L^{n+1} = L^n + dt T',            (q^{n+1}, L^{n+1}) = Phi_{dt/2}(q', L^{n+1})
// where L = R I R^T omega is the angular momentum about the centre (world frame) and Phi_h is
// the torque-free rotation over h (free_rotation below). The position update uses the mean of
// the old and new velocities: x^{n+1} = x^n + dt V^n + dt^2/2 F'/M. This is second order in x,
// V, theta, omega, q and L, symplectic and time reversible for position-dependent loads; it is
// exact (to round-off, for any sequence of step sizes) for constant force in 2D and 3D and for
// constant torque in 2D. DualSPHysics' rigid update (x^{n+1} = x^n + dt V^{n+1}, first order)
// is what its users report as wrong trajectories; it is not used here.
//
// The 3D drift Phi_h is a splitting of the free rigid body (Dullweber, Leimkuhler & McLachlan,
// J. Chem. Phys. 107 (1997) 5840, with the symmetric split of Touma & Wisdom 1994 / Fasso,
// J. Comput. Phys. 189 (2003) 527): with principal moments I_a (the middle one), I_b, I_c,
//   T = |pi|^2 / (2 I_a)  +  pi_b^2 (1/I_b - 1/I_a) / 2  +  pi_c^2 (1/I_c - 1/I_a) / 2,
// pi = R^T L the body-frame angular momentum. Each term's flow is an exact rotation: the first
// turns the body about pi by h |pi| / I_a (pi fixed), the others about the body axis e_k by
// phi = pi_k h (1/I_k - 1/I_a) while pi turns by -phi about e_k. The drift is the symmetric
// composition first(h) B_b(h/2) B_c(h) B_b(h/2) (the first term is a Casimir and commutes with
// the rest), so it is second order, symplectic and reversible, keeps L (world) and |pi|
// exactly, keeps the energy error bounded (no drift), and is exact for a spherical or
// axisymmetric body and for a spin about any principal axis. The gyroscopic term
// omega x I omega of Euler's equations is in these rotations of pi; it is never evaluated
// explicitly (an explicit midpoint rule on Euler's equations would also be second order, but
// it is not symplectic, so nothing bounds its energy error over a long run). Round-off: the
// state carries omega, not L, so each step converts omega -> pi -> omega once; |L| then drifts
// by about 1e-16 of itself per step (7.5e-12 over 100,000 torque-free steps).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>

#include "core/vec.hpp"
#include "rigid/mass_properties.hpp"

namespace talus::rigid {

template <int D>
struct RigidTypes;
template <>
struct RigidTypes<2> {
  using Orientation = double;  // theta (rad)
  using Angular = double;      // omega, torque, angular momentum: the z component
  static Orientation identity() { return 0.0; }
  static Angular zero() { return 0.0; }
};
template <>
struct RigidTypes<3> {
  using Orientation = Eigen::Quaterniond;
  using Angular = Eigen::Vector3d;
  static Orientation identity() { return Eigen::Quaterniond::Identity(); }
  static Angular zero() { return Eigen::Vector3d::Zero(); }
};
template <int D>
using Orientation = typename RigidTypes<D>::Orientation;
template <int D>
using Angular = typename RigidTypes<D>::Angular;
template <int D>
using Mat = Eigen::Matrix<double, D, D>;

template <int D>
struct RigidBody {
  Vec<D> x = Vec<D>::Zero();                           // centre of mass, world (m)
  Vec<D> v = Vec<D>::Zero();                           // velocity of the centre (m/s)
  Orientation<D> orientation = RigidTypes<D>::identity();  // body -> world
  Angular<D> omega = RigidTypes<D>::zero();            // angular velocity, world frame (rad/s)
  double mass = 0;                                     // kg (2D: kg/m)
  Inertia<D> inertia = InertiaOf<D>::zero();           // about the centre, body frame (diagonal in 3D)
};

// Force and torque about the centre of mass, world frame (2D: per metre of depth).
template <int D>
struct RigidLoads {
  Vec<D> force = Vec<D>::Zero();
  Angular<D> torque = RigidTypes<D>::zero();
};

// A body at rest-frame orientation from its mass properties, with velocity v and angular
// velocity omega (world). 2D: theta = 0, the body frame is the world frame. 3D: the body frame
// is the principal frame of mp.inertia (the world axes when mp.inertia is already diagonal),
// so orientation = the rotation from principal to world axes and inertia = diag(principal
// moments). Throws InputError unless mass > 0 and the inertia is positive definite.
template <int D>
RigidBody<D> make_rigid_body(const MassProperties<D>& mp, const Vec<D>& v = Vec<D>::Zero(),
                             const Angular<D>& omega = RigidTypes<D>::zero());

// R such that world = R body. The quaternion form is homogeneous (a rotation for any q != 0).
Eigen::Matrix2d rotation_matrix(double theta);
Eigen::Matrix3d rotation_matrix(const Eigen::Quaterniond& q);

// omega x r: in 2D omega is about +z, so omega x r = omega (-r_y, r_x).
inline Vec<2> cross_omega(double omega, const Vec<2>& r) { return Vec<2>(-omega * r.y(), omega * r.x()); }
inline Vec<3> cross_omega(const Vec<3>& omega, const Vec<3>& r) { return omega.cross(r); }

// Velocity of the body point at world-frame offset r from the centre: v = V + Omega x r.
template <int D>
inline Vec<D> point_velocity(const RigidBody<D>& b, const Vec<D>& r) {
  return b.v + cross_omega(b.omega, r);
}

// World positions (and, when vel is not null, velocities) of n body points from their
// body-frame offsets: pos_i = x + R r_i, vel_i = V + Omega x (R r_i).
template <int D>
void body_points_to_world(const RigidBody<D>& b, const Vec<D>* offsets, std::size_t n, Vec<D>* pos,
                          Vec<D>* vel = nullptr);

// The inverse: body-frame offsets r_i = R^T (pos_i - x), for a body's particles at t = 0.
template <int D>
void world_points_to_body(const RigidBody<D>& b, const Vec<D>* pos, std::size_t n, Vec<D>* offsets);

// Total force and torque about the centre of point forces f_i acting at world points pos_i:
// F = sum f_i, T = sum (pos_i - x) x f_i (2D: the z component).
template <int D>
RigidLoads<D> sum_loads(const RigidBody<D>& b, const Vec<D>* pos, const Vec<D>* force, std::size_t n);

// Angular momentum about the centre, world frame: 2D I omega, 3D R I R^T omega.
template <int D>
Angular<D> angular_momentum(const RigidBody<D>& b);

// Kinetic energy 1/2 M |V|^2 + 1/2 omega . L (2D: per metre of depth).
template <int D>
double kinetic_energy(const RigidBody<D>& b);

// Torque-free rotation over h (the drift Phi_h of the header comment), in place: q (body ->
// world) and pi, the body-frame angular momentum, with principal moments I (body axes).
// q is normalised on return.
void free_rotation(Eigen::Quaterniond& q, Eigen::Vector3d& pi, const Eigen::Vector3d& I, double h);

// Predictor of the step dt: saves the state into `start`, then moves b to the half step with
// the loads at t^n. Forces are then evaluated on b (its velocities are the predicted ones).
template <int D>
void rigid_predict(RigidBody<D>& b, RigidBody<D>& start, const RigidLoads<D>& loads_n, double dt);

// Corrector of the same step: b becomes the state at t^{n+1}, computed from `start` (the state
// rigid_predict saved) and loads_half (the loads evaluated on the predicted state) alone; the
// 3D corrector redoes the predictor's first drift rather than reading it back from b.
template <int D>
void rigid_correct(RigidBody<D>& b, const RigidBody<D>& start, const RigidLoads<D>& loads_half,
                   double dt);

}  // namespace talus::rigid
