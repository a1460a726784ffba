// Drucker-Prager soil law; the equations and conventions are in drucker_prager.hpp.
#include "soil/drucker_prager.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace talus::soil {

// ---- Constants ------------------------------------------------------------------------------

const char* dp_fit_name(DpFit fit) {
  switch (fit) {
    case DpFit::PlaneStrain: return "plane-strain";
    case DpFit::PlaneStrainFlow: return "plane-strain-flow";
    case DpFit::Outer: return "outer";
    case DpFit::Inner: return "inner";
  }
  return "?";
}

DpFit dp_fit_from_name(const std::string& name) {
  for (DpFit f : {DpFit::PlaneStrain, DpFit::PlaneStrainFlow, DpFit::Outer, DpFit::Inner})
    if (name == dp_fit_name(f)) return f;
  throw InputError("unknown Drucker-Prager fit '" + name +
                   "', expected plane-strain, plane-strain-flow, outer or inner");
}

namespace {

// The cone's coefficients from t = tan(a), the tangent of the angle: sin(a) = t / sqrt(1 + t^2)
// and cos(a) = 1 / sqrt(1 + t^2), so that the mu(I) friction (mu = tan(phi)) needs no
// trigonometric function per particle (soil/mu_i_friction.hpp).

// Friction-type coefficient of the cone for tan(a) = t (a: phi for f, psi for g).
double cone_alpha_t(double t, DpFit fit) {
  switch (fit) {
    case DpFit::PlaneStrain:
    case DpFit::PlaneStrainFlow:  // for g; f below
      // Seed Eq. 8 and 10 (Bui 2008): the cone that gives Mohr-Coulomb's collapse load in
      // plane strain under associated flow (no plastic strain along z).
      return t / std::sqrt(9.0 + 12.0 * t * t);
    case DpFit::Outer:
    case DpFit::Inner: {
      const double s = t / std::sqrt(1.0 + t * t);
      return 2.0 * s / (std::sqrt(3.0) * (fit == DpFit::Outer ? 3.0 - s : 3.0 + s));
    }
  }
  return 0.0;
}

// Cohesion term k_c of the cone for cohesion c and tan(phi) = t.
double cone_k_t(double c, double t, DpFit fit) {
  switch (fit) {
    case DpFit::PlaneStrain:
    case DpFit::PlaneStrainFlow:  // not used (plane_strain_flow_t)
      return 3.0 * c / std::sqrt(9.0 + 12.0 * t * t);  // seed Eq. 8
    case DpFit::Outer:
    case DpFit::Inner: {
      const double r = std::sqrt(1.0 + t * t), s = t / r;
      return 6.0 * c / r / (std::sqrt(3.0) * (fit == DpFit::Outer ? 3.0 - s : 3.0 + s));
    }
  }
  return 0.0;
}

// Plane strain with the flow rule's dilatancy: in steady plastic flow the plastic strain along
// z vanishes, dg/dsigma_zz = alpha_psi + s_zz / (2 sqrt J2) = 0, so s_zz = -2 alpha_psi sqrt J2.
// With the in-plane radius q = (s1 - s3)/2 and centre m this gives sqrt J2 = q / sqrt(1 -
// 3 alpha_psi^2) and I1 = 3 m - 3 alpha_psi sqrt J2, and f = 0 becomes
//   q (1 - 3 alpha_phi alpha_psi) / sqrt(1 - 3 alpha_psi^2) + 3 alpha_phi m = k_c.
// Mohr-Coulomb is q + m sin(phi) = c cos(phi) (tension positive), so with
// A = (1 - 3 alpha_phi alpha_psi) / sqrt(1 - 3 alpha_psi^2):
//   alpha_phi = sin(phi) / (3 (sqrt(1 - 3 alpha_psi^2) + alpha_psi sin(phi))),  k_c = A c cos(phi).
// psi = phi gives seed Eq. 8 again; psi = 0 gives alpha_phi = sin(phi)/3, k_c = c cos(phi).
// Here with tan(phi) = t and the g cone's ap = alpha_psi.
DpConstants plane_strain_flow_t(double c, double t, double ap) {
  const double root = std::sqrt(1.0 - 3.0 * ap * ap);
  const double r = std::sqrt(1.0 + t * t), sin_phi = t / r;
  const double a = sin_phi / (3.0 * (root + ap * sin_phi));
  const double A = (1.0 - 3.0 * a * ap) / root;
  return DpConstants{a, A * c / r, ap, DpFit::PlaneStrainFlow};
}

void require_angle(double a, const char* what) {
  const double half_pi = 2.0 * std::atan(1.0);
  if (!(a >= 0.0 && a < half_pi))
    throw InputError(std::string("Drucker-Prager ") + what + " = " + std::to_string(a) +
                     " rad must lie in [0, pi/2)");
}

}  // namespace

DpConstants dp_constants(double c, double phi, double psi, DpFit fit) {
  if (!(c >= 0.0)) throw InputError("Drucker-Prager cohesion must be >= 0");
  require_angle(phi, "phi");
  require_angle(psi, "psi");
  return dp_constants_at_friction(c, std::tan(phi), cone_alpha_t(std::tan(psi), fit), fit);
}

DpConstants dp_constants_at_friction(double c, double tan_phi, double alpha_psi, DpFit fit) {
  if (fit == DpFit::PlaneStrainFlow) return plane_strain_flow_t(c, tan_phi, alpha_psi);
  return DpConstants{cone_alpha_t(tan_phi, fit), cone_k_t(c, tan_phi, fit), alpha_psi, fit};
}

ElasticModuli elastic_moduli(double E, double nu) {
  if (!(E > 0.0)) throw InputError("Young's modulus must be > 0");
  if (!(nu > -1.0 && nu < 0.5)) throw InputError("Poisson's ratio must lie in (-1, 0.5)");
  return ElasticModuli{E / (3.0 * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu))};
}

// ---- Invariants and yield -------------------------------------------------------------------

double invariant_J2(const Sym3& s) {
  const Sym3 d = deviator(s);
  return 0.5 * ddot(d, d);
}

double yield_f(const Sym3& sigma, const DpConstants& dp) {
  return dp.alpha_phi * sigma.trace() + std::sqrt(invariant_J2(sigma)) - dp.k_c;
}

Sym3 yield_gradient(const Sym3& sigma, const DpConstants& dp) {
  const Sym3 s = deviator(sigma);
  const double q = std::sqrt(0.5 * ddot(s, s));
  Sym3 n = q > 0.0 ? sym_scale(s, 0.5 / q) : Sym3{};
  for (int i = 0; i < 3; ++i) n.c[i] += dp.alpha_phi;
  return n;
}

// ---- Rate form ------------------------------------------------------------------------------

Sym3 jaumann_rotation(const Sym3& sigma, const Spin3& omega) {
  // W S - S W with W antisymmetric and S symmetric is P + P^T for P = W S, since
  // S W = -(W S)^T. Written out instead of two Eigen 3x3 products and a symmetrisation: the
  // per-particle stress update was 15 % of T-Case 1 (docs/performance.md, step 8).
  const auto& c = sigma.c;
  const double S[3][3] = {{c[0], c[3], c[5]}, {c[3], c[1], c[4]}, {c[5], c[4], c[2]}};
  const double W[3][3] = {{0, omega.xy, -omega.zx}, {-omega.xy, 0, omega.yz},
                          {omega.zx, -omega.yz, 0}};
  double P[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) P[a][b] = W[a][0] * S[0][b] + W[a][1] * S[1][b] + W[a][2] * S[2][b];
  return Sym3{{2 * P[0][0], 2 * P[1][1], 2 * P[2][2], P[0][1] + P[1][0], P[1][2] + P[2][1],
               P[2][0] + P[0][2]}};
}

Sym3 jaumann_elastic_rate(const Sym3& sigma, const Sym3& eps_dot, const Spin3& omega, double K,
                          double G) {
  Sym3 r = sym_axpy(jaumann_rotation(sigma, omega), 2.0 * G, deviator(eps_dot));
  const double vol = K * eps_dot.trace();
  for (int i = 0; i < 3; ++i) r.c[i] += vol;
  return r;
}

DpRate bui_plastic_rate(const Sym3& sigma, const Sym3& eps_dot, const Spin3& omega,
                        const DpConstants& dp, double K, double G) {
  DpRate out{jaumann_elastic_rate(sigma, eps_dot, omega, K, G), 0.0};
  const Sym3 s = deviator(sigma);
  const double I1 = sigma.trace();
  const double q = std::sqrt(0.5 * ddot(s, s));
  const double f = dp.alpha_phi * I1 + q - dp.k_c;
  if (f < -1e-12 * (dp.k_c + std::abs(I1) + q)) return out;
  // At the apex (q = 0) s/sqrt(J2) is 0/0; its term is dropped there (seed Eq. 11-12).
  const double s_eps = q > 0.0 ? ddot(s, eps_dot) / q : 0.0;
  const double lambda_dot = (3.0 * dp.alpha_phi * K * eps_dot.trace() + G * s_eps) /
                            (9.0 * dp.alpha_phi * dp.alpha_psi * K + G);
  if (!(lambda_dot > 0.0)) return out;
  out.lambda_dot = lambda_dot;
  if (q > 0.0) out.dsigma_dt = sym_axpy(out.dsigma_dt, -lambda_dot * G / q, s);
  const double vol = lambda_dot * 3.0 * dp.alpha_psi * K;
  for (int i = 0; i < 3; ++i) out.dsigma_dt.c[i] -= vol;
  return out;
}

// ---- Return mapping -------------------------------------------------------------------------

const char* dp_return_mode_name(DpReturnMode mode) {
  return mode == DpReturnMode::BuiScaling ? "bui-scaling" : "consistent";
}

DpReturnMode dp_return_mode_from_name(const std::string& name) {
  for (DpReturnMode m : {DpReturnMode::BuiScaling, DpReturnMode::Consistent})
    if (name == dp_return_mode_name(m)) return m;
  throw InputError("unknown Drucker-Prager return '" + name +
                   "', expected bui-scaling or consistent");
}

const char* dp_branch_name(DpBranch branch) {
  switch (branch) {
    case DpBranch::Elastic: return "elastic";
    case DpBranch::TensionApex: return "tension-apex";
    case DpBranch::Scaled: return "scaled";
    case DpBranch::ConeReturn: return "cone-return";
    case DpBranch::ApexReturn: return "apex-return";
  }
  return "?";
}

Sym3 plastic_strain_increment(const Sym3& trial, const Sym3& sigma, double K, double G) {
  const Sym3 d = sym_axpy(trial, -1.0, sigma);
  Sym3 e = sym_scale(deviator(d), 0.5 / G);
  const double vol = d.trace() / (9.0 * K);
  for (int i = 0; i < 3; ++i) e.c[i] += vol;
  return e;
}

namespace {

// Trial split once: I1, deviator and sqrt(J2).
struct Split {
  double I1;
  Sym3 s;
  double q;
};

Split split(const Sym3& sigma) {
  const Sym3 s = deviator(sigma);
  return Split{sigma.trace(), s, std::sqrt(0.5 * ddot(s, s))};
}

// sigma = s + I1/3 I.
Sym3 compose(const Sym3& s, double I1) {
  Sym3 r = s;
  for (int i = 0; i < 3; ++i) r.c[i] += I1 / 3.0;
  return r;
}

// The apex of the cone, I1 = k_c/alpha_phi, s = 0 (only for alpha_phi > 0).
Sym3 apex(const DpConstants& dp) { return Sym3::isotropic(dp.k_c / (3.0 * dp.alpha_phi)); }

DpReturn finish(const Sym3& trial, const Split& t, const Sym3& sigma, DpBranch branch, double f,
                double K, double G) {
  const Sym3 e = plastic_strain_increment(trial, sigma, K, G);
  const double q = std::sqrt(invariant_J2(sigma));
  return DpReturn{sigma, (t.q - q) / G, std::sqrt(2.0 / 3.0 * ddot(e, e)), f, branch};
}

// Bui 2008: tension cracking, then stress-scaling back.
DpReturn bui_scaling(const Sym3& trial, const Split& t, double f, const DpConstants& dp, double K,
                     double G) {
  // Beyond the apex: the shift by -(I1 - k_c/alpha_phi)/3 puts I1 on the apex, where
  // r = (-alpha_phi I1 + k_c)/sqrt(J2) = 0 removes the whole deviator.
  if (dp.alpha_phi > 0.0 && -dp.alpha_phi * t.I1 + dp.k_c < 0.0)
    return finish(trial, t, apex(dp), DpBranch::TensionApex, f, K, G);
  // f > 0 and -alpha_phi I1 + k_c >= 0 give sqrt(J2) > 0, so r is finite and in [0, 1).
  const double r = (-dp.alpha_phi * t.I1 + dp.k_c) / t.q;
  return finish(trial, t, compose(sym_scale(t.s, r), t.I1), DpBranch::Scaled, f, K, G);
}

// Closest point in the energy norm for f with flow along g (backward Euler; closed form because
// dg/dsigma is the same at the trial and at the returned stress for DP).
DpReturn consistent(const Sym3& trial, const Split& t, double f, const DpConstants& dp, double K,
                    double G) {
  const double dlambda = f / (G + 9.0 * K * dp.alpha_phi * dp.alpha_psi);
  const double q = t.q - G * dlambda;
  // A negative q means the return along g overshoots the apex: the apex is the closest
  // admissible point. For alpha_phi = 0, q = k_c >= 0, so this branch cannot be reached.
  if (q < 0.0 && dp.alpha_phi > 0.0)
    return finish(trial, t, apex(dp), DpBranch::ApexReturn, f, K, G);
  const Sym3 sigma = compose(sym_scale(t.s, q / t.q), t.I1 - 9.0 * K * dp.alpha_psi * dlambda);
  return finish(trial, t, sigma, DpBranch::ConeReturn, f, K, G);
}

}  // namespace

DpReturn return_map(const Sym3& trial, const DpConstants& dp, double K, double G,
                    DpReturnMode mode) {
  const Split t = split(trial);
  const double f = dp.alpha_phi * t.I1 + t.q - dp.k_c;
  if (f <= 0.0) return DpReturn{trial, 0.0, 0.0, f, DpBranch::Elastic};
  return mode == DpReturnMode::BuiScaling ? bui_scaling(trial, t, f, dp, K, G)
                                          : consistent(trial, t, f, dp, K, G);
}

}  // namespace talus::soil
