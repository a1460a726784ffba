#include "soil/models/stress_update.hpp"

namespace talus::soil {

const char* plasticity_name(SoilPlasticity p) {
  switch (p) {
    case SoilPlasticity::BuiRate: return "bui-rate";
    case SoilPlasticity::ReturnBui: return "return-bui";
    case SoilPlasticity::ReturnConsistent: return "return-consistent";
  }
  return "?";
}

SoilPlasticity parse_plasticity(const XmlElem& e) {
  const std::string pl = e.choice("plasticity", "bui-rate", {"bui-rate", "return-bui", "return-consistent"});
  return pl == "bui-rate"     ? SoilPlasticity::BuiRate
         : pl == "return-bui" ? SoilPlasticity::ReturnBui
                              : SoilPlasticity::ReturnConsistent;
}

}  // namespace talus::soil
