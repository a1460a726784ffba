// Drucker-Prager with a return map: the stress is advanced with the elastic Jaumann rate and
// returned to the cone after each update, by Bui's tension cracking and deviator scaling
// (plasticity="return-bui") or by the closest point in the energy norm (plasticity=
// "return-consistent"), soil/drucker_prager.hpp's return_map. <soil model="drucker-prager">.
#pragma once
#include "soil/models/drucker_prager_cone.hpp"
#include "soil/models/stress_update.hpp"

namespace talus::soil {

class DruckerPragerReturn : public DruckerPragerCone {
 public:
  DruckerPragerReturn(const SoilParams& p, DpReturnMode mode) : DruckerPragerCone(p), mode_(mode) {}
  void log_config(std::ostream& os) const override;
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
  DpReturnMode mode_;
};

}  // namespace talus::soil
