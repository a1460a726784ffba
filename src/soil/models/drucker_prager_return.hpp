// Drucker-Prager with a return map: the stress is advanced with the elastic Jaumann rate and
// returned to the cone after each update, by Bui's tension cracking and deviator scaling
// (plasticity="return-bui") or by the closest point in the energy norm (plasticity=
// "return-consistent"), soil/drucker_prager.hpp's return_map. <soil model="drucker-prager">.
#pragma once
#include "soil/models/stress_update.hpp"
#include "soil/soil_model.hpp"
#include "soil/soil_params.hpp"

namespace talus::soil {

class DruckerPragerReturn : public SoilModel {
 public:
  DruckerPragerReturn(const SoilParams& p, DpReturnMode mode) : p_(p), el_(p.moduli()), mode_(mode) {
    set_strength_factor(1.0);
  }
  std::string name() const override { return "drucker-prager"; }
  void log_config(std::ostream& os) const override;
  void set_strength_factor(double F) override { cone_ = p_.dp_reduced(F); }
  const DpConstants& cone() const override { return cone_; }
  Sym3 stress_rate(std::size_t, const Sym3& sigma, double, const Sym3& eps_dot, const Spin3& omega,
                   double& lambda_dot) override {
    return cone_stress_rate(SoilPlasticity::ReturnBui, sigma, eps_dot, omega, cone_, el_, lambda_dot);
  }
  double admissible(std::size_t, Sym3& sigma, double) const override {
    return return_to_cone(sigma, cone_, el_, mode_);
  }
  // The return gives the whole plastic strain; no rate part (lambda_dot = 0).
  double flow_norm() const override { return 0.0; }

 private:
  SoilParams p_;
  ElasticModuli el_;
  DpReturnMode mode_;
  DpConstants cone_;
};

}  // namespace talus::soil
