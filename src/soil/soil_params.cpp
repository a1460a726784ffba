#include "soil/soil_params.hpp"

#include <cmath>
#include <limits>

#include "soil/soil_model.hpp"

namespace talus {

double SoilParams::p_wave_speed() const {
  const auto m = moduli();
  return std::sqrt((m.K + 4.0 * m.G / 3.0) / rho);
}

soil::DpConstants SoilParams::dp_reduced(double factor) const {
  // The reduced dilatancy follows the same rule, so that psi <= phi still holds.
  return soil::dp_constants(c / factor, std::atan(std::tan(phi) / factor),
                            std::atan(std::tan(psi) / factor), fit);
}

double SoilParams::srf_at(double t) const {
  if (srf <= 1) return srf;
  if (t < srf_from) return 1;
  if (srf_ramp <= 0 || t >= srf_from + srf_ramp) return srf;
  return 1 + (srf - 1) * (t - srf_from) / srf_ramp;
}

SoilParams parse_soil(const XmlElem& e, const Constants& cst) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  SoilParams p;
  p.name = e.str("name");
  p.rho = e.num_in("rho", std::nullopt, 0, inf, true);
  p.E = e.num_in("E", std::nullopt, 0, inf, true);
  p.nu = e.num_in("nu", std::nullopt, -1, 0.5, true, true);
  p.c = e.num_in("c", std::nullopt, 0, inf);
  const double phi_deg = e.num_in("phi", std::nullopt, 0, 90, false, true);
  const double psi_deg = e.num_in("psi", 0.0, 0, 90, false, true);
  if (psi_deg > phi_deg)
    e.fail("attribute 'psi': " + e.str("psi") + " deg exceeds phi = " + e.str("phi") +
           " deg (the dilatancy angle cannot exceed the friction angle)");
  p.phi = soil::deg_to_rad(phi_deg);
  p.psi = soil::deg_to_rad(psi_deg);
  p.fit = soil::dp_fit_from_name(e.choice("cone", "plane-strain", {"plane-strain", "plane-strain-flow", "outer", "inner"}));
  p.visco = e.num_in("visco", 0.1, 0, 10);
  p.visco_beta = e.num_in("visco_beta", 0.0, 0, 10);
  // Artificial stress is for cohesive soil: a cohesionless soil cannot carry tension at all
  // (the tension apex removes it), so the default follows c.
  p.art_eps = e.num_in("art_stress", p.c > 0 ? 0.5 : 0.0, 0, 10);
  p.art_n = e.num_in("art_stress_n", 0.0, 0, 20);
  p.stress_diffusion = e.num_in("stress_diffusion", 0.0, 0, 10);
  p.hourglass = e.num_in("hourglass", 0.0, 0, 1);
  p.wall_shear = e.choice("wall_shear", "adami", {"adami", "equilibrium"}) == "equilibrium";
  p.rock_skin = e.choice("rock_stress", "adami", {"adami", "skin"}) == "skin";
  p.gradient_correction = e.choice("gradient_correction", "none", {"none", "bonet-lok"}) == "bonet-lok";
  const std::string k0 = e.str("k0", "jaky");
  double k0v = 0;
  if (k0 == "jaky" || k0 == "none") {
    p.k0_mode = k0 == "jaky" ? K0Mode::Jaky : K0Mode::None;
    // Jaky's value also serves as the lateral lithostatic ratio of the stress diffusion.
    p.k0 = 1.0 - std::sin(p.phi);
  } else if (parse_double(k0, k0v)) {
    p.k0_mode = K0Mode::Given;
    p.k0 = e.num_in("k0", std::nullopt, 0, 10);
  } else {
    e.fail("attribute 'k0': expected jaky, none or a number, got \"" + k0 + "\"");
  }
  // The geostatic start and the lithostatic part of the stress diffusion measure depth along
  // the vertical axis (y in 2D, z in 3D). The start needs gravity with a downward vertical
  // component (a tilted gravity gives a layer's shear too); the diffusion needs it vertical.
  const int D = cst.dim;
  bool vertical_down = cst.gravity[D - 1] < 0;
  for (int a = 0; a < D - 1; ++a) vertical_down = vertical_down && cst.gravity[a] == 0;
  if (p.k0_mode != K0Mode::None && !(cst.gravity[D - 1] < 0) && cst.gravity.norm() > 0)
    e.fail("a K0 initial stress needs gravity with a component along -" + std::string(D == 2 ? "y" : "z") +
           "; use k0=\"none\"");
  // Without gravity there is no lithostatic part to remove.
  if (p.stress_diffusion > 0 && !vertical_down && cst.gravity.norm() > 0)
    e.fail("stress diffusion removes a lithostatic stress and needs gravity along -" +
           std::string(D == 2 ? "y" : "z") + " (or none)");
  p.damping = e.num_in("damping", 0.0, 0, 100);
  p.damping_until = e.num_in("damping_until", 0.0, 0, inf);
  if (p.damping > 0 && p.damping_until <= 0)
    e.fail("attribute 'damping' needs 'damping_until' (s): the damping must end before the dynamic phase");
  p.srf = e.num_in("srf", 1.0, 0, inf, true);
  p.srf_from = e.num_in("srf_from", 0.0, 0, inf);
  p.srf_ramp = e.num_in("srf_ramp", 0.0, 0, inf);
  if (e.has("friction"))
    e.fail("attribute 'friction': the mu(I) friction is a model now, model=\"mu-i\" (a constant friction is "
           "the default model, drucker-prager)");
  // The constitutive model last: its factory may check the settings above (mu-i refuses srf).
  p.model_name = e.str("model", "drucker-prager");
  const soil::SoilModelType* type = soil::find_soil_model(p.model_name);
  if (!type) {
    std::string names;
    for (const auto& n : soil::soil_model_names()) names += (names.empty() ? "" : ", ") + n;
    e.fail("attribute 'model': \"" + p.model_name + "\" is not one of: " + names);
  }
  p.model = type->make(p, e);
  e.only_children({});
  e.finish();
  return p;
}

}  // namespace talus
