// The mu(I) friction of dense granular flow (Jop, Forterre & Pouliquen 2006) on the
// Drucker-Prager cone: each particle's cone is fitted, with the material's own rule, to
// tan phi(I) = mu_s + dmu / (1 + I0 / I) at the inertial number of its strain rate and mean
// pressure in the rate pass (soil/mu_i_friction.hpp), and the update that follows returns to
// that cone. The stress rate is Bui's rate form (plasticity="bui-rate") or the elastic one with
// a return map. <soil model="mu-i" grain_d="..." dmu="..." i0="...">. A strength reduction
// would change phi as well; the model refuses it.
#pragma once
#include <vector>

#include "soil/models/stress_update.hpp"
#include "soil/mu_i_friction.hpp"
#include "soil/soil_model.hpp"
#include "soil/soil_params.hpp"

namespace talus::soil {

class MuIFriction : public SoilModel {
 public:
  MuIFriction(const SoilParams& p, const MuIParams& m, SoilPlasticity plasticity)
      : p_(p), m_(m), el_(p.moduli()), plasticity_(plasticity), mu_s_(std::tan(p.phi)) {
    cone_ = p_.dp_reduced(1.0);
  }
  std::string name() const override { return "mu-i"; }
  void log_config(std::ostream& os) const override;
  void set_strength_factor(double F) override;
  const DpConstants& cone() const override { return cone_; }
  void begin_rates(std::size_t n) override { cone_i_.resize(n); }
  Sym3 stress_rate(std::size_t i, const Sym3& sigma, double, const Sym3& eps_dot, const Spin3& omega,
                   double& lambda_dot) override {
    const double I = inertial_number(shear_rate(eps_dot), -sigma.trace() / 3.0, m_.d, p_.rho);
    cone_i_[i] = dp_constants_at_friction(p_.c, mu_of_I(mu_s_, m_, I), cone_.alpha_psi, p_.fit);
    return cone_stress_rate(plasticity_, sigma, eps_dot, omega, cone_i_[i], el_, lambda_dot);
  }
  // The cones of the last rate pass, where it covered the same particles; the static cone
  // before the first.
  void begin_update(std::size_t n) override { per_particle_ = cone_i_.size() == n; }
  double admissible(std::size_t i, Sym3& sigma, double) const override {
    return return_to_cone(sigma, per_particle_ ? cone_i_[i] : cone_, el_, return_mode(plasticity_));
  }
  double flow_norm() const override { return cone_flow_norm(cone_); }

 private:
  SoilParams p_;
  MuIParams m_;
  ElasticModuli el_;
  SoilPlasticity plasticity_;
  double mu_s_;
  DpConstants cone_;               // the static cone (I = 0)
  std::vector<DpConstants> cone_i_;  // each particle's cone at its I, from the last rate pass
  bool per_particle_ = false;
};

}  // namespace talus::soil
