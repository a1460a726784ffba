// DEM contact laws: pure functions of one contact, no geometry.
//
// Normal: linear spring-dashpot (Kelvin-Voigt), F_n = K delta - c v_n with v_n the separation
// speed (> 0 when the bodies move apart) and c = 2 zeta sqrt(m* K). For constant K and m* the
// restitution coefficient is exactly e = exp(-pi zeta / sqrt(1 - zeta^2)), so
//   zeta(e) = -ln e / sqrt(pi^2 + ln^2 e)          (e = 0.9: 0.0335, 0.5: 0.2155),
// and the contact lasts t_c = pi / (omega_0 sqrt(1 - zeta^2)), omega_0 = sqrt(K / m*). The
// exact relation holds for the whole Kelvin-Voigt solution, which ends in a short pull at the
// end of the contact; F_n is therefore not clipped at 0 (the Coulomb limit below uses
// max(F_n, 0)). Hertz (F ~ delta^1.5) is not used: in 2D a line contact has no Hertz law, and a
// constant stiffness keeps e exact (docs/case-format.md, "DEM contacts").
//
// Tangential: Cundall & Strack (1979) spring with history. The tangential displacement xi
// accumulates v_t dt while the contact lasts, turned into the current tangent plane each
// step; F_t = -k_t xi - c_t v_t, and when |F_t| would exceed mu max(F_n, 0) the contact
// slides: F_t = mu F_n along the trial direction and xi is rescaled to match (the stored
// spring never holds more than the Coulomb limit).
#pragma once
#include "core/vec.hpp"

namespace talus::rigid {

double damping_ratio(double restitution);
// The inverse: e of a linear spring-dashpot with damping ratio zeta (< 1).
double restitution_of(double zeta);
// Duration of a linear spring-dashpot contact of stiffness K and effective mass m.
double contact_time(double K, double m, double zeta);

// F_n (along the contact normal, positive pushing apart) of overlap delta >= 0 and separation
// speed v_n.
inline double normal_force(double K, double c, double delta, double v_n) { return K * delta - c * v_n; }

struct TangentialResult {
  bool sliding = false;
};

// One step h of the tangential spring: xi (history, in and out), n the unit contact normal,
// v_t the tangential relative velocity (v_t . n = 0), k_t, c_t the spring and dashpot, mu the
// friction coefficient, f_n the normal force. Writes the tangential force on the body whose
// relative velocity v_t is, and says whether the contact slides.
template <int D>
TangentialResult tangential_force(Vec<D>& xi, const Vec<D>& n, const Vec<D>& v_t, double h, double k_t,
                                  double c_t, double mu, double f_n, Vec<D>& f_t);

}  // namespace talus::rigid
