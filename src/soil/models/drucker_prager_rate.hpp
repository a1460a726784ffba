// Drucker-Prager with Bui et al. 2008's rate form (seed Eqs. 7-12): the plastic multiplier rate
// keeps the stress on the cone to first order (bui_plastic_rate), and after each update the
// drift off it is removed by Bui's tension cracking and deviator scaling. <soil model=
// "drucker-prager" plasticity="bui-rate">, the default.
#pragma once
#include "soil/models/drucker_prager_cone.hpp"
#include "soil/models/stress_update.hpp"

namespace talus::soil {

class DruckerPragerRate : public DruckerPragerCone {
 public:
  explicit DruckerPragerRate(const SoilParams& p) : DruckerPragerCone(p) {}
  void log_config(std::ostream& os) const override;
  Sym3 stress_rate(std::size_t, const Sym3& sigma, double, const Sym3& eps_dot, const Spin3& omega,
                   double& lambda_dot) override {
    return cone_stress_rate(SoilPlasticity::BuiRate, sigma, eps_dot, omega, cone_, el_, lambda_dot);
  }
  double admissible(std::size_t, Sym3& sigma, double) const override {
    return return_to_cone(sigma, cone_, el_, DpReturnMode::BuiScaling);
  }
  double flow_norm() const override { return cone_flow_norm(cone_); }
};

}  // namespace talus::soil
