#include "rigid/rock_params.hpp"

#include <limits>

namespace talus {

RockParams parse_rock(const XmlElem& e, const Constants&) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  RockParams p;
  p.name = e.str("name");
  p.rho = e.num_in("rho", std::nullopt, 0, inf, true);
  p.E = e.num_in("E", 50e9, 0, inf, true);
  p.nu = e.num_in("nu", 0.25, -1, 0.5, true, true);
  p.restitution = e.num_in("restitution", 0.5, 0, 1, true);
  p.friction = e.num_in("friction", 0.65, 0, inf);
  p.noslip = e.choice("slip", "noslip", {"noslip", "freeslip"}) == "noslip";
  p.contact = e.choice("contact", "dem", {"dem", "none"}) == "dem";
  e.only_children({});
  e.finish();
  return p;
}

}  // namespace talus
