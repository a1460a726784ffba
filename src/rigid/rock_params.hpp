// The <rock> material: a rigid body material (each geometry fill is one body, src/rigid
// README). Density for the shape's mass; the contact material (E, nu, restitution, friction)
// is read and logged here and used by the DEM contacts (dem_contacts.hpp, part of module
// rigid/bodies); `slip` is how the soil (or fluid) sees the rock surface, as for a <wall>.
#pragma once
#include <string>

#include "core/config.hpp"
#include "core/xml_elem.hpp"

namespace talus {

struct RockParams {
  std::string name;
  double rho = 0;           // kg/m^3
  double E = 50e9;          // Young's modulus of the contact (Pa)
  double nu = 0.25;         // Poisson's ratio of the contact
  double restitution = 0.5; // normal coefficient of restitution
  double friction = 0.65;   // kinetic (Coulomb) friction coefficient
  bool noslip = true;       // the continuum's no-slip condition on the rock surface
  bool contact = true;      // DEM contacts with other bodies and walls (contact="dem")
};

// <rock name rho [E nu restitution friction slip]/>; every attribute checked.
RockParams parse_rock(const XmlElem& e, const Constants& c);

}  // namespace talus
