// Rate-dependent friction of dense granular flow, the mu(I) law of Jop, Forterre & Pouliquen
// 2006 (Nature 441:727), as an option of the Drucker-Prager soil (model="mu-i",
// docs/case-format.md). The friction coefficient grows with the inertial number
//   I = |gamma_dot| d / sqrt(p / rho_s),   |gamma_dot| = sqrt(2 e_dot : e_dot), e_dot = dev(eps_dot)
// (|gamma_dot| is the shear rate of a simple shear), from its static value at I = 0 to
// mu_s + dmu at large I:
//   mu(I) = mu_s + dmu / (1 + I0 / I).
// Talus reads mu as tan(phi(I)) with mu_s = tan(phi) of the material, and fits the cone to
// phi(I) with the material's own rule (dp_constants), so at rest (I = 0) the soil is exactly the
// constant-friction one. Pure functions, unit-tested in tests/unit/test_mu_i_friction.cpp.
#pragma once
#include <cmath>
#include <limits>

#include "soil/drucker_prager.hpp"

namespace talus::soil {

struct MuIParams {
  double d = 0;    // grain diameter (m)
  double dmu = 0;  // mu_2 - mu_s, the friction gained at large I
  double I0 = 0;   // inertial number at which half of dmu is gained
};

// |gamma_dot| of the strain rate eps_dot (full 3x3; in plane strain its zz rate is 0).
inline double shear_rate(const Sym3& eps_dot) {
  const Sym3 e = deviator(eps_dot);
  return std::sqrt(2.0 * ddot(e, e));
}

// I for shear rate gdot (1/s), mean pressure p = -tr(sigma)/3 (Pa, compression positive), grain
// diameter d (m) and grain density rho_s (kg/m^3). Without pressure (p <= 0: a free surface, the
// tension apex) a shearing grain has no confinement: I is infinite; without shear it is 0.
inline double inertial_number(double gdot, double p, double d, double rho_s) {
  if (gdot <= 0) return 0.0;
  if (p <= 0) return std::numeric_limits<double>::infinity();
  return gdot * d / std::sqrt(p / rho_s);
}

// mu(I) = mu_s + dmu / (1 + I0 / I); mu_s at I = 0, mu_s + dmu as I -> infinity.
inline double mu_of_I(double mu_s, const MuIParams& m, double I) {
  if (!(I > 0)) return mu_s;
  if (std::isinf(I)) return mu_s + m.dmu;
  return mu_s + m.dmu * I / (I + m.I0);
}

}  // namespace talus::soil
