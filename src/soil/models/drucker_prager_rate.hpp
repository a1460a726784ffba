// Drucker-Prager with Bui et al. 2008's rate form (seed Eqs. 7-12): the plastic multiplier rate
// keeps the stress on the cone to first order (bui_plastic_rate), and after each update the
// drift off it is removed by Bui's tension cracking and deviator scaling. <soil model=
// "drucker-prager" plasticity="bui-rate">, the default.
#pragma once
#include "soil/soil_model.hpp"
#include "soil/soil_params.hpp"

namespace talus::soil {

class DruckerPragerRate : public SoilModel {
 public:
  explicit DruckerPragerRate(const SoilParams& p) : p_(p), el_(p.moduli()) { set_strength_factor(1.0); }
  std::string name() const override { return "drucker-prager"; }
  void log_config(std::ostream& os) const override;
  void set_strength_factor(double F) override { cone_ = p_.dp_reduced(F); }
  const DpConstants& cone() const override { return cone_; }
  Sym3 stress_rate(std::size_t, const Sym3& sigma, double, const Sym3& eps_dot, const Spin3& omega,
                   double& lambda_dot) override {
    const DpRate r = bui_plastic_rate(sigma, eps_dot, omega, cone_, el_.K, el_.G);
    lambda_dot = r.lambda_dot;
    return r.dsigma_dt;
  }
  double admissible(std::size_t, Sym3& sigma, double) const override {
    const DpReturn r = return_map(sigma, cone_, el_.K, el_.G, DpReturnMode::BuiScaling);
    sigma = r.sigma;
    return r.deps_eq;
  }
  // g = alpha_psi I1 + sqrt(J2): |dg/dsigma|^2 = 3 alpha_psi^2 + 1/2.
  double flow_norm() const override {
    return std::sqrt(2.0 / 3.0 * (3 * cone_.alpha_psi * cone_.alpha_psi + 0.5));
  }

 private:
  SoilParams p_;
  ElasticModuli el_;
  DpConstants cone_;
};

}  // namespace talus::soil
