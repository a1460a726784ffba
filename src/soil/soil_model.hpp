// A soil's constitutive model as a registered sub-model. The soil module owns the particles,
// the pair loops and the wall terms; per particle it hands the model the stress, the
// accumulated plastic strain, the strain rate and the spin, and takes back the stress rate (the
// rate pass) and the stress returned to the yield surface (after each explicit update). A
// model registers a name that <soil model="..."> picks, and a factory that reads its own
// attributes of <soil>; adding one touches no loop of the module (docs/design.md, "Adding a
// soil model").
#pragma once
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/xml_elem.hpp"
#include "soil/drucker_prager.hpp"

namespace talus {
struct SoilParams;

namespace soil {

class SoilModel {
 public:
  virtual ~SoilModel() = default;
  // The registered name, and the model's lines of run.log (two-space indent, one per setting).
  virtual std::string name() const = 0;
  virtual void log_config(std::ostream& os) const = 0;
  // Strength reduction: the strength in force is the material's with c / F, tan(phi) / F and
  // tan(psi) / F. Called before the first step and whenever F changes.
  virtual void set_strength_factor(double F) = 0;
  // The cone in force for soil without plastic strain (the geostatic start, the walls' limit).
  virtual const DpConstants& cone() const = 0;
  // The rate pass over n particles begins: a model with per-particle state sizes it here.
  virtual void begin_rates(std::size_t /*n*/) {}
  // Particle i in the rate pass: the stress rate (tension positive) from the strain rate and
  // the spin, and the plastic multiplier rate lambda_dot that the plastic strain integrates
  // (0 for a model that returns to the cone instead). May keep per-particle state for the
  // update that follows.
  virtual Sym3 stress_rate(std::size_t i, const Sym3& sigma, double eps_p, const Sym3& eps_dot,
                           const Spin3& omega, double& lambda_dot) = 0;
  // An explicit update of n particles begins (the predictor's or the corrector's).
  virtual void begin_update(std::size_t /*n*/) {}
  // After the update: particle i's stress back on or inside its yield surface; returns the
  // equivalent plastic strain increment of the return.
  virtual double admissible(std::size_t i, Sym3& sigma, double eps_p) const = 0;
  // sqrt(2/3) |dg/dsigma| of the flow rule: the equivalent plastic strain rate per unit
  // lambda_dot.
  virtual double flow_norm() const = 0;
};

// A factory gets the soil's common parameters (elastic constants, c, phi, psi, the cone fit)
// and the <soil> element, reads its own attributes from it and fails there on bad ones.
using SoilModelFactory =
    std::function<std::unique_ptr<SoilModel>(const SoilParams& p, const XmlElem& e)>;

struct SoilModelType {
  std::string name;
  std::string summary;  // one line, for the error that lists the models
  SoilModelFactory make;
};

// The registry of models by name. The built-in models register themselves on first use
// (soil/models/builtin_models.cpp, one line each).
void register_soil_model(SoilModelType t);
const SoilModelType* find_soil_model(const std::string& name);
std::vector<std::string> soil_model_names();

}  // namespace soil
}  // namespace talus
