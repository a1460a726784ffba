// Mass, centre of mass and moment of inertia of a rigid body, exact for simple shapes and as
// particle sums. Pure functions, no SPH.
//
// Conventions.
//   - 2D is the x-y plane (plane strain): "volume" is the area (m^2), mass and moment of inertia
//     are per metre of depth (kg/m, kg m), the inertia is the scalar moment about the z axis
//     through the centre of mass, I = integral rho |x - c|^2 dA.
//   - 3D: the full 3x3 inertia tensor about the centre of mass, in the world axes,
//     I = integral rho (|r|^2 Id - r r^T) dV, r = x - c (positive definite; off-diagonal terms
//     are the negated products of inertia).
//   - Mass is given either as a density (kg/m^3) or as a total mass (kg, or kg/m in 2D); with a
//     total mass the density is mass / volume and every shape is homogeneous.
// Bad arguments (non-positive density or size, a degenerate polygon) throw talus::InputError,
// for the case reader to prefix with the file and element.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/vec.hpp"

namespace talus::rigid {

// Inertia<D>: double (moment about z through the centre) in 2D, Eigen::Matrix3d in 3D.
template <int D>
struct InertiaOf;
template <>
struct InertiaOf<2> {
  using type = double;
  static type zero() { return 0.0; }
};
template <>
struct InertiaOf<3> {
  using type = Eigen::Matrix3d;
  static type zero() { return Eigen::Matrix3d::Zero(); }
};
template <int D>
using Inertia = typename InertiaOf<D>::type;

template <int D>
struct MassProperties {
  // Area (2D) or volume (3D) of the shape. Particle sums with dp > 0 report n dp^D (the lattice
  // cells the particles stand for), with dp = 0 they report 0 (unknown).
  double volume = 0;
  double mass = 0;                        // kg (2D: kg per metre of depth)
  Vec<D> com = Vec<D>::Zero();            // centre of mass, world frame (m)
  Inertia<D> inertia = InertiaOf<D>::zero();  // about com (2D: kg m; 3D: kg m^2)
};

// How the mass of a homogeneous shape is given.
struct MassSpec {
  enum class Kind { Density, TotalMass };
  Kind kind = Kind::Density;
  double value = 0;  // kg/m^3 for Density; kg (2D: kg/m) for TotalMass
  static MassSpec density(double rho) { return {Kind::Density, rho}; }
  static MassSpec total_mass(double m) { return {Kind::TotalMass, m}; }
};

// Axis-aligned rectangle (2D) or box (3D) [lo, hi], sides a_k = hi_k - lo_k > 0:
//   2D  I = M (a_x^2 + a_y^2) / 12;   3D  I = M/12 diag(a_y^2 + a_z^2, a_z^2 + a_x^2, a_x^2 + a_y^2).
template <int D>
MassProperties<D> box_mass_properties(const Vec<D>& lo, const Vec<D>& hi, const MassSpec& m);

// Disc (2D) or sphere (3D) of radius R > 0:  2D  I = M R^2 / 2;  3D  I = (2/5) M R^2 Id.
template <int D>
MassProperties<D> ball_mass_properties(const Vec<D>& center, double radius, const MassSpec& m);

// Simple polygon (no self-intersection; not checked, as the case reader does not check it
// either), vertices in either orientation, at least 3, the last edge closing back to the first.
// Shoelace formulas (Green's theorem over the edges, e.g. P. Bourke, "Calculating the area and
// centroid of a polygon", 1988; second moments as in C. Steger, "On the calculation of
// arbitrary moments of polygons", TU Muenchen FGBV-96-05, 1996), with c_i = x_i y_{i+1} - x_{i+1} y_i:
//   A   = 1/2  sum c_i
//   C_x = 1/(6A) sum (x_i + x_{i+1}) c_i,        C_y = 1/(6A) sum (y_i + y_{i+1}) c_i
//   I_xx = int y^2 dA = 1/12 sum (y_i^2 + y_i y_{i+1} + y_{i+1}^2) c_i   (I_yy likewise in x)
//   J_o = I_xx + I_yy (polar, about the origin),   J_c = J_o - A |C|^2   (parallel axis).
// A, the sums and J_o all change sign with the orientation, so J_o / A and C do not: the result
// is orientation-free. The sums are taken about the vertex mean, not the origin, so that a
// polygon far from the origin loses no digits in J_o - A |C|^2.
MassProperties<2> polygon_mass_properties(const std::vector<Vec<2>>& vertices, const MassSpec& m);

// The same three quantities as sums over n particles of mass mass[i] at pos[i]:
//   M = sum m_i,  c = sum m_i x_i / M,
//   2D  I = sum m_i |x_i - c|^2,     3D  I = sum m_i (|r_i|^2 Id - r_i r_i^T),  r_i = x_i - c,
// taken in two passes (c first, then I about c) so that nothing cancels.
// dp > 0 adds each particle's own inertia as a homogeneous square (2D: m dp^2 / 6, the polar
// moment of a dp x dp square) or cube (3D: m dp^2 / 6 on the diagonal) of side dp centred on
// it; dp = 0 treats the particles as point masses. The square/cube is the choice because it is
// the cell each lattice particle stands for (the generator puts particles at (i + 1/2) dp, one
// per dp^D cell): by the parallel-axis theorem the sum with the cell term is then the exact
// inertia of the union of the cells, so a lattice-aligned box or L-shape is reproduced to
// round-off, and a curved shape keeps only its staircase error at the boundary (relative RMS
// error of order dp^1.5 in 2D, dp^2 in 3D, tests/unit/test_rigid_body.cpp). Point masses add a
// systematic bias of -M dp^2 / 6 (2D; 3D: on each diagonal entry), a second-order error that
// the cell term removes exactly; a round self term (a disc or ball of the cell's volume) would
// leave part of it.
template <int D>
MassProperties<D> particle_mass_properties(const Vec<D>* pos, const double* mass, std::size_t n,
                                           double dp = 0);

}  // namespace talus::rigid
