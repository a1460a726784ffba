// What the two Drucker-Prager models with a constant friction angle share: the material's
// parameters, its elastic moduli, and the cone in force under a strength reduction F
// (c / F, tan phi / F, tan psi / F).
#pragma once
#include "soil/soil_model.hpp"
#include "soil/soil_params.hpp"

namespace talus::soil {

class DruckerPragerCone : public SoilModel {
 public:
  std::string name() const override { return "drucker-prager"; }
  void set_strength_factor(double F) override { cone_ = p_.dp_reduced(F); }
  const DpConstants& cone() const override { return cone_; }

 protected:
  explicit DruckerPragerCone(const SoilParams& p) : p_(p), el_(p.moduli()), cone_(p.dp_reduced(1.0)) {}
  SoilParams p_;
  ElasticModuli el_;
  DpConstants cone_;
};

}  // namespace talus::soil
