// The mu(I) friction law of the soil (src/soil/mu_i_friction.hpp): shear rate, inertial number,
// mu(I) and the cone it gives. Exact closed forms, so the tolerances are round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "soil/drucker_prager.hpp"
#include "soil/mu_i_friction.hpp"

using namespace talus;
using namespace talus::soil;

namespace {

// Jop, Forterre & Pouliquen 2006 (glass beads): dmu = tan 32.76 - tan 20.9 = 0.26, I0 = 0.279.
const MuIParams kJop{0.0012, 0.26, 0.279};

}  // namespace

TEST(MuIFriction, ShearRateOfSimpleShearIsItsRate) {
  // v_x = g y: eps_dot_xy = g / 2, so |gamma_dot| = g; a volumetric rate adds nothing.
  const double g = 7.5;
  Sym3 e;
  e.c[3] = g / 2;
  EXPECT_NEAR(shear_rate(e), g, 1e-12 * g);
  e.c[0] = e.c[1] = e.c[2] = 3.0;  // isotropic expansion on top
  EXPECT_NEAR(shear_rate(e), g, 1e-12 * g);
  // Pure shear in plane strain, eps_dot = diag(a, -a, 0): the same as a simple shear of rate 2a.
  Sym3 ps;
  ps.c[0] = 2.0;
  ps.c[1] = -2.0;
  EXPECT_NEAR(shear_rate(ps), 4.0, 1e-12);
}

TEST(MuIFriction, InertialNumber) {
  // I = gdot d / sqrt(p / rho): 10 /s, 1.2 mm, 520 Pa, 2650 kg/m^3 -> 0.0271.
  const double I = inertial_number(10.0, 520.0, 0.0012, 2650.0);
  EXPECT_NEAR(I, 10.0 * 0.0012 / std::sqrt(520.0 / 2650.0), 1e-15);
  EXPECT_EQ(inertial_number(0.0, 520.0, 0.0012, 2650.0), 0.0);  // at rest
  EXPECT_TRUE(std::isinf(inertial_number(1.0, 0.0, 0.0012, 2650.0)));  // no confinement
  EXPECT_TRUE(std::isinf(inertial_number(1.0, -5.0, 0.0012, 2650.0)));
}

TEST(MuIFriction, MuOfIGoesFromStaticToLimit) {
  const double mu_s = std::tan(19.8 * M_PI / 180);
  EXPECT_EQ(mu_of_I(mu_s, kJop, 0.0), mu_s);
  EXPECT_NEAR(mu_of_I(mu_s, kJop, kJop.I0), mu_s + kJop.dmu / 2, 1e-15);
  EXPECT_EQ(mu_of_I(mu_s, kJop, std::numeric_limits<double>::infinity()), mu_s + kJop.dmu);
  EXPECT_NEAR(mu_of_I(mu_s, kJop, 1e9), mu_s + kJop.dmu, 1e-9);
  // Monotonic in I.
  double last = mu_s;
  for (double I = 1e-4; I < 10; I *= 1.7) {
    const double mu = mu_of_I(mu_s, kJop, I);
    EXPECT_GT(mu, last);
    last = mu;
  }
  // dmu = 0 is the constant friction.
  EXPECT_EQ(mu_of_I(mu_s, MuIParams{0.001, 0.0, 0.3}, 0.5), mu_s);
}

TEST(MuIFriction, ConeAtRestIsTheMaterialsCone) {
  // model="mu-i" fits the cone to phi(I) = atan(mu(I)) with the material's own rule; at I = 0
  // it is the constant-friction cone to round-off, and it widens with I.
  const double phi = 19.8 * M_PI / 180, mu_s = std::tan(phi);
  for (DpFit fit : {DpFit::PlaneStrain, DpFit::PlaneStrainFlow, DpFit::Outer, DpFit::Inner}) {
    const DpConstants base = dp_constants(1e3, phi, 0.0, fit);
    const DpConstants rest = dp_constants(1e3, std::atan(mu_of_I(mu_s, kJop, 0.0)), 0.0, fit);
    EXPECT_NEAR(rest.alpha_phi, base.alpha_phi, 1e-15);
    EXPECT_NEAR(rest.k_c, base.k_c, 1e-12);
    const DpConstants flow = dp_constants(1e3, std::atan(mu_of_I(mu_s, kJop, 0.05)), 0.0, fit);
    EXPECT_GT(flow.alpha_phi, base.alpha_phi);
  }
}

TEST(MuIFriction, ConeFromTanMatchesTheClosedForms) {
  // dp_constants_at_friction (no trigonometry, used per particle; dp_constants calls it too)
  // against the cone formulas written with sin and cos of the angle (docs/case-format.md), every
  // fit, cohesive, with dilatancy: the same to round-off.
  const double c = 11e3, r3 = std::sqrt(3.0);
  for (double phi_deg : {0.0, 5.0, 19.8, 35.0, 60.0}) {
    const double phi = phi_deg * M_PI / 180, psi = 0.5 * phi, t = std::tan(phi);
    const double sp = std::sin(phi), cp = std::cos(phi), tp = std::tan(psi);
    const double ap_ps = tp / std::sqrt(9.0 + 12.0 * tp * tp);
    struct Ref { DpFit fit; double alpha, k, alpha_psi; };
    const double root = std::sqrt(1.0 - 3.0 * ap_ps * ap_ps);
    const double a_flow = sp / (3.0 * (root + ap_ps * sp));
    const Ref refs[] = {
        {DpFit::PlaneStrain, t / std::sqrt(9.0 + 12.0 * t * t), 3.0 * c / std::sqrt(9.0 + 12.0 * t * t), ap_ps},
        {DpFit::PlaneStrainFlow, a_flow, (1.0 - 3.0 * a_flow * ap_ps) / root * c * cp, ap_ps},
        {DpFit::Outer, 2.0 * sp / (r3 * (3.0 - sp)), 6.0 * c * cp / (r3 * (3.0 - sp)),
         2.0 * std::sin(psi) / (r3 * (3.0 - std::sin(psi)))},
        {DpFit::Inner, 2.0 * sp / (r3 * (3.0 + sp)), 6.0 * c * cp / (r3 * (3.0 + sp)),
         2.0 * std::sin(psi) / (r3 * (3.0 + std::sin(psi)))},
    };
    for (const Ref& ref : refs) {
      const DpConstants b = dp_constants_at_friction(c, t, ref.alpha_psi, ref.fit);
      EXPECT_NEAR(b.alpha_phi, ref.alpha, 1e-15) << dp_fit_name(ref.fit) << " " << phi_deg;
      EXPECT_NEAR(b.k_c, ref.k, 1e-15 * c) << dp_fit_name(ref.fit) << " " << phi_deg;
      // and dp_constants gives the g cone of the same formulas
      EXPECT_NEAR(dp_constants(c, phi, psi, ref.fit).alpha_psi, ref.alpha_psi, 1e-15);
    }
  }
}
