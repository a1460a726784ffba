// Drucker-Prager soil law (src/soil/drucker_prager.hpp) as pure functions: cone constants,
// invariants, Jaumann rate, Bui's plastic rate, both return mappings. Each test states its
// tolerance and why; the figures it measures are printed with a "measured:" prefix.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/errors.hpp"
#include "soil/drucker_prager.hpp"

using namespace talus;
using namespace talus::soil;

namespace {

constexpr double kPa = 1e3;

// The Bui 2008 aluminium-rod material (K = 0.7 MPa, nu = 0.3) and a stiffer soil (E = 20 MPa,
// nu = 0.25), so the return-mapping tests see two K/G ratios.
const ElasticModuli kRods = elastic_moduli(0.84e6, 0.3);
const ElasticModuli kSoil = elastic_moduli(20e6, 0.25);

Sym3 diag(double xx, double yy, double zz) { return Sym3{{xx, yy, zz, 0, 0, 0}}; }

double norm(const Sym3& a) { return std::sqrt(ddot(a, a)); }

// cos of the angle between two tensors in the a:b inner product.
double cosine(const Sym3& a, const Sym3& b) { return ddot(a, b) / (norm(a) * norm(b)); }

// C : eps for isotropic elasticity.
Sym3 stiffness(const Sym3& eps, double K, double G) {
  Sym3 r = sym_scale(deviator(eps), 2.0 * G);
  for (int i = 0; i < 3; ++i) r.c[i] += K * eps.trace();
  return r;
}

// Lode angle from cos(3 theta) = (3 sqrt(3)/2) J3 / J2^(3/2), J3 = det(s).
double lode_angle(const Sym3& sigma) {
  const double J2 = invariant_J2(sigma);
  const double J3 = to_matrix(deviator(sigma)).determinant();
  const double c3 = std::clamp(1.5 * std::sqrt(3.0) * J3 / std::pow(J2, 1.5), -1.0, 1.0);
  return std::acos(c3) / 3.0;
}

// A random full 3x3 stress: mean in [mean_lo, mean_hi], deviatoric and shear components up to
// dev_amp (Pa).
Sym3 random_stress(std::mt19937_64& rng, double mean_lo, double mean_hi, double dev_amp) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), m(mean_lo, mean_hi);
  Sym3 s;
  for (double& x : s.c) x = dev_amp * u(rng);
  const Sym3 d = deviator(s);
  return sym_add(d, Sym3::isotropic(m(rng)));
}

// A stress on the cone with deviatoric direction taken from a random tensor, I1 given.
Sym3 on_cone(std::mt19937_64& rng, double I1, const DpConstants& dp) {
  const Sym3 d = deviator(random_stress(rng, 0, 0, 1.0));
  const double q = dp.k_c - dp.alpha_phi * I1;
  return sym_add(sym_scale(d, q / std::sqrt(invariant_J2(d))), Sym3::isotropic(I1 / 3.0));
}

}  // namespace

// ---- Constants ------------------------------------------------------------------------------

TEST(DruckerPrager, PlaneStrainConstantsBuiRods) {
  // Bui 2008 rods: phi = 19.8 deg, c = 0, psi = 0. Hand value alpha_phi = 0.1108 (notes 1.1);
  // tolerance 1e-4 = the four digits of the hand value.
  const DpConstants dp = dp_constants(0.0, deg_to_rad(19.8), 0.0);
  std::printf("measured: alpha_phi(19.8 deg) = %.6f\n", dp.alpha_phi);
  EXPECT_NEAR(dp.alpha_phi, 0.1108, 1e-4);
  EXPECT_EQ(dp.k_c, 0.0);
  EXPECT_EQ(dp.alpha_psi, 0.0);
  EXPECT_EQ(dp.fit, DpFit::PlaneStrain);
}

TEST(DruckerPrager, PlaneStrainConstantsCohesiveSoil) {
  // c = 11 kPa, phi = 20 deg: tan = 0.363970, 9 + 12 tan^2 = 10.589692, sqrt = 3.254181, so
  // k_c = 33000 / 3.254181 = 10140.80 Pa and alpha_phi = 0.363970 / 3.254181 = 0.111847.
  // Tolerances: half a unit of the last hand digit.
  const DpConstants dp = dp_constants(11 * kPa, deg_to_rad(20), deg_to_rad(20));
  std::printf("measured: k_c = %.4f Pa, alpha_phi = %.7f\n", dp.k_c, dp.alpha_phi);
  EXPECT_NEAR(dp.k_c, 10140.80, 0.005);
  EXPECT_NEAR(dp.alpha_phi, 0.111847, 5e-7);
  EXPECT_DOUBLE_EQ(dp.alpha_psi, dp.alpha_phi);
}

TEST(DruckerPrager, OuterAndInnerConesHandValues) {
  // phi = 30 deg (sin = 1/2, cos = sqrt(3)/2): outer alpha = 1/(2.5 sqrt 3) = 0.2309401,
  // k = 1.2 c; inner alpha = 1/(3.5 sqrt 3) = 0.1649572, k = 6c/7. Tolerance: round-off.
  const double c = 5 * kPa;
  const DpConstants out = dp_constants(c, deg_to_rad(30), deg_to_rad(10), DpFit::Outer);
  const DpConstants in = dp_constants(c, deg_to_rad(30), deg_to_rad(10), DpFit::Inner);
  EXPECT_NEAR(out.alpha_phi, 0.2309401, 1e-7);
  EXPECT_NEAR(out.k_c, 1.2 * c, 1e-9 * c);
  EXPECT_NEAR(in.alpha_phi, 0.1649572, 1e-7);
  EXPECT_NEAR(in.k_c, 6.0 * c / 7.0, 1e-9 * c);
  // psi = 10 deg through the same formulas: 2 sin(psi)/(sqrt3 (3 -/+ sin psi)).
  const double sp = std::sin(deg_to_rad(10));
  EXPECT_NEAR(out.alpha_psi, 2 * sp / (std::sqrt(3.0) * (3 - sp)), 1e-15);
  EXPECT_NEAR(in.alpha_psi, 2 * sp / (std::sqrt(3.0) * (3 + sp)), 1e-15);
}

TEST(DruckerPrager, OuterAndInnerConesTouchMohrCoulombMeridians) {
  // Mohr-Coulomb, tension positive, s1 >= s2 >= s3: (s1 - s3)/2 = -(s1 + s3)/2 sin + c cos.
  // Triaxial compression (s1 = s2) must lie on the outer cone, triaxial extension (s2 = s3) on
  // the inner one. Tolerance 1e-12 of the stress: round-off only.
  for (double phi_deg : {10.0, 25.0, 40.0}) {
    const double phi = deg_to_rad(phi_deg), sn = std::sin(phi), cs = std::cos(phi);
    const double c = 7 * kPa;
    for (double s_hi : {-20 * kPa, -200 * kPa}) {
      const double s3 = (s_hi * (1 + sn) - 2 * c * cs) / (1 - sn);
      const double s1 = (s_hi * (1 - sn) + 2 * c * cs) / (1 + sn);
      const double f_out = yield_f(diag(s_hi, s_hi, s3), dp_constants(c, phi, 0, DpFit::Outer));
      const double f_in = yield_f(diag(s1, s_hi, s_hi), dp_constants(c, phi, 0, DpFit::Inner));
      EXPECT_NEAR(f_out, 0.0, 1e-12 * std::abs(s3)) << phi_deg;
      EXPECT_NEAR(f_in, 0.0, 1e-12 * std::abs(s_hi)) << phi_deg;
    }
  }
}

TEST(DruckerPrager, PlaneStrainFitIsMohrCoulombWithoutPlasticStrainZ) {
  // Why the plane-strain fit (seed Eq. 8): in plane strain with associated flow the plastic
  // strain along z vanishes, df/dsigma_zz = 0, i.e. s_zz = -2 alpha sqrt(J2). With in-plane
  // centre m and radius q and d = sigma_zz - m this gives d = -3 alpha q / sqrt(1 - 3 alpha^2),
  // and f = 0 reduces to Mohr-Coulomb q = -m sin(phi) + c cos(phi). Tolerance: round-off.
  for (double phi_deg : {5.0, 19.8, 35.0}) {
    const double phi = deg_to_rad(phi_deg), c = 11 * kPa;
    const DpConstants dp = dp_constants(c, phi, phi);
    for (double m : {-5 * kPa, -80 * kPa}) {
      const double q = -m * std::sin(phi) + c * std::cos(phi);
      const double a = dp.alpha_phi;
      const double d = -3 * a * q / std::sqrt(1 - 3 * a * a);
      const Sym3 sigma = diag(m + q, m - q, m + d);
      EXPECT_NEAR(yield_f(sigma, dp), 0.0, 1e-12 * std::abs(m) + 1e-12 * c) << phi_deg;
      EXPECT_NEAR(yield_gradient(sigma, dp).c[2], 0.0, 1e-12) << phi_deg;
    }
  }
}

TEST(DruckerPrager, PlaneStrainFlowFitIsMohrCoulombAtTheFlowRulesDilatancy) {
  // The same argument for non-associated flow: the plastic strain along z vanishes when
  // dg/dsigma_zz = 0, s_zz = -2 alpha_psi sqrt(J2), i.e. d = -3 alpha_psi q / sqrt(1 -
  // 3 alpha_psi^2); on that state f = 0 must be Mohr-Coulomb q = -m sin(phi) + c cos(phi).
  // psi = phi must give seed Eq. 8, psi = 0 alpha = sin(phi)/3 and k = c cos(phi).
  // Tolerance: round-off.
  for (double phi_deg : {5.0, 20.0, 35.0}) {
    const double phi = deg_to_rad(phi_deg), c = 11 * kPa;
    for (double psi_deg : {0.0, 0.5 * phi_deg, phi_deg}) {
      const DpConstants dp = dp_constants(c, phi, deg_to_rad(psi_deg), DpFit::PlaneStrainFlow);
      for (double m : {-5 * kPa, -80 * kPa}) {
        const double q = -m * std::sin(phi) + c * std::cos(phi);
        const double ap = dp.alpha_psi;
        const double d = -3 * ap * q / std::sqrt(1 - 3 * ap * ap);
        const Sym3 sigma = diag(m + q, m - q, m + d);
        EXPECT_NEAR(yield_f(sigma, dp), 0.0, 1e-12 * std::abs(m) + 1e-12 * c) << phi_deg << " " << psi_deg;
        // dg/dsigma has the form of df/dsigma with alpha_psi in place of alpha_phi.
        const DpConstants g{dp.alpha_psi, dp.k_c, dp.alpha_psi, dp.fit};
        EXPECT_NEAR(yield_gradient(sigma, g).c[2], 0.0, 1e-12) << phi_deg << " " << psi_deg;
      }
    }
    const DpConstants assoc = dp_constants(c, phi, phi, DpFit::PlaneStrainFlow);
    const DpConstants bui = dp_constants(c, phi, phi, DpFit::PlaneStrain);
    EXPECT_NEAR(assoc.alpha_phi, bui.alpha_phi, 1e-14);
    EXPECT_NEAR(assoc.k_c, bui.k_c, 1e-9);
    const DpConstants psi0 = dp_constants(c, phi, 0, DpFit::PlaneStrainFlow);
    EXPECT_NEAR(psi0.alpha_phi, std::sin(phi) / 3, 1e-14);
    EXPECT_NEAR(psi0.k_c, c * std::cos(phi), 1e-9);
  }
}

TEST(DruckerPrager, ElasticModuliFromYoungAndPoisson) {
  // E = 0.84 MPa, nu = 0.3 (seed README): K = 0.84/(3 * 0.4) = 0.7 MPa, G = 0.84/2.6 MPa.
  EXPECT_NEAR(kRods.K, 0.7e6, 1e-9);
  EXPECT_NEAR(kRods.G, 0.84e6 / 2.6, 1e-9);
  EXPECT_NEAR(kRods.G, 323076.92, 0.01);
}

TEST(DruckerPrager, NamesRoundTripAndBadInputThrows) {
  for (DpFit f : {DpFit::PlaneStrain, DpFit::PlaneStrainFlow, DpFit::Outer, DpFit::Inner})
    EXPECT_EQ(dp_fit_from_name(dp_fit_name(f)), f);
  EXPECT_STREQ(dp_fit_name(DpFit::PlaneStrain), "plane-strain");
  EXPECT_STREQ(dp_fit_name(DpFit::Outer), "outer");
  EXPECT_STREQ(dp_fit_name(DpFit::Inner), "inner");
  for (DpReturnMode m : {DpReturnMode::BuiScaling, DpReturnMode::Consistent})
    EXPECT_EQ(dp_return_mode_from_name(dp_return_mode_name(m)), m);
  EXPECT_STREQ(dp_branch_name(DpBranch::Elastic), "elastic");
  EXPECT_STREQ(dp_branch_name(DpBranch::TensionApex), "tension-apex");
  EXPECT_STREQ(dp_branch_name(DpBranch::Scaled), "scaled");
  EXPECT_STREQ(dp_branch_name(DpBranch::ConeReturn), "cone-return");
  EXPECT_STREQ(dp_branch_name(DpBranch::ApexReturn), "apex-return");
  EXPECT_THROW(dp_fit_from_name("circumscribed"), InputError);
  EXPECT_THROW(dp_return_mode_from_name("radial"), InputError);
  EXPECT_THROW(dp_constants(-1, 0.3, 0), InputError);
  EXPECT_THROW(dp_constants(0, deg_to_rad(90), 0), InputError);
  EXPECT_THROW(dp_constants(0, 0.3, -0.1), InputError);
  EXPECT_THROW(elastic_moduli(1e6, 0.5), InputError);
  EXPECT_THROW(elastic_moduli(0, 0.3), InputError);
}

// ---- Invariants -----------------------------------------------------------------------------

TEST(DruckerPrager, PlaneStrainInvariantsKeepSigmaZZ) {
  // diag(-10, -10, -2): I1 = -22, J2 = ((0)^2 + 8^2 + 8^2)/6 = 64/3. Dropping sigma_zz would give
  // J2 = 0 (an in-plane isotropic state), so this pins the 3x3 invariant.
  EXPECT_DOUBLE_EQ(invariant_I1(diag(-10, -10, -2)), -22.0);
  EXPECT_NEAR(invariant_J2(diag(-10, -10, -2)), 64.0 / 3.0, 1e-13);
  // (xx, yy, zz, xy) = (-10, -4, -6, 3): J2 = (6^2 + 2^2 + 4^2)/6 + 3^2 = 55/3.
  const Sym3 s{{-10, -4, -6, 3, 0, 0}};
  EXPECT_NEAR(invariant_J2(s), 55.0 / 3.0, 1e-13);
  // f with alpha_phi = 0.1, k_c = 1: 0.1 * (-20) + sqrt(55/3) - 1 = -2 + 4.281744 - 1 = 1.281744.
  const DpConstants dp{0.1, 1.0, 0.0, DpFit::PlaneStrain};
  EXPECT_NEAR(yield_f(s, dp), -2.0 + std::sqrt(55.0 / 3.0) - 1.0, 1e-13);
  EXPECT_NEAR(yield_f(s, dp), 1.281744, 1e-6);
  // Shear components yz, zx count like xy.
  EXPECT_NEAR(invariant_J2(Sym3{{0, 0, 0, 0, 2, 0}}), 4.0, 1e-15);
  EXPECT_NEAR(invariant_J2(Sym3{{0, 0, 0, 0, 0, 2}}), 4.0, 1e-15);
}

TEST(DruckerPrager, GeostaticK0AgainstPlaneStrainCone) {
  // Notes 2.4, T-Case 1 rods (phi = 19.8 deg, c = 0, nu = 0.3), plane strain sigma_zz = sigma_h:
  // sigma = diag(k sv, sv, k sv) is on the cone for k = (1/sqrt3 - alpha)/(1/sqrt3 + 2 alpha)
  // = 0.584; the elastic K0 = nu/(1 - nu) = 0.429 lies outside, Jaky's 1 - sin(phi) = 0.661
  // inside. Tolerance 5e-4: the three digits of the notes.
  const DpConstants dp = dp_constants(0.0, deg_to_rad(19.8), 0.0);
  const double r3 = 1 / std::sqrt(3.0);
  const double k_cone = (r3 - dp.alpha_phi) / (r3 + 2 * dp.alpha_phi);
  std::printf("measured: cone-limited K0 = %.4f\n", k_cone);
  EXPECT_NEAR(k_cone, 0.584, 5e-4);
  const double sv = -2.60 * kPa;  // rho g d at d = 0.1 m, rho = 2650 kg/m^3
  EXPECT_NEAR(yield_f(diag(k_cone * sv, sv, k_cone * sv), dp), 0.0, 1e-12 * std::abs(sv));
  const double k_el = 0.3 / 0.7, k_jaky = 1 - std::sin(deg_to_rad(19.8));
  EXPECT_GT(yield_f(diag(k_el * sv, sv, k_el * sv), dp), 0.0);
  EXPECT_LT(yield_f(diag(k_jaky * sv, sv, k_jaky * sv), dp), 0.0);
  EXPECT_NEAR(k_jaky, 0.661, 5e-4);
}

// ---- Return mapping -------------------------------------------------------------------------

TEST(DruckerPrager, ElasticTrialUnchanged) {
  const DpConstants dp = dp_constants(11 * kPa, deg_to_rad(20), deg_to_rad(5));
  std::mt19937_64 rng(7);
  for (DpReturnMode mode : {DpReturnMode::BuiScaling, DpReturnMode::Consistent}) {
    for (int k = 0; k < 200; ++k) {
      const double I1 = -300 * kPa * (k + 1) / 200.0;
      // Deviator at 0..99 % of the cone radius at this I1: strictly inside.
      const Sym3 cone = on_cone(rng, I1, dp);
      const double frac = 0.99 * (k % 100) / 100.0;
      const Sym3 trial = sym_add(sym_scale(deviator(cone), frac), Sym3::isotropic(I1 / 3));
      const DpReturn r = return_map(trial, dp, kSoil.K, kSoil.G, mode);
      ASSERT_EQ(r.branch, DpBranch::Elastic);
      for (int i = 0; i < 6; ++i) ASSERT_EQ(r.sigma.c[i], trial.c[i]);  // bitwise
      EXPECT_EQ(r.dlambda, 0.0);
      EXPECT_EQ(r.deps_eq, 0.0);
      EXPECT_LE(r.f_trial, 0.0);
    }
  }
}

TEST(DruckerPrager, MappedStressIsAdmissibleForRandomTrials) {
  // 4 materials x 2 fits x 2 modes x 3000 trials (fixed seed), I1 from 400 kPa tension to
  // 1 MPa compression, deviatoric components up to a random fraction of 500 kPa.
  // Criterion: f(mapped) <= 1e-9 max(k_c, |I1(mapped)|), and plastic branches must sit on the
  // cone, |f| <= the same tolerance. 1e-9 leaves room above round-off, which the rounding of
  // the scaled deviator puts at about 1e-16 sqrt(J2_trial).
  struct Mat { double c, phi, psi; };
  const Mat mats[] = {{0, 19.8, 0}, {11 * kPa, 20, 20}, {11 * kPa, 35, 5}, {50 * kPa, 0, 0}};
  std::mt19937_64 rng(20080601);
  std::uniform_real_distribution<double> amp(0.0, 1.0);
  int count[5] = {0, 0, 0, 0, 0};
  double worst = 0, worst_q = 0;  // |f| over max(k_c, |I1|), and over max(.., sqrt(J2_trial))
  for (const Mat& m : mats)
    for (DpFit fit : {DpFit::PlaneStrain, DpFit::Outer}) {
      const DpConstants dp = dp_constants(m.c, deg_to_rad(m.phi), deg_to_rad(m.psi), fit);
      for (DpReturnMode mode : {DpReturnMode::BuiScaling, DpReturnMode::Consistent})
        for (int k = 0; k < 3000; ++k) {
          const Sym3 trial =
              random_stress(rng, -1000 * kPa / 3, 400 * kPa / 3, 500 * kPa * amp(rng));
          const ElasticModuli& el = (k % 2) ? kRods : kSoil;
          const DpReturn r = return_map(trial, dp, el.K, el.G, mode);
          ++count[static_cast<int>(r.branch)];
          const double f = yield_f(r.sigma, dp);
          const double scale = std::max(dp.k_c, std::abs(r.sigma.trace()));
          ASSERT_LE(f, 1e-9 * scale)
              << dp_branch_name(r.branch) << " " << dp_return_mode_name(mode);
          if (r.branch != DpBranch::Elastic) {
            ASSERT_LE(std::abs(f), 1e-9 * scale) << dp_branch_name(r.branch);
            ASSERT_GE(r.dlambda, 0.0);
            ASSERT_GT(r.deps_eq, 0.0);
          }
          if (r.branch == DpBranch::Elastic) continue;
          if (scale > 0) worst = std::max(worst, std::abs(f) / scale);
          const double scale_q = std::max(scale, std::sqrt(invariant_J2(trial)));
          if (scale_q > 0) worst_q = std::max(worst_q, std::abs(f) / scale_q);
          else ASSERT_EQ(f, 0.0);
        }
    }
  std::printf("measured: plastic branches max |f|/max(k_c,|I1|) = %.2e, "
              "max |f|/max(k_c,|I1|,sqrt(J2_trial)) = %.2e\n",
              worst, worst_q);
  std::printf("measured: branches elastic %d tension-apex %d scaled %d cone-return %d "
              "apex-return %d\n",
              count[0], count[1], count[2], count[3], count[4]);
  for (int b = 0; b < 5; ++b) EXPECT_GT(count[b], 100) << dp_branch_name(DpBranch(b));
}

TEST(DruckerPrager, TensionApexForPureTension) {
  // c = 11 kPa, phi = 20 deg: apex at I1 = k_c/alpha_phi = 10140.80/0.111847 = 90667 Pa.
  // Pure tension 3 x 50 kPa (I1 = 150 kPa) and a tension with a deviator both go to the apex,
  // in both modes. Tolerance: 1e-12 of the apex stress (round-off).
  const DpConstants dp = dp_constants(11 * kPa, deg_to_rad(20), 0.0);
  const double I1_apex = dp.k_c / dp.alpha_phi;
  EXPECT_NEAR(I1_apex, 90667, 1);
  const Sym3 trials[] = {Sym3::isotropic(50 * kPa), Sym3{{80 * kPa, 40 * kPa, 60 * kPa, 15 * kPa,
                                                          -5 * kPa, 2 * kPa}}};
  for (const Sym3& trial : trials)
    for (DpReturnMode mode : {DpReturnMode::BuiScaling, DpReturnMode::Consistent}) {
      const DpReturn r = return_map(trial, dp, kSoil.K, kSoil.G, mode);
      EXPECT_EQ(r.branch, mode == DpReturnMode::BuiScaling ? DpBranch::TensionApex
                                                           : DpBranch::ApexReturn);
      EXPECT_NEAR(std::sqrt(invariant_J2(r.sigma)), 0.0, 1e-12 * I1_apex);
      EXPECT_NEAR(r.sigma.trace(), I1_apex, 1e-12 * I1_apex);
      EXPECT_NEAR(yield_f(r.sigma, dp), 0.0, 1e-12 * I1_apex);
      // deps_p = C^-1 (trial - apex); for the isotropic trial it is purely volumetric.
      EXPECT_GT(r.deps_eq, 0.0);
    }
  // c = 0 (the rods): the apex is the stress-free state, exactly.
  const DpConstants rods = dp_constants(0.0, deg_to_rad(19.8), 0.0);
  const DpReturn r0 = return_map(Sym3::isotropic(1 * kPa), rods, kRods.K, kRods.G);
  EXPECT_EQ(r0.branch, DpBranch::TensionApex);
  for (double x : r0.sigma.c) EXPECT_EQ(x, 0.0);
}

TEST(DruckerPrager, VonMisesLimitHasNoApex) {
  // phi = 0: alpha_phi = 0, f = sqrt(J2) - k_c, a cylinder. Pure tension stays elastic, a large
  // deviator is scaled to sqrt(J2) = k_c; nothing divides by alpha_phi (all values finite).
  const DpConstants dp = dp_constants(50 * kPa, 0.0, 0.0);
  EXPECT_EQ(dp.alpha_phi, 0.0);
  EXPECT_NEAR(dp.k_c, 50 * kPa, 1e-9);  // 3c/sqrt(9) = c
  for (DpReturnMode mode : {DpReturnMode::BuiScaling, DpReturnMode::Consistent}) {
    const DpReturn t = return_map(Sym3::isotropic(1e6), dp, kSoil.K, kSoil.G, mode);
    EXPECT_EQ(t.branch, DpBranch::Elastic);
    const Sym3 trial{{300 * kPa, -100 * kPa, 1e6, 80 * kPa, 0, 0}};
    const DpReturn r = return_map(trial, dp, kSoil.K, kSoil.G, mode);
    EXPECT_TRUE(r.branch == DpBranch::Scaled || r.branch == DpBranch::ConeReturn);
    EXPECT_NEAR(std::sqrt(invariant_J2(r.sigma)), dp.k_c, 1e-9 * dp.k_c);
    EXPECT_NEAR(r.sigma.trace(), trial.trace(), 1e-9 * std::abs(trial.trace()));
    for (double x : r.sigma.c) EXPECT_TRUE(std::isfinite(x));
  }
  // phi = 0 and c = 0: no strength at all, the deviator vanishes.
  const DpConstants none = dp_constants(0.0, 0.0, 0.0);
  const DpReturn z = return_map(Sym3{{-5, -1, -3, 2, 0, 0}}, none, kSoil.K, kSoil.G);
  EXPECT_EQ(z.branch, DpBranch::Scaled);
  EXPECT_EQ(invariant_J2(z.sigma), 0.0);
  EXPECT_NEAR(z.sigma.trace(), -9.0, 1e-15);
}

TEST(DruckerPrager, BuiScalingKeepsDeviatorDirectionAndI1) {
  // Bui's stress-scaling back multiplies s by r and leaves I1: s_mapped = r s_trial, Lode angle
  // unchanged, I1 unchanged (even with psi != 0). Tolerance: round-off (1e-12 relative).
  const DpConstants dp = dp_constants(11 * kPa, deg_to_rad(30), deg_to_rad(10));
  std::mt19937_64 rng(31);
  double worst_cos = 0, worst_lode = 0;
  int n = 0;
  for (int k = 0; k < 2000; ++k) {
    const Sym3 trial = random_stress(rng, -300 * kPa, -10 * kPa, 400 * kPa);
    const DpReturn r = return_map(trial, dp, kSoil.K, kSoil.G, DpReturnMode::BuiScaling);
    if (r.branch != DpBranch::Scaled) continue;
    ++n;
    const Sym3 st = deviator(trial), sm = deviator(r.sigma);
    const double rr = (-dp.alpha_phi * trial.trace() + dp.k_c) / std::sqrt(invariant_J2(trial));
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(sm.c[i], rr * st.c[i], 1e-12 * norm(st));
    ASSERT_NEAR(r.sigma.trace(), trial.trace(), 1e-12 * std::abs(trial.trace()));
    worst_cos = std::max(worst_cos, 1.0 - cosine(sm, st));
    worst_lode = std::max(worst_lode, std::abs(lode_angle(r.sigma) - lode_angle(trial)));
    // dlambda = (sqrt J2_trial - sqrt J2)/G = (1 - r) sqrt(J2_trial)/G.
    ASSERT_NEAR(r.dlambda, (1 - rr) * std::sqrt(invariant_J2(trial)) / kSoil.G,
                1e-12 * std::sqrt(invariant_J2(trial)) / kSoil.G);
  }
  std::printf("measured: %d scaled trials, max 1 - cos(s_map, s_trial) = %.2e, "
              "max Lode angle change = %.2e rad\n", n, worst_cos, worst_lode);
  EXPECT_GT(n, 500);
  EXPECT_LE(worst_cos, 1e-14);
  EXPECT_LE(worst_lode, 1e-7);  // acos near cos(3 theta) = +-1 turns 1e-16 into ~1e-8
}

TEST(DruckerPrager, ConsistentAssociatedReturnIsClosestPoint) {
  // psi = phi: the plastic strain C^-1 (trial - sigma) must be parallel to df/dsigma at the
  // returned stress (normality), so the stress correction is parallel to C : df/dsigma; and the
  // return is the projection in the energy norm: for every admissible sigma*,
  // (trial - sigma) : C^-1 : (sigma* - sigma) <= 0. Tolerances: 1e-12 on 1 - cos, and 1e-9 of
  // |trial - sigma| |sigma* - sigma| / G for the inequality (round-off in the products).
  const DpConstants dp = dp_constants(11 * kPa, deg_to_rad(30), deg_to_rad(30));
  const double K = kSoil.K, G = kSoil.G;
  std::mt19937_64 rng(42);
  double worst_cos = 0, worst_vi = -1e300;
  int n = 0;
  for (int k = 0; k < 2000; ++k) {
    const Sym3 trial = random_stress(rng, -300 * kPa, -10 * kPa, 400 * kPa);
    const DpReturn r = return_map(trial, dp, K, G, DpReturnMode::Consistent);
    if (r.branch != DpBranch::ConeReturn) continue;
    ++n;
    const Sym3 eps_p = plastic_strain_increment(trial, r.sigma, K, G);
    const Sym3 nf = yield_gradient(r.sigma, dp);
    worst_cos = std::max(worst_cos, 1.0 - cosine(eps_p, nf));
    const Sym3 dsig = sym_axpy(trial, -1.0, r.sigma);
    ASSERT_GT(cosine(dsig, stiffness(nf, K, G)), 1.0 - 1e-12);
    // Closed form dlambda = f_trial/(G + 9 K alpha^2), and eps_p = dlambda df/dsigma.
    ASSERT_NEAR(r.dlambda, r.f_trial / (G + 9 * K * dp.alpha_phi * dp.alpha_psi),
                1e-12 * r.f_trial / G);
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(eps_p.c[i], r.dlambda * nf.c[i], 1e-12 * norm(eps_p));
    for (int j = 0; j < 20; ++j) {
      const Sym3 other = return_map(random_stress(rng, -300 * kPa, 50 * kPa, 400 * kPa), dp, K, G,
                                    DpReturnMode::Consistent).sigma;
      const Sym3 dother = sym_axpy(other, -1.0, r.sigma);
      const double vi = ddot(eps_p, dother);  // (trial - sigma) : C^-1 : (sigma* - sigma)
      const double scale = norm(eps_p) * norm(dother);
      if (scale > 0) worst_vi = std::max(worst_vi, vi / scale);
      ASSERT_LE(vi, 1e-9 * scale);
    }
  }
  std::printf("measured: %d cone returns, max 1 - cos(deps_p, df/dsigma) = %.2e, "
              "max normalised (trial-sigma):C^-1:(sigma*-sigma) = %.3f (must be <= 0)\n",
              n, worst_cos, worst_vi);
  EXPECT_GT(n, 500);
  EXPECT_LE(worst_cos, 1e-12);
}

TEST(DruckerPrager, ConsistentReturnFlowsAlongPotential) {
  // psi = 0: the cone branch keeps I1 (no plastic volume change) and deps_eq = dlambda/sqrt(3)
  // (deps_p = dlambda s/(2 sqrt J2), |deps_p|^2 = dlambda^2/2). psi = 5 deg, phi = 30 deg:
  // deps_p = dlambda (alpha_psi I + s/(2 sqrt J2)), non-associated. Tolerances: round-off.
  const double K = kRods.K, G = kRods.G;
  std::mt19937_64 rng(5);
  for (double psi_deg : {0.0, 5.0}) {
    const DpConstants dp = dp_constants(11 * kPa, deg_to_rad(30), deg_to_rad(psi_deg));
    int n = 0;
    for (int k = 0; k < 1000; ++k) {
      const Sym3 trial = random_stress(rng, -300 * kPa, -10 * kPa, 400 * kPa);
      const DpReturn r = return_map(trial, dp, K, G, DpReturnMode::Consistent);
      if (r.branch != DpBranch::ConeReturn) continue;
      ++n;
      const Sym3 eps_p = plastic_strain_increment(trial, r.sigma, K, G);
      Sym3 ng = yield_gradient(r.sigma, dp);  // alpha_phi I + s/(2 sqrt J2) ...
      for (int i = 0; i < 3; ++i) ng.c[i] += dp.alpha_psi - dp.alpha_phi;  // ... -> dg/dsigma
      for (int i = 0; i < 6; ++i)
        ASSERT_NEAR(eps_p.c[i], r.dlambda * ng.c[i], 1e-12 * norm(eps_p));
      if (psi_deg == 0.0) {
        ASSERT_NEAR(r.sigma.trace(), trial.trace(), 1e-13 * std::abs(trial.trace()));
        ASSERT_NEAR(r.deps_eq, r.dlambda / std::sqrt(3.0), 1e-12 * r.deps_eq);
      } else {
        // Dilatancy under the elastic constraint adds compression: I1 drops by 9 K alpha_psi dl.
        ASSERT_NEAR(r.sigma.trace(), trial.trace() - 9 * K * dp.alpha_psi * r.dlambda,
                    1e-12 * std::abs(trial.trace()));
      }
    }
    EXPECT_GT(n, 200) << psi_deg;
  }
}

// ---- Rate form ------------------------------------------------------------------------------

TEST(DruckerPrager, JaumannElasticRateIsHooke) {
  // No spin, uniaxial strain rate 1e-3/s along x: dsigma_xx = (K + 4G/3) eps_dot,
  // dsigma_yy = dsigma_zz = (K - 2G/3) eps_dot; a pure shear rate gives 2G eps_dot_xy.
  const double K = kSoil.K, G = kSoil.G;
  const Sym3 rate =
      jaumann_elastic_rate(Sym3::isotropic(-50 * kPa), diag(1e-3, 0, 0), Spin3{}, K, G);
  EXPECT_NEAR(rate.c[0], (K + 4 * G / 3) * 1e-3, 1e-9);
  EXPECT_NEAR(rate.c[1], (K - 2 * G / 3) * 1e-3, 1e-9);
  EXPECT_NEAR(rate.c[2], (K - 2 * G / 3) * 1e-3, 1e-9);
  const Sym3 shear = jaumann_elastic_rate(Sym3{}, Sym3{{0, 0, 0, 2e-3, 0, 0}}, Spin3{}, K, G);
  EXPECT_NEAR(shear.c[3], 2 * G * 2e-3, 1e-9);
  EXPECT_EQ(shear.c[0], 0.0);
  // strain_rate / spin_rate split a velocity gradient exactly.
  Eigen::Matrix3d L;
  L << 1, 2, 3, 4, 5, 6, 7, 8, 10;
  const Eigen::Matrix3d back = to_matrix(strain_rate(L)) + to_matrix(spin_rate(L));
  EXPECT_LT((back - L).cwiseAbs().maxCoeff(), 1e-15);
}

namespace {

// Midpoint (RK2) integration of the Jaumann rotation alone over n steps of dt: second order,
// like the predictor-corrector of core/integrator.hpp.
Sym3 rotate_by_rate(Sym3 s, const Spin3& w, double dt, int n) {
  for (int k = 0; k < n; ++k) {
    const Sym3 half = sym_axpy(s, 0.5 * dt, jaumann_rotation(s, w));
    s = sym_axpy(s, dt, jaumann_rotation(half, w));
  }
  return s;
}

double max_abs_diff(const Sym3& a, const Sym3& b) {
  double m = 0;
  for (int i = 0; i < 6; ++i) m = std::max(m, std::abs(a.c[i] - b.c[i]));
  return m;
}

}  // namespace

TEST(DruckerPrager, JaumannRateTurnsStressWithRigidSpin) {
  // Rigid rotation v = Omega x (axis a, rate Omega = 2 rad/s) for t = 0.8 s, 1.6 rad: eps_dot = 0,
  // spin from the velocity gradient. The exact stress is R sigma0 R^T, R = exp(W t).
  // Midpoint error estimate: the stress modes turn at up to 2 Omega, phase error
  // (2 Omega t)(2 Omega dt)^2/6 = 3.2 * (2e-3)^2/6 = 2.1e-6 relative for dt = 5e-4 s (1600 steps);
  // the norm (J2) drifts by n (2 Omega dt)^4/4 = 6.4e-9. Tolerances: 5e-6 of |sigma0| on the
  // components, 1e-7 on J2 and det, round-off (1e-13) on I1 (tr(W s - s W) = 0 exactly).
  const Sym3 s0{{-120 * kPa, -40 * kPa, -70 * kPa, 25 * kPa, -10 * kPa, 15 * kPa}};
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2).normalized();
  const double Omega = 2.0, T = 0.8;
  Eigen::Matrix3d W;  // L for v = Omega a x x
  W << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  W *= Omega;
  const Spin3 w = spin_rate(W);
  EXPECT_LT((to_matrix(w) - W).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(Omega * T, axis).toRotationMatrix();
  const Sym3 exact = to_sym3(R * to_matrix(s0) * R.transpose());

  const Sym3 s1 = rotate_by_rate(s0, w, T / 1600, 1600);
  const Sym3 s2 = rotate_by_rate(s0, w, T / 3200, 3200);
  const double e1 = max_abs_diff(s1, exact), e2 = max_abs_diff(s2, exact);
  const double mag = norm(s0);
  const double dJ2 = std::abs(invariant_J2(s1) / invariant_J2(s0) - 1);
  const double det0 = to_matrix(s0).determinant();
  const double ddet = std::abs(to_matrix(s1).determinant() / det0 - 1);
  std::printf("measured: component error %.2e (dt), %.2e (dt/2), ratio %.2f; "
              "rel. drift J2 %.2e, det %.2e, I1 %.2e; max component change %.3f |sigma0|\n",
              e1 / mag, e2 / mag, e1 / e2, dJ2, ddet, std::abs(s1.trace() / s0.trace() - 1),
              max_abs_diff(s1, s0) / mag);
  EXPECT_LE(e1, 5e-6 * mag);
  EXPECT_NEAR(e1 / e2, 4.0, 0.2);  // second order
  EXPECT_NEAR(s1.trace(), s0.trace(), 1e-13 * mag);
  EXPECT_LE(dJ2, 1e-7);
  EXPECT_LE(ddet, 1e-7);
  EXPECT_GT(max_abs_diff(s1, s0), 0.3 * mag);  // the components did rotate

  // Plane strain, spin about z by +45 deg (counter-clockwise, v = (-Omega y, Omega x)): a
  // uniaxial sigma_xx = S turns into R diag(S, 0) R^T, xx = yy = xy = S/2 (xy = -S/2 would mean
  // the stress turns against the material); sigma_zz is untouched (exactly).
  Eigen::Matrix3d Lz = Eigen::Matrix3d::Zero();
  Lz(0, 1) = -Omega;
  Lz(1, 0) = Omega;
  const double eighth = std::acos(-1.0) / 4 / Omega, S = -100 * kPa;
  const Sym3 u = rotate_by_rate(diag(S, 0, -30 * kPa), spin_rate(Lz), eighth / 1000, 1000);
  for (int i : {0, 1, 3}) EXPECT_NEAR(u.c[i], S / 2, 5e-6 * std::abs(S)) << i;
  EXPECT_EQ(u.c[2], -30 * kPa);
  EXPECT_EQ(u.c[4], 0.0);
  EXPECT_EQ(u.c[5], 0.0);
}

TEST(DruckerPrager, BuiPlasticRateKeepsStressOnCone) {
  // Seed Eq. 11-12: on the cone and loading (lambda_dot > 0), df/dt = df/dsigma : dsigma/dt = 0
  // exactly in exact arithmetic (the rotation terms drop because df/dsigma commutes with sigma).
  // Tolerance 1e-12 of |df/dsigma : elastic rate|. Over a finite step f grows as dt^2: halving
  // dt must quarter f (ratio within 4 +- 0.1).
  const DpConstants dp = dp_constants(11 * kPa, deg_to_rad(25), deg_to_rad(5));
  const double K = kRods.K, G = kRods.G;
  std::mt19937_64 rng(12);
  double worst = 0;
  int loading = 0;
  for (int k = 0; k < 500; ++k) {
    const Sym3 sigma = on_cone(rng, -200 * kPa * (k + 1) / 500.0, dp);
    // Loading: strain rate along df/dsigma plus noise; spin random.
    const Sym3 n = yield_gradient(sigma, dp);
    const Sym3 eps = sym_axpy(sym_scale(n, 1e-3 / norm(n)), 3e-4, random_stress(rng, -1, 1, 1));
    const Spin3 w{0.3 * (k % 7 - 3), 0.1 * (k % 5 - 2), 0.2 * (k % 3 - 1)};
    const DpRate r = bui_plastic_rate(sigma, eps, w, dp, K, G);
    const Sym3 el = jaumann_elastic_rate(sigma, eps, w, K, G);
    if (r.lambda_dot <= 0) continue;
    ++loading;
    const double df = ddot(n, r.dsigma_dt), df_el = ddot(n, el);
    ASSERT_GT(df_el, 0.0);
    worst = std::max(worst, std::abs(df) / df_el);
    ASSERT_LE(std::abs(df), 1e-12 * df_el);
    if (k == 0) {
      // Finite steps: f(sigma + dt rate) = O(dt^2), while the elastic rate alone gives O(dt).
      const double dt = 1e-3;
      const double f1 = yield_f(sym_axpy(sigma, dt, r.dsigma_dt), dp);
      const double f2 = yield_f(sym_axpy(sigma, dt / 2, r.dsigma_dt), dp);
      std::printf("measured: f after dt %.3e Pa, after dt/2 %.3e Pa, ratio %.3f; "
                  "elastic-only f after dt %.3e Pa\n",
                  f1, f2, f1 / f2, yield_f(sym_axpy(sigma, dt, el), dp));
      EXPECT_NEAR(f1 / f2, 4.0, 0.1);
    }
  }
  std::printf("measured: %d loading states, max |df/dt| / (df/dsigma : elastic rate) = %.2e\n",
              loading, worst);
  EXPECT_GT(loading, 450);
  // Unloading (strain rate against df/dsigma) and states inside the cone are elastic.
  const Sym3 on = on_cone(rng, -100 * kPa, dp);
  const Sym3 n = yield_gradient(on, dp);
  const DpRate un = bui_plastic_rate(on, sym_scale(n, -1e-3), Spin3{}, dp, K, G);
  EXPECT_EQ(un.lambda_dot, 0.0);
  const Sym3 inside = sym_add(sym_scale(deviator(on), 0.5), Sym3::isotropic(on.mean()));
  EXPECT_EQ(bui_plastic_rate(inside, sym_scale(n, 1e-3), Spin3{}, dp, K, G).lambda_dot, 0.0);
  // At the apex of a c = 0 soil (sigma = 0, sqrt(J2) = 0) the rate is finite.
  const DpConstants rods = dp_constants(0.0, deg_to_rad(19.8), 0.0);
  const Sym3 eps_a{{1e-3, -2e-3, 0, 5e-4, 0, 0}};
  const DpRate a = bui_plastic_rate(Sym3{}, eps_a, Spin3{}, rods, K, G);
  for (double x : a.dsigma_dt.c) EXPECT_TRUE(std::isfinite(x));
}
