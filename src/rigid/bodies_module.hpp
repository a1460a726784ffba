// Module rigid/bodies: rocks as rigid bodies made of solid particles (the seed paper's
// Eqs. 13-15). The continuum modules treat rock particles as moving walls
// (stress and velocity extrapolated onto them, Adami et al. 2012 with g - a_w) and write the
// reaction of each pair term into Simulation::solid_force, so the force on a rock particle is
// exactly minus what it exerts on its continuum neighbours. A body with a prescribed motion
// (<motion>, prescribed_motion.hpp) follows it instead while it is driven, and bodies.csv
// gives the load its drive applies. This module sums those forces into
// a force and a torque about each body's centre, adds gravity, steps the body with the core's
// drift-kick-drift scheme (rigid_predict / rigid_correct: second order, exact for constant
// loads) and puts each particle at x + R r_b with velocity V + Omega x r and acceleration
// A + alpha x r + Omega x (Omega x r).
//
// DEM contacts between bodies and with walls (dem_contacts.hpp) act inside the body update:
// when a contact may occur during the step, the predictor and the corrector each integrate
// the bodies in sub-steps short enough for the stiffest possible contact (a thirtieth of its
// contact time), with the continuum's load of that stage held fixed and the contact forces
// evaluated at every sub-step (the same drift-kick-drift, so a sub-stepped free flight is
// still exact). The predictor's sub-steps work on a copy of the contact histories; the
// corrector's are kept. Without a possible contact a step is one plain rigid step.
#pragma once
#include <vector>

#include "core/module.hpp"
#include "core/rigid_body_def.hpp"
#include "rigid/dem_contacts.hpp"
#include "rigid/prescribed_motion.hpp"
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
  typename Module<D>::Figures config_figures() const override;
  void neighbours(Simulation<D>&) override {}
  void rates(Simulation<D>& sim) override;
  void predict(Simulation<D>& sim, double dt) override;
  void correct(Simulation<D>& sim, double dt) override;
  // "dkd": the same predictor (the half step, with the loads of the last force evaluation) and
  // corrector (the whole step from the start, with the half step's loads): position Verlet.
  bool supports_dkd() const override { return true; }

  std::string state_name() const override { return "bodies"; }
  typename Module<D>::Fields state() const override;
  void restore_state(Simulation<D>& sim, const typename Module<D>::Fields& f) override;
  std::vector<std::string> series_names() const override;
  std::string series_header(std::size_t k) const override;
  std::string series_rows(std::size_t k, const Simulation<D>& sim) const override;
  void log_summary(std::ostream& os) const override;
  typename Module<D>::Figures summary_figures() const override;

  // For the tests: the bodies now, and the continuum's load on each from the last evaluation.
  const std::vector<rigid::RigidBody<D>>& bodies() const { return body_; }
  const std::vector<rigid::RigidLoads<D>>& continuum_loads() const { return load_; }
  const rigid::DemContacts<D>& contacts() const { return dem_; }

 private:
  // Moves every body particle to where its body is; records the largest move for the grid.
  void place_particles(Simulation<D>& sim);
  // The loads that step body b: the continuum's plus gravity.
  rigid::RigidLoads<D> total_load(std::size_t b) const;
  void check_bodies(const Simulation<D>& sim) const;
  // Sub-stepped integration over T from the current state at time t0 (contacts evaluated each
  // sub-step; driven bodies follow their motion).
  void integrate_with_contacts(double t0, double T, bool keep);
  void setup_contacts(const Simulation<D>& sim);
  // Puts every driven body for which pick(b) holds in its prescribed state at time t.
  template <class Pick>
  void drive(double t, Pick&& pick);
  void drive(double t) {
    drive(t, [](std::size_t) { return true; });
  }
  // The force and torque that the prescribed motion of body b applies: M A - F and
  // I alpha (+ Omega x I Omega in 3D) - T, F and T all its other loads (zero for a free body).
  rigid::RigidLoads<D> drive_load(std::size_t b) const;

  std::vector<RigidBodyDef> def_;
  std::vector<RockParams> rock_of_body_;
  std::vector<rigid::RigidBody<D>> body_, start_;
  std::vector<rigid::RigidLoads<D>> load_;  // from the continuum, latest evaluation
  rigid::DemContacts<D> dem_;
  bool dem_on_ = false, substep_ = false;   // contacts built; this step needs sub-steps
  std::vector<rigid::RigidLoads<D>> contact_;       // contact loads, latest sub-step
  std::vector<rigid::RigidLoads<D>> contact_mean_;  // mean over the last corrector (impulse / dt)
  long steps_with_contacts_ = 0, substeps_ = 0, max_substeps_ = 0;
  double sub_dt_min_ = 0;
  double max_depth_ = 0;   // the deepest mean contact overlap (A / L) of the run
  std::vector<Vec<D>> x0_;                  // centres at t = 0, for the displacement output
  std::vector<rigid::Orientation<D>> q0_;   // orientations at t = 0, where a motion starts
  std::vector<const BodyMotion*> motion_;   // per body: its prescribed motion, or null
  std::vector<rigid::Kinematics<D>> kin_;   // per body: its prescribed state, latest drive()
  Vec<D> gravity_ = Vec<D>::Zero();
  std::vector<Vec<D>>* offset_ = nullptr;   // solids: body-frame offset from the centre
  std::vector<Vec<D>>* normal_b_ = nullptr; // solids: body-frame wall normal
};

void register_rigid(Registry& r);

}  // namespace talus
