// <soil model="drucker-prager-softening">: Drucker-Prager whose c and phi soften with the
// accumulated plastic strain.
#include "soil/models/dp_softening.hpp"

#include <limits>
#include <ostream>

namespace talus::soil {

void DruckerPragerSoftening::log_config(std::ostream& os) const {
  const DpConstants res = cone_at(law_.eps_end);
  os << "  Drucker-Prager cone = " << dp_fit_name(peak_.fit) << " at the peak: alpha_phi = " << peak_.alpha_phi
     << ", k_c = " << peak_.k_c << " Pa; residual: alpha_phi = " << res.alpha_phi << ", k_c = " << res.k_c
     << " Pa; alpha_psi = " << peak_.alpha_psi << "\n"
     << "  model = drucker-prager-softening: c " << law_.c_peak << " -> " << law_.c_res << " Pa, phi "
     << law_.phi_peak * 180 / 3.14159265358979323846 << " -> " << law_.phi_res * 180 / 3.14159265358979323846
     << " deg, linearly in eps_p from " << law_.eps_start << " to " << law_.eps_end
     << "; plasticity = " << plasticity_name(plasticity_) << "\n";
}

void register_dp_softening_model() {
  register_soil_model(
      {"drucker-prager-softening",
       "Drucker-Prager whose c and phi fall linearly with plastic strain (c_res, phi_res, eps_soft_start, eps_soft_end)",
       [](const SoilParams& p, const XmlElem& e) -> std::unique_ptr<SoilModel> {
         constexpr double inf = std::numeric_limits<double>::infinity();
         SofteningLaw law;
         law.c_peak = p.c;
         law.phi_peak = p.phi;
         law.c_res = e.num_in("c_res", std::nullopt, 0, p.c);
         // The bounds in degrees as written (phi in radians would round 15 deg to 14.99...).
         const double phi_res_deg = e.num_in("phi_res", std::nullopt, 0, e.num("phi"));
         law.phi_res = deg_to_rad(phi_res_deg);
         if (p.psi > law.phi_res)
           e.fail("attribute 'phi_res': " + e.str("phi_res") + " deg is below psi = " + e.str("psi", "0") +
                  " deg (the dilatancy angle cannot exceed the friction angle)");
         law.eps_start = e.num_in("eps_soft_start", 0.0, 0, inf);
         law.eps_end = e.num_in("eps_soft_end", std::nullopt, law.eps_start, inf, true);
         return std::make_unique<DruckerPragerSoftening>(p, law, parse_plasticity(e));
       }});
}

}  // namespace talus::soil
