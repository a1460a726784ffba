// Elastic-perfectly-plastic Drucker-Prager soil (Bui, Fukagawa, Sako & Ohno 2008, as restated in
// the seed paper, Eqs. 4-12, read with its slips as docs/paper.md lists them; equation numbers
// below are the seed paper's) as pure functions:
// cone constants, invariants, the Jaumann stress rate, Bui's plastic rate form, and two return
// mappings. No SPH here; the soil module picks the pieces it needs.
//
// Conventions.
//   - Stress and strain rate are talus::Sym3 (xx, yy, zz, xy, yz, zx), tension positive (Bui 2008),
//     so the cone opens towards negative I1 and a stress-free particle sits at sigma = 0.
//   - Plane strain in x-y keeps sigma_zz: every invariant is taken of the full 3x3 tensor.
//   - Strain rate eps_dot = (L + L^T)/2 and spin omega = (L - L^T)/2 with L(a, b) = dv_a/dx_b,
//     Bui's rates  eps_dot^ab = (dv^a/dx^b + dv^b/dx^a)/2,  omega^ab = (dv^a/dx^b - dv^b/dx^a)/2.
//   - Yield  f = alpha_phi I1 + sqrt(J2) - k_c   (seed Eq. 7), plastic potential
//     g = alpha_psi I1 + sqrt(J2)               (seed Eq. 9), I1 = tr sigma, J2 = s:s/2.
//
// The two return mappings (return_map, mode selects):
//   DpReturnMode::BuiScaling (Bui 2008, "tension cracking" then "stress-scaling back"):
//     1. -alpha_phi I1 + k_c < 0, the trial lies beyond the apex               -> TensionApex:
//        shift the normal stresses by -(I1 - k_c/alpha_phi)/3 so that I1 = k_c/alpha_phi; the
//        scaling of step 2 then has r = 0, so both steps together land exactly on the apex;
//     2. else, f > 0                                                           -> Scaled:
//        scale the deviator by r = (-alpha_phi I1 + k_c)/sqrt(J2), I1 kept.
//     I1 is never changed by step 2, whatever psi is: this is a radial return of the deviator,
//     not a closest-point projection when psi != phi (notes soil-sph-practice.md 4.6).
//   DpReturnMode::Consistent (closest point in the energy norm, backward Euler on g):
//     the flow direction is constant along the return for DP, so it has a closed form,
//       dlambda = f_trial / (G + 9 K alpha_phi alpha_psi),
//       s = s_trial (1 - G dlambda / sqrt(J2_trial)),   I1 = I1_trial - 9 K alpha_psi dlambda,
//     i.e. sigma = sigma_trial - dlambda C:dg/dsigma                          -> ConeReturn;
//     when the deviator would change sign (G dlambda > sqrt(J2_trial)) the return ends at the
//     apex sigma = k_c/(3 alpha_phi) I                                        -> ApexReturn.
//     With psi = phi it is the associated closest-point projection; with psi = 0 the cone
//     branch keeps I1 (no plastic volume change).
//   Both modes return Elastic (trial unchanged) when f_trial <= 0. With alpha_phi = 0
//   (phi = 0, a von Mises cylinder of radius k_c) there is no apex and neither apex branch can
//   be taken, so nothing divides by alpha_phi.
//
// Plastic bookkeeping, the same for every branch:
//   deps_p = C^-1 : (sigma_trial - sigma) = (s_trial - s)/(2G) + (I1_trial - I1)/(9K) I,
//     the strain the correction removes from the elastic trial (exact for any return);
//   deps_eq = sqrt(2/3 deps_p : deps_p)   (full tensor, volumetric part included);
//   dlambda = (sqrt(J2_trial) - sqrt(J2))/G, the multiplier of g's deviatoric flow
//     (deps_p,dev = dlambda s/(2 sqrt J2)); on ConeReturn it equals the closed form above.
#pragma once
#include <Eigen/Core>
#include <string>

#include "core/sym_tensor.hpp"
#include "core/vec.hpp"

namespace talus::soil {

inline double deg_to_rad(double deg) { return deg * (3.14159265358979323846 / 180.0); }

// The tensor algebra (Sym3, Spin3, deviator, strain rate and spin) is core/sym_tensor.hpp.

// ---- Constants ------------------------------------------------------------------------------

// How the DP cone is fitted to Mohr-Coulomb (c, phi). A wrong fit changes the strength by about
// 15 % without any other symptom (notes soil-sph-practice.md 5, item 2), so the module logs
// dp_fit_name().
enum class DpFit {
  PlaneStrain,  // "plane-strain": seed Eq. 8/10, alpha = tan/sqrt(9 + 12 tan^2), k = 3c/sqrt(..)
  PlaneStrainFlow,  // "plane-strain-flow": Mohr-Coulomb in plane strain at the flow rule's psi
                    // (equals plane-strain when psi = phi; alpha = sin(phi)/3, k = c cos(phi)
                    // when psi = 0)
  Outer,        // "outer":  through the MC compression meridian, 3 - sin(phi)
  Inner,        // "inner":  through the MC extension meridian,   3 + sin(phi)
};
const char* dp_fit_name(DpFit fit);
DpFit dp_fit_from_name(const std::string& name);  // throws InputError on an unknown name

struct DpConstants {
  double alpha_phi = 0;  // friction coefficient of f
  double k_c = 0;        // cohesion term of f (Pa)
  double alpha_psi = 0;  // dilatancy coefficient of g
  DpFit fit = DpFit::PlaneStrain;
};

// c >= 0 (Pa); phi, psi in radians, in [0, pi/2). Throws InputError otherwise.
DpConstants dp_constants(double c, double phi, double psi, DpFit fit = DpFit::PlaneStrain);
// The same cone for tan(phi) = tan_phi (>= 0, finite) with the g cone's alpha_psi given: no
// trigonometric function and no checks, for a friction that changes per particle and step
// (soil/mu_i_friction.hpp). dp_constants(c, phi, psi, fit) is
// dp_constants_at_friction(c, tan(phi), dp_constants(...).alpha_psi, fit).
DpConstants dp_constants_at_friction(double c, double tan_phi, double alpha_psi, DpFit fit);

struct ElasticModuli {
  double K = 0;  // bulk modulus  E / (3 (1 - 2 nu))
  double G = 0;  // shear modulus E / (2 (1 + nu))
};
// E > 0, -1 < nu < 0.5. Throws InputError otherwise.
ElasticModuli elastic_moduli(double E, double nu);

// ---- Invariants and yield -------------------------------------------------------------------

inline double invariant_I1(const Sym3& s) { return s.trace(); }
double invariant_J2(const Sym3& s);  // s:s/2 of the full 3x3 deviator (sigma_zz included)
double yield_f(const Sym3& sigma, const DpConstants& dp);  // seed Eq. 7
// df/dsigma = alpha_phi I + s/(2 sqrt J2); the deviatoric part is dropped at sqrt(J2) = 0 (apex),
// where the cone has no unique normal.
Sym3 yield_gradient(const Sym3& sigma, const DpConstants& dp);

// ---- Rate form ------------------------------------------------------------------------------

// Jaumann rotation terms of seed Eq. 12, sigma^ag omega^bg + sigma^gb omega^ag, i.e.
// sigma omega^T + omega sigma = omega sigma - sigma omega: for a rigid spin (L = omega) this
// is d/dt (R sigma R^T) with dR/dt = omega R, so the stress turns with the material.
Sym3 jaumann_rotation(const Sym3& sigma, const Spin3& omega);

// Elastic part of seed Eq. 12 with its volumetric term read as a rate (docs/paper.md):
//   dsigma/dt = omega sigma - sigma omega + 2 G e_dot + K tr(eps_dot) I,   e_dot = dev(eps_dot).
Sym3 jaumann_elastic_rate(const Sym3& sigma, const Sym3& eps_dot, const Spin3& omega, double K,
                          double G);

struct DpRate {
  Sym3 dsigma_dt;
  double lambda_dot = 0;  // 0 when the rate is elastic
};
// Full seed Eq. 12 (Bui 2008 rate-form plasticity): the elastic rate minus
//   lambda_dot (3 alpha_psi K I + G s/sqrt(J2)),
// lambda_dot = (3 alpha_phi K tr(eps_dot) + (G/sqrt(J2)) s:eps_dot) / (9 alpha_phi alpha_psi K + G)
// (seed Eq. 11, its denominator as Bui 2008 has it, docs/paper.md), applied when the stress is on
// or outside the cone (f >= -1e-12 (k_c + |I1| + sqrt(J2)), so a stress just scaled back to the
// surface is not missed by round-off) and lambda_dot > 0. It makes df/dt = 0 to first order; the drift off the
// cone over a finite step is left to a return mapping (Bui applies BuiScaling after each step).
DpRate bui_plastic_rate(const Sym3& sigma, const Sym3& eps_dot, const Spin3& omega,
                        const DpConstants& dp, double K, double G);

// ---- Return mapping -------------------------------------------------------------------------

enum class DpReturnMode {
  BuiScaling,  // "bui-scaling": tension cracking + radial deviator scaling (Bui 2008)
  Consistent,  // "consistent":  closest point in the energy norm (non-associated DP, closed form)
};
const char* dp_return_mode_name(DpReturnMode mode);
DpReturnMode dp_return_mode_from_name(const std::string& name);  // throws InputError

enum class DpBranch {
  Elastic,      // "elastic":      f_trial <= 0, trial returned unchanged
  TensionApex,  // "tension-apex": BuiScaling, trial beyond the apex (-alpha_phi I1 + k_c < 0)
  Scaled,       // "scaled":       BuiScaling, deviator scaled back to the cone, I1 kept
  ConeReturn,   // "cone-return":  Consistent, smooth part of the cone
  ApexReturn,   // "apex-return":  Consistent, apex
};
const char* dp_branch_name(DpBranch branch);

struct DpReturn {
  Sym3 sigma;            // admissible stress, f(sigma) <= 0 up to round-off
  double dlambda = 0;    // deviatoric plastic multiplier increment (header comment)
  double deps_eq = 0;    // equivalent plastic strain increment sqrt(2/3 deps_p:deps_p)
  double f_trial = 0;    // yield function of the trial, for diagnostics
  DpBranch branch = DpBranch::Elastic;
};

DpReturn return_map(const Sym3& trial, const DpConstants& dp, double K, double G,
                    DpReturnMode mode = DpReturnMode::BuiScaling);

// Plastic strain increment C^-1 : (trial - sigma) for moduli K, G (header comment).
Sym3 plastic_strain_increment(const Sym3& trial, const Sym3& sigma, double K, double G);

}  // namespace talus::soil
