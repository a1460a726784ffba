// Drucker-Prager with strain softening: the cone of each particle is fitted, with the
// material's own rule, to c(eps_p) and phi(eps_p) of its accumulated plastic strain
// (soil/strain_softening.hpp), in the rate pass and in the return after each update; the
// stress rate is Bui's rate form (plasticity="bui-rate") or the elastic one with a return map.
// A strength reduction F divides the peak and the residual strength alike (c / F, tan phi / F).
// <soil model="drucker-prager-softening" c_res="..." phi_res="..." eps_soft_start="..."
// eps_soft_end="...">, with c and phi the peak values.
#pragma once
#include <cmath>

#include "soil/models/stress_update.hpp"
#include "soil/soil_model.hpp"
#include "soil/soil_params.hpp"
#include "soil/strain_softening.hpp"

namespace talus::soil {

class DruckerPragerSoftening : public SoilModel {
 public:
  DruckerPragerSoftening(const SoilParams& p, const SofteningLaw& law, SoilPlasticity plasticity)
      : p_(p), law_(law), el_(p.moduli()), plasticity_(plasticity) {
    set_strength_factor(1.0);
  }
  std::string name() const override { return "drucker-prager-softening"; }
  void log_config(std::ostream& os) const override;
  void set_strength_factor(double F) override {
    f_ = F;
    peak_ = p_.dp_reduced(F);
  }
  const DpConstants& cone() const override { return peak_; }
  // The cone at plastic strain eps_p, with the strength reduction in force.
  DpConstants cone_at(double eps_p) const {
    return dp_constants_at_friction(softened_cohesion(law_, eps_p) / f_,
                                    std::tan(softened_friction(law_, eps_p)) / f_, peak_.alpha_psi, p_.fit);
  }
  Sym3 stress_rate(std::size_t, const Sym3& sigma, double eps_p, const Sym3& eps_dot, const Spin3& omega,
                   double& lambda_dot) override {
    return cone_stress_rate(plasticity_, sigma, eps_dot, omega, cone_at(eps_p), el_, lambda_dot);
  }
  double admissible(std::size_t, Sym3& sigma, double eps_p) const override {
    return return_to_cone(sigma, cone_at(eps_p), el_, return_mode(plasticity_));
  }
  double flow_norm() const override { return cone_flow_norm(peak_); }

 private:
  SoilParams p_;
  SofteningLaw law_;
  ElasticModuli el_;
  SoilPlasticity plasticity_;
  double f_ = 1;      // the strength reduction factor in force
  DpConstants peak_;  // the cone at eps_p = 0
};

}  // namespace talus::soil
