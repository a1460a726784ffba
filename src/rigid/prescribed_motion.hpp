// Prescribed rigid-body motion: the state of a driven body at any time, in closed form, from
// its BodyMotion (core/rigid_body_def.hpp) and where the case put it at t = 0. Pure functions.
//
// Each segment starts from the state the previous one ended in:
//   rect   V = const, Omega = 0:                 x = x_s + V tau
//   rot    Omega = const about a fixed point c:  x = c + R(Omega tau) (x_s - c), orientation
//          R(Omega tau) q_s, V = Omega x (x - c), A = Omega x (Omega x (x - c))
//   table  V and (2D) Omega linear between rows: x and theta are the exact integrals, A and
//          alpha the slopes of the current interval (a table spins the body about its centre)
// with tau the time since the segment's start. A velocity step between segments is an
// impulse; A is the acceleration inside a segment.
#pragma once
#include "core/rigid_body_def.hpp"
#include "rigid/rigid_motion.hpp"

namespace talus::rigid {

template <int D>
struct Kinematics {
  bool driven = false;  // false: after a released motion, the body moves under its loads
  Vec<D> x = Vec<D>::Zero(), v = Vec<D>::Zero(), a = Vec<D>::Zero();
  Orientation<D> orientation = RigidTypes<D>::identity();
  Angular<D> omega = RigidTypes<D>::zero(), alpha = RigidTypes<D>::zero();
};

// The state at time t of a body that sat at (x0, q0) at t = 0. After a released motion the
// returned state is the one the motion ended in, with driven = false.
template <int D>
Kinematics<D> prescribed_state(const BodyMotion& m, const Vec<D>& x0, const Orientation<D>& q0,
                               double t);

}  // namespace talus::rigid
