// The registered soil models (soil/soil_model.hpp, soil/models/): each made from a <soil>
// element by its factory, each checked against the pure laws it wraps (soil/drucker_prager.hpp,
// soil/mu_i_friction.hpp), and the registry's names and errors.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "core/config.hpp"
#include "core/errors.hpp"
#include "core/xml_elem.hpp"
#include "soil/mu_i_friction.hpp"
#include "soil/soil_model.hpp"
#include "soil/models/dp_softening.hpp"
#include "soil/soil_params.hpp"
#include "soil/strain_softening.hpp"

namespace {

using talus::Sym3;
using talus::soil::DpConstants;
using talus::soil::SoilModel;
using talus::Spin3;

// parse_soil on one <soil> element given as text (2D, gravity down).
talus::SoilParams parse(const std::string& attrs) {
  static const std::string file = "test.xml";
  tinyxml2::XMLDocument doc;
  const std::string xml = "<soil name=\"s\" rho=\"2000\" E=\"1e7\" nu=\"0.3\" c=\"5000\" phi=\"30\" psi=\"0\" "
                          "cone=\"plane-strain-flow\" " + attrs + "/>";
  EXPECT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  talus::Constants c;
  return talus::parse_soil(talus::XmlElem(doc.FirstChildElement("soil"), &file), c);
}

Sym3 iso(double s) { return Sym3{{s, s, s, 0, 0, 0}}; }

// A strain rate of simple shear in x-y plus a little compression.
Sym3 shear_rate(double g) { return Sym3{{-0.1 * g, 0, 0, 0.5 * g, 0, 0}}; }

TEST(SoilModels, RegistryNamesAndDefault) {
  const auto names = talus::soil::soil_model_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "drucker-prager"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "mu-i"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "drucker-prager-softening"), names.end());
  EXPECT_EQ(talus::soil::find_soil_model("mohr-coulomb"), nullptr);
  const auto p = parse("");
  ASSERT_TRUE(p.model);
  EXPECT_EQ(p.model_name, "drucker-prager");
  EXPECT_EQ(p.model->name(), "drucker-prager");
  EXPECT_THROW(parse("model=\"mohr-coulomb\""), talus::InputError);
  EXPECT_THROW(parse("friction=\"mu-i\" grain_d=\"0.001\" dmu=\"0.26\" i0=\"0.279\""), talus::InputError);
  // A model's own attributes are unknown to another model.
  EXPECT_THROW(parse("dmu=\"0.26\""), talus::InputError);
}

// plasticity="bui-rate": the rate is bui_plastic_rate's on the material's cone, the return is
// Bui's scaling, and the flow norm is sqrt(2/3 (3 alpha_psi^2 + 1/2)).
TEST(SoilModels, DruckerPragerRateIsBuisRateForm) {
  auto p = parse("plasticity=\"bui-rate\"");
  SoilModel& m = *p.model;
  const DpConstants dp = p.dp_reduced(1.0);
  EXPECT_EQ(m.cone().alpha_phi, dp.alpha_phi);
  EXPECT_EQ(m.cone().k_c, dp.k_c);
  const auto el = p.moduli();
  // On the cone: sigma = -p I plus the shear that puts it there.
  Sym3 s = iso(-20000);
  s.c[3] = dp.k_c - dp.alpha_phi * s.trace();  // sqrt(J2) = |tau| for this state
  const Sym3 eps = shear_rate(1.0);
  const Spin3 w{};
  double lambda_dot = -1;
  const Sym3 ds = m.stress_rate(0, s, 0.0, eps, w, lambda_dot);
  const auto ref = talus::soil::bui_plastic_rate(s, eps, w, dp, el.K, el.G);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(ds.c[c], ref.dsigma_dt.c[c]);
  EXPECT_EQ(lambda_dot, ref.lambda_dot);
  EXPECT_GT(lambda_dot, 0.0);
  // Outside the cone: back on it.
  Sym3 out = s;
  out.c[3] *= 1.5;
  const double deps = m.admissible(0, out, 0.0);
  EXPECT_GT(deps, 0.0);
  EXPECT_NEAR(talus::soil::yield_f(out, dp), 0.0, 1e-9 * dp.k_c);
  EXPECT_DOUBLE_EQ(m.flow_norm(), std::sqrt(2.0 / 3.0 * (3 * dp.alpha_psi * dp.alpha_psi + 0.5)));
  // Strength reduction F = 2: c / 2 and tan(phi) / 2.
  m.set_strength_factor(2.0);
  EXPECT_EQ(m.cone().k_c, p.dp_reduced(2.0).k_c);
  EXPECT_LT(m.cone().alpha_phi, dp.alpha_phi);
}

// plasticity="return-consistent": the elastic Jaumann rate, no rate multiplier, and the closest
// point return.
TEST(SoilModels, DruckerPragerReturnIsElasticThenReturn) {
  auto p = parse("plasticity=\"return-consistent\"");
  SoilModel& m = *p.model;
  const auto el = p.moduli();
  const Sym3 s = iso(-20000);
  const Sym3 eps = shear_rate(1.0);
  const Spin3 w{};
  double lambda_dot = -1;
  const Sym3 ds = m.stress_rate(3, s, 0.0, eps, w, lambda_dot);
  const Sym3 ref = talus::soil::jaumann_elastic_rate(s, eps, w, el.K, el.G);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(ds.c[c], ref.c[c]);
  EXPECT_EQ(lambda_dot, 0.0);
  Sym3 trial = s;
  trial.c[3] = 40000;
  const auto r = talus::soil::return_map(trial, m.cone(), el.K, el.G, talus::soil::DpReturnMode::Consistent);
  const double deps = m.admissible(3, trial, 0.0);
  EXPECT_EQ(deps, r.deps_eq);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(trial.c[c], r.sigma.c[c]);
}

// mu(I): the cone of each particle follows tan phi(I) from its own strain rate and pressure in
// the rate pass, the update returns to that cone, and without a rate pass over the same
// particles it is the static cone. A strength reduction is refused.
TEST(SoilModels, MuIFrictionConePerParticle) {
  auto p = parse("model=\"mu-i\" grain_d=\"0.001\" dmu=\"0.26\" i0=\"0.279\"");
  SoilModel& m = *p.model;
  EXPECT_EQ(m.name(), "mu-i");
  const DpConstants st = p.dp_reduced(1.0);
  EXPECT_EQ(m.cone().alpha_phi, st.alpha_phi);
  m.begin_rates(2);
  const Sym3 s = iso(-20000);
  const Spin3 w{};
  double ld = 0;
  m.stress_rate(0, s, 0.0, shear_rate(0.0), w, ld);   // at rest: I = 0
  m.stress_rate(1, s, 0.0, shear_rate(50.0), w, ld);  // sheared fast
  const double gdot = talus::soil::shear_rate(shear_rate(50.0));
  const double I = talus::soil::inertial_number(gdot, 20000, 0.001, 2000);
  const double mu = talus::soil::mu_of_I(std::tan(p.phi), {0.001, 0.26, 0.279}, I);
  const DpConstants fast = talus::soil::dp_constants_at_friction(p.c, mu, st.alpha_psi, p.fit);
  ASSERT_GT(fast.alpha_phi, st.alpha_phi);
  // A shear stress between the two cones: inside the fast particle's, outside the static one.
  Sym3 between = s;
  between.c[3] = 0.5 * ((st.k_c - st.alpha_phi * s.trace()) + (fast.k_c - fast.alpha_phi * s.trace()));
  m.begin_update(2);
  Sym3 a = between, b = between;
  EXPECT_GT(m.admissible(0, a, 0.0), 0.0);   // particle 0 at I = 0: returned
  EXPECT_EQ(m.admissible(1, b, 0.0), 0.0);   // particle 1 at its I: inside
  EXPECT_EQ(b.c[3], between.c[3]);
  // Particles changed since the rate pass: the static cone for all.
  m.begin_update(3);
  Sym3 c = between;
  EXPECT_GT(m.admissible(1, c, 0.0), 0.0);
  EXPECT_THROW(m.set_strength_factor(1.5), talus::RunError);
  EXPECT_THROW(parse("model=\"mu-i\" grain_d=\"0.001\" dmu=\"0.26\" i0=\"0.279\" srf=\"1.5\""),
               talus::InputError);
}

// Strain softening: the peak cone at eps_p = 0, the residual one from eps_soft_end, the cone of
// c(eps_p), phi(eps_p) between; a strength reduction divides both.
TEST(SoilModels, SofteningConeFollowsPlasticStrain) {
  auto p = parse("model=\"drucker-prager-softening\" c_res=\"1000\" phi_res=\"20\" eps_soft_start=\"0.01\" "
                 "eps_soft_end=\"0.11\"");
  SoilModel& m = *p.model;
  EXPECT_EQ(m.name(), "drucker-prager-softening");
  const auto& sm = dynamic_cast<const talus::soil::DruckerPragerSoftening&>(m);
  const DpConstants peak = p.dp_reduced(1.0);
  EXPECT_EQ(m.cone().k_c, peak.k_c);
  EXPECT_NEAR(sm.cone_at(0.005).k_c, peak.k_c, 1e-9 * peak.k_c);
  const DpConstants res = talus::soil::dp_constants(1000, talus::soil::deg_to_rad(20), 0, p.fit);
  EXPECT_NEAR(sm.cone_at(0.5).k_c, res.k_c, 1e-9 * res.k_c);
  EXPECT_NEAR(sm.cone_at(0.5).alpha_phi, res.alpha_phi, 1e-12);
  const DpConstants mid = talus::soil::dp_constants(3000, talus::soil::deg_to_rad(25), 0, p.fit);
  EXPECT_NEAR(sm.cone_at(0.06).k_c, mid.k_c, 1e-9 * mid.k_c);
  EXPECT_NEAR(sm.cone_at(0.06).alpha_phi, mid.alpha_phi, 1e-12);
  // A stress inside the peak cone but outside the residual one is returned only when softened.
  Sym3 s = iso(-20000);
  s.c[3] = 0.5 * ((peak.k_c - peak.alpha_phi * s.trace()) + (res.k_c - res.alpha_phi * s.trace()));
  Sym3 a = s, b = s;
  EXPECT_EQ(m.admissible(0, a, 0.0), 0.0);
  EXPECT_GT(m.admissible(0, b, 1.0), 0.0);
  EXPECT_NEAR(talus::soil::yield_f(b, res), 0.0, 1e-9 * res.k_c);
  m.set_strength_factor(2.0);
  const DpConstants res2 = talus::soil::dp_constants_at_friction(500, std::tan(talus::soil::deg_to_rad(20)) / 2,
                                                                 0.0, p.fit);
  EXPECT_NEAR(sm.cone_at(1.0).k_c, res2.k_c, 1e-9 * res2.k_c);
  EXPECT_THROW(parse("model=\"drucker-prager-softening\" c_res=\"9000\" phi_res=\"20\" eps_soft_end=\"0.1\""),
               talus::InputError);  // c_res above the peak c
  EXPECT_THROW(parse("model=\"drucker-prager-softening\" c_res=\"100\" phi_res=\"20\""), talus::InputError);
  // No softening at all (residual = peak) is allowed, to the degree as written.
  EXPECT_NO_THROW(parse("model=\"drucker-prager-softening\" c_res=\"5000\" phi_res=\"30\" eps_soft_end=\"0.1\""));
  EXPECT_THROW(parse("model=\"drucker-prager-softening\" c_res=\"5000\" phi_res=\"30.5\" eps_soft_end=\"0.1\""),
               talus::InputError);
}

// A material point sheared at a constant rate to large strain (simple shear at constant volume,
// gamma_dot = 1/s, to gamma = 0.6, explicit steps of 1e-5 s as the soil module takes them: the
// rate, the update, the return). Once it yields, its strength sqrt(J2) must follow the law's
// k_c(eps_p) - alpha_phi(eps_p) I1 at its own plastic strain within 1 % all the way from the
// peak to the residual, and reach the residual.
TEST(SoilModels, SofteningPointShearedFollowsTheLawFromPeakToResidual) {
  auto p = parse("model=\"drucker-prager-softening\" c_res=\"1000\" phi_res=\"20\" eps_soft_start=\"0.02\" "
                 "eps_soft_end=\"0.2\"");
  SoilModel& m = *p.model;
  const auto& sm = dynamic_cast<const talus::soil::DruckerPragerSoftening&>(m);
  const double gdot = 1.0, dt = 1e-5;
  Sym3 eps_dot;
  eps_dot.c[3] = 0.5 * gdot;  // d/dx of v_x = gdot y: L_xy = gdot
  Spin3 w{};
  w.xy = 0.5 * gdot;            // omega_xy = (L_xy - L_yx) / 2
  Sym3 sigma = iso(-50000);
  double eps_p = 0, worst = 0, worst_at = 0;
  bool yielded = false;
  const double fn = m.flow_norm();
  for (int k = 0; k < 60000; ++k) {
    double ld = 0;
    const Sym3 ds = m.stress_rate(0, sigma, eps_p, eps_dot, w, ld);
    for (int c = 0; c < 6; ++c) sigma.c[c] += dt * ds.c[c];
    eps_p += m.admissible(0, sigma, eps_p) + ld * dt * fn;
    const DpConstants cone = sm.cone_at(eps_p);
    const double strength = cone.k_c - cone.alpha_phi * sigma.trace();
    const double err = std::sqrt(talus::soil::invariant_J2(sigma)) / strength - 1;
    if (ld > 0) yielded = true;
    if (yielded && std::abs(err) > std::abs(worst)) {
      worst = err;
      worst_at = eps_p;
    }
  }
  std::printf("measured: eps_p at gamma 0.6 = %.4f; worst sqrt(J2) against the law %+.3e at eps_p %.4f\n",
              eps_p, worst, worst_at);
  EXPECT_TRUE(yielded);
  EXPECT_GT(eps_p, 0.2);  // the residual reached
  EXPECT_LT(std::abs(worst), 0.01);
}

}  // namespace
