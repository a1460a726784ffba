// Module rigid/bodies: rocks as rigid bodies made of solid particles (issue "Rigid rocks in
// soil"; the seed's Eqs. 13-15). The continuum modules treat rock particles as moving walls
// (stress and velocity extrapolated onto them, Adami et al. 2012 with g - a_w) and write the
// reaction of each pair term into Simulation::solid_force, so the force on a rock particle is
// exactly minus what it exerts on its continuum neighbours. This module sums those forces into
// a force and a torque about each body's centre, adds gravity, steps the body with the core's
// drift-kick-drift scheme (rigid_predict / rigid_correct: second order, exact for constant
// loads) and puts each particle at x + R r_b with velocity V + Omega x r and acceleration
// A + alpha x r + Omega x (Omega x r). Rocks do not see each other or the walls here; contacts
// are the DEM issue's.
#pragma once
#include <vector>

#include "core/module.hpp"
#include "core/rigid_body_def.hpp"
#include "rigid/rigid_motion.hpp"
#include "rigid/rock_params.hpp"

namespace talus {

class Registry;

template <int D>
class BodiesModule final : public Module<D> {
 public:
  std::string name() const override { return "rigid/bodies"; }
  void setup(Simulation<D>& sim, bool fresh) override;
  void log_config(std::ostream& os) const override;
  void neighbours(Simulation<D>&) override {}
  void rates(Simulation<D>& sim) override;
  void predict(Simulation<D>& sim, double dt) override;
  void correct(Simulation<D>& sim, double dt) override;

  std::string state_name() const override { return "bodies"; }
  typename Module<D>::Fields state() const override;
  void restore_state(Simulation<D>& sim, const typename Module<D>::Fields& f) override;
  std::string series_name() const override { return "bodies"; }
  std::string series_header() const override;
  std::string series_rows(const Simulation<D>& sim) const override;

  // For the tests: the bodies now, and the continuum's load on each from the last evaluation.
  const std::vector<rigid::RigidBody<D>>& bodies() const { return body_; }
  const std::vector<rigid::RigidLoads<D>>& continuum_loads() const { return load_; }

 private:
  // Moves every body particle to where its body is; records the largest move for the grid.
  void place_particles(Simulation<D>& sim);
  // The loads that step body b: the continuum's plus gravity.
  rigid::RigidLoads<D> total_load(std::size_t b, const Vec<D>& gravity) const;
  void check_bodies(const Simulation<D>& sim) const;

  std::vector<RigidBodyDef> def_;
  std::vector<RockParams> rock_of_body_;
  std::vector<rigid::RigidBody<D>> body_, start_;
  std::vector<rigid::RigidLoads<D>> load_;  // from the continuum, latest evaluation
  std::vector<Vec<D>> x0_;                  // centres at t = 0, for the displacement output
  Vec<D> gravity_ = Vec<D>::Zero();
  std::vector<Vec<D>>* offset_ = nullptr;   // solids: body-frame offset from the centre
  std::vector<Vec<D>>* normal_b_ = nullptr; // solids: body-frame wall normal
};

void register_rigid(Registry& r);

}  // namespace talus
