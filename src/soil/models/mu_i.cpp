// <soil model="mu-i">: the mu(I) friction on the Drucker-Prager cone.
#include "soil/models/mu_i.hpp"

#include <limits>
#include <ostream>

#include "core/errors.hpp"
#include "soil/models/stress_update.hpp"

namespace talus::soil {

void MuIFriction::log_config(std::ostream& os) const {
  os << "  Drucker-Prager cone = " << dp_fit_name(cone_.fit) << " at I = 0: alpha_phi = " << cone_.alpha_phi
     << ", k_c = " << cone_.k_c << " Pa, alpha_psi = " << cone_.alpha_psi << "\n"
     << "  model = mu-i (Jop et al. 2006): tan phi = mu_s + dmu / (1 + I0 / I), I = |gamma_dot| d / "
        "sqrt(p / rho), mu_s = tan phi = "
     << mu_s_ << ", dmu = " << m_.dmu << ", I0 = " << m_.I0 << ", d = " << m_.d
     << " m; the cone follows phi(I) per particle; plasticity = " << plasticity_name(plasticity_) << "\n";
}

void MuIFriction::set_strength_factor(double F) {
  // parse refuses srf != 1, so only F = 1 reaches here.
  if (F != 1.0) throw RunError("soil model mu-i: no strength reduction (F = " + std::to_string(F) + ")");
}

void register_mu_i_model() {
  register_soil_model(
      {"mu-i", "Drucker-Prager whose friction grows with the inertial number (grain_d, dmu, i0)",
       [](const SoilParams& p, const XmlElem& e) -> std::unique_ptr<SoilModel> {
         constexpr double inf = std::numeric_limits<double>::infinity();
         MuIParams m;
         m.d = e.num_in("grain_d", std::nullopt, 0, inf, true);
         m.dmu = e.num_in("dmu", std::nullopt, 0, 10);
         m.I0 = e.num_in("i0", std::nullopt, 0, inf, true);
         // The reduced strength of a sweep and a friction that moves with the flow would each
         // change phi; Talus does not combine them.
         if (p.srf != 1) e.fail("model=\"mu-i\" cannot be combined with a strength reduction (srf)");
         return std::make_unique<MuIFriction>(p, m, parse_plasticity(e));
       }});
}

}  // namespace talus::soil
