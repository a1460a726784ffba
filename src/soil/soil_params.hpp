// Parameters of an elastoplastic Drucker-Prager soil, <soil> in <materials>
// (docs/case-format.md). Angles are given in degrees in the XML and kept in radians here.
#pragma once
#include <string>

#include "core/config.hpp"
#include "core/xml_elem.hpp"
#include <memory>

#include "soil/drucker_prager.hpp"

namespace talus {
namespace soil {
class SoilModel;
}

enum class K0Mode { None, Jaky, Given };

struct SoilParams {
  std::string name;
  double rho = 0;       // kg/m^3
  double E = 0;         // Young's modulus (Pa)
  double nu = 0;        // Poisson's ratio
  double c = 0;         // cohesion (Pa)
  double phi = 0;       // friction angle (rad)
  double psi = 0;       // dilatancy angle (rad)
  soil::DpFit fit = soil::DpFit::PlaneStrain;
  // The constitutive model (<soil model="...">, soil/soil_model.hpp), made by its registered
  // factory from the element; each parse makes its own.
  std::string model_name = "drucker-prager";
  std::shared_ptr<soil::SoilModel> model;
  double visco = 0.1;       // Monaghan artificial viscosity alpha (the seed paper's 0.1)
  double visco_beta = 0.0;  // and beta (the seed paper's 0)
  double art_eps = 0;       // artificial stress epsilon (Gray et al. 2001); 0 = off
  double art_n = 0;         // its exponent; 0 = W(0)/W(dp) of the kernel
  double stress_diffusion = 0;  // Feng et al. 2021 zeta; 0 = off
  // Hourglass control: a viscosity nu = hourglass * c_p * h on the part of each pair's relative
  // velocity that the particles' velocity gradients do not explain (soil_module.cpp); 0 = off.
  double hourglass = 0;
  // The stress extrapolated into no-slip walls and rocks: Adami's isotropic hydrostatic term
  // only (false), or with the shear traction that equilibrium adds along the wall
  // (soil/wall_shear.hpp; wall_shear="equilibrium").
  bool wall_shear = false;
  // What a rock particle (a rigid body's, not a wall's) shows the soil: Adami's extrapolated
  // stress and mirrored velocity (false), or a skin (true, rock_stress="skin"): the body's own
  // velocity and a stress of its own that evolves as the soil's elastic law drives it
  // (soil/rock_skin.hpp).
  bool rock_skin = false;
  // Bonet & Lok 1999 corrected kernel gradient in the stress term of the momentum equation,
  // which makes the soil conserve angular momentum (docs/case-format.md); off by default.
  bool gradient_correction = false;
  K0Mode k0_mode = K0Mode::Jaky;
  double k0 = 0;            // the K0 used (Jaky: 1 - sin phi)
  double damping = 0;       // Bui & Fukagawa velocity damping xi; 0 = off
  double damping_until = 0; // damping applies while t < damping_until (s)
  // Strength reduction (Bui et al. 2011; Griffiths & Lane 1999): from t = srf_from on, the soil
  // has c / F, tan(phi) / F and tan(psi) / F, F rising linearly from 1 to srf over srf_ramp
  // seconds (0: at once) so that the drop in strength does not itself shake the slope. Before
  // srf_from, the geostatic stage runs with F = min(1, srf): a sweep value below 1 (a stronger
  // soil) applies from the start, so that the settling never sees a weaker soil than the one
  // tested.
  double srf = 1;
  double srf_from = 0;
  double srf_ramp = 0;

  double srf_at(double t) const;
  soil::DpConstants dp_reduced(double factor) const;

  soil::ElasticModuli moduli() const { return soil::elastic_moduli(E, nu); }
  // P-wave speed sqrt((K + 4G/3)/rho): the signal speed of the CFL condition.
  double p_wave_speed() const;
};

SoilParams parse_soil(const XmlElem& e, const Constants& c);

}  // namespace talus
