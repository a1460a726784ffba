// How a Drucker-Prager-family model keeps the stress on or inside its cone, the `plasticity`
// attribute of <soil> (docs/case-format.md, "Plasticity").
#pragma once
#include <cmath>

#include "core/xml_elem.hpp"
#include "soil/drucker_prager.hpp"

namespace talus::soil {

enum class SoilPlasticity {
  BuiRate,           // "bui-rate": Bui 2008 rate form, then tension cracking + scaling
  ReturnBui,         // "return-bui": elastic Jaumann trial, then tension cracking + scaling
  ReturnConsistent,  // "return-consistent": elastic trial, closest-point return
};

const char* plasticity_name(SoilPlasticity p);
SoilPlasticity parse_plasticity(const XmlElem& e);  // the attribute, default bui-rate

// The return map of a plasticity mode: the closest point for return-consistent, Bui's tension
// cracking and scaling otherwise.
inline DpReturnMode return_mode(SoilPlasticity p) {
  return p == SoilPlasticity::ReturnConsistent ? DpReturnMode::Consistent : DpReturnMode::BuiScaling;
}

// The stress rate on the cone dp: Bui's rate form (bui-rate), with its plastic multiplier rate,
// or the elastic Jaumann rate (the return modes; lambda_dot = 0).
inline Sym3 cone_stress_rate(SoilPlasticity p, const Sym3& sigma, const Sym3& eps_dot, const Spin3& omega,
                             const DpConstants& dp, const ElasticModuli& el, double& lambda_dot) {
  if (p == SoilPlasticity::BuiRate) {
    const DpRate r = bui_plastic_rate(sigma, eps_dot, omega, dp, el.K, el.G);
    lambda_dot = r.lambda_dot;
    return r.dsigma_dt;
  }
  lambda_dot = 0;
  return jaumann_elastic_rate(sigma, eps_dot, omega, el.K, el.G);
}

// sigma returned onto the cone dp in place; the equivalent plastic strain increment.
inline double return_to_cone(Sym3& sigma, const DpConstants& dp, const ElasticModuli& el, DpReturnMode mode) {
  const DpReturn r = return_map(sigma, dp, el.K, el.G, mode);
  sigma = r.sigma;
  return r.deps_eq;
}

// sqrt(2/3) |dg/dsigma| for g = alpha_psi I1 + sqrt(J2): |dg/dsigma|^2 = 3 alpha_psi^2 + 1/2.
inline double cone_flow_norm(const DpConstants& dp) {
  return std::sqrt(2.0 / 3.0 * (3 * dp.alpha_psi * dp.alpha_psi + 0.5));
}

}  // namespace talus::soil
