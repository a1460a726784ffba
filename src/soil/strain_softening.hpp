// Strain softening of a Mohr-Coulomb soil: the cohesion and the friction angle fall linearly
// from their peak to their residual values as the accumulated equivalent plastic strain
// eps_p = integral of sqrt(2/3 deps_p : deps_p) grows from eps_start to eps_end, and stay
// residual beyond (the linear softening of slope analyses with a residual strength, e.g.
// Griffiths & Lane 1999's brittle soils, Potts, Dounias & Vaughan 1990). The angle falls
// linearly in degrees, as it is given. Pure functions, unit-tested in
// tests/unit/test_strain_softening.cpp; the model is soil/models/dp_softening.hpp.
#pragma once
#include <algorithm>

namespace talus::soil {

struct SofteningLaw {
  double c_peak = 0, c_res = 0;      // cohesion (Pa)
  double phi_peak = 0, phi_res = 0;  // friction angle (rad)
  double eps_start = 0;              // softening begins at this eps_p
  double eps_end = 0;                // and is complete here (> eps_start)
};

// How far softening has gone at eps_p: 0 up to eps_start, 1 from eps_end, linear between.
inline double softening_fraction(const SofteningLaw& law, double eps_p) {
  if (!(eps_p > law.eps_start)) return 0.0;
  if (eps_p >= law.eps_end) return 1.0;
  return (eps_p - law.eps_start) / (law.eps_end - law.eps_start);
}

// c(eps_p) and phi(eps_p).
inline double softened_cohesion(const SofteningLaw& law, double eps_p) {
  return law.c_peak + (law.c_res - law.c_peak) * softening_fraction(law, eps_p);
}
inline double softened_friction(const SofteningLaw& law, double eps_p) {
  return law.phi_peak + (law.phi_res - law.phi_peak) * softening_fraction(law, eps_p);
}

}  // namespace talus::soil
