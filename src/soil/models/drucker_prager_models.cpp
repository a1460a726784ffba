// <soil model="drucker-prager">: the rate form or a return map, as `plasticity` says.
#include <ostream>

#include "soil/models/drucker_prager_rate.hpp"
#include "soil/models/drucker_prager_return.hpp"
#include "soil/models/stress_update.hpp"

namespace talus::soil {

namespace {

void log_cone(std::ostream& os, const DpConstants& dp) {
  os << "  Drucker-Prager cone = " << dp_fit_name(dp.fit) << ": alpha_phi = " << dp.alpha_phi
     << ", k_c = " << dp.k_c << " Pa, alpha_psi = " << dp.alpha_psi << "\n";
}

}  // namespace

void DruckerPragerRate::log_config(std::ostream& os) const {
  log_cone(os, cone_);
  os << "  model = drucker-prager, plasticity = bui-rate (Bui 2008's rate form, then scaling back to the cone)\n";
}

void DruckerPragerReturn::log_config(std::ostream& os) const {
  log_cone(os, cone_);
  os << "  model = drucker-prager, plasticity = "
     << (mode_ == DpReturnMode::Consistent ? "return-consistent (elastic trial, closest-point return)"
                                           : "return-bui (elastic trial, tension cracking and scaling)")
     << "\n";
}

void register_drucker_prager_model() {
  register_soil_model(
      {"drucker-prager", "elastic-perfectly plastic Drucker-Prager (plasticity: bui-rate, return-bui, return-consistent)",
       [](const SoilParams& p, const XmlElem& e) -> std::unique_ptr<SoilModel> {
         switch (parse_plasticity(e)) {
           case SoilPlasticity::BuiRate: return std::make_unique<DruckerPragerRate>(p);
           case SoilPlasticity::ReturnBui:
             return std::make_unique<DruckerPragerReturn>(p, DpReturnMode::BuiScaling);
           case SoilPlasticity::ReturnConsistent:
             return std::make_unique<DruckerPragerReturn>(p, DpReturnMode::Consistent);
         }
         return nullptr;
       }});
}

}  // namespace talus::soil
