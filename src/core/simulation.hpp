// The state of a run and its time loop. The core knows no physics module by name: it owns the
// solid particles and the clock, calls each module's hooks once per stage, chooses dt, removes
// particles that leave the domain, and stops the run with a RunError when a guard trips.
#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/cell_grid.hpp"
#include "core/config.hpp"
#include "core/module.hpp"
#include "core/particle_set.hpp"
#include "core/periodic.hpp"
#include "core/rigid_body_def.hpp"
#include "core/vec.hpp"

namespace talus {

struct StepStats {
  double dt_min = 0, dt_max = 0, dt_sum = 0;
  long steps = 0;
  void add(double dt) {
    if (steps == 0 || dt < dt_min) dt_min = dt;
    if (dt > dt_max) dt_max = dt;
    dt_sum += dt;
    ++steps;
  }
};

// Wall seconds spent in each phase of the step, for run.log and the benchmarks.
// module[k]: the seconds in modules[k]'s hooks (neighbours, prepare, rates, predict, correct),
// across the phases: what each kind of physics costs (the rigid bodies' DEM sub-steps are
// in rigid/bodies' correct).
struct PhaseTimes {
  double neighbours = 0, prepare = 0, rates = 0, integrate = 0, output = 0;
  std::vector<double> module;
  double total() const { return neighbours + prepare + rates + integrate + output; }
};

template <int D>
class Simulation {
 public:
  Simulation(const Constants& c, std::vector<MaterialDef> materials, const Execution& ex,
             const Vec<D>& lo, const Vec<D>& hi, bool periodic_x = false);

  // --- configuration (read-only for modules) ---
  Constants constants;
  std::vector<MaterialDef> materials;
  Execution exec;
  Vec<D> gravity;
  double dp, h;
  Vec<D> lo, hi;  // particles outside [lo, hi] are removed (along x wrapped, if periodic)
  // A domain periodic along x (<domain periodic="x">): continuum particles that leave through
  // x = hi re-enter at x = lo and back, and every pair displacement takes the minimum image
  // (periodic.delta). The grids carry a copy.
  Periodic periodic;

  // --- solid particles, with the values continuum modules extrapolate onto them ---
  ParticleSet<D> solids{"solid"};
  // The solids by cell and, within a cell, by kind: solid_grid.for_each_cell_range(x, kind, f)
  // visits the fixed walls (kWallSolid) or the rocks' particles (kRockSolid) alone.
  static constexpr int kWallSolid = 0, kRockSolid = 1;
  CellGrid<D> solid_grid;
  std::vector<Sym3>& solid_stress;     // stress seen by continuum neighbours (tension +)
  std::vector<Vec<D>>& solid_vel_ext;  // velocity seen by continuum neighbours (no-slip)
  std::vector<double>& solid_wsum;     // Shepard sum of the extrapolation
  std::vector<Vec<D>>& solid_normal;   // unit normal towards the continuum (free-slip mirror)
  // The force the continuum exerts on each solid particle (N; N per metre in 2D), the reaction
  // to what the solid exerts on its continuum neighbours, from the latest force evaluation.
  // Continuum modules add to it in rates() only when solid_force_needed (force probes, rigid
  // bodies): a case that asks for no reaction pays nothing.
  std::vector<Vec<D>>& solid_force;
  bool solid_force_needed = false;
  std::vector<std::uint8_t> noslip_of_mat;  // per material index, for walls
  // Rigid bodies (rocks): each solid particle's body index (-1: a fixed wall), the bodies as the
  // case defines them, and the acceleration of each solid particle (0 for walls), which the
  // extrapolation of moving solids needs (Adami et al. 2012: g - a_w). A module that moves the
  // bodies (rigid/bodies) sets the solids' pos, vel, normal and acc and reports how far they
  // moved (solids_moved), so that the solid grid is re-sorted in time.
  std::vector<std::int32_t>& solid_body;
  std::vector<Vec<D>>& solid_acc;
  // Distance from each solid particle to the surface of the shape that made it, along its
  // normal: x + surface n is a point of the wall's (or rock's) exact surface (DEM contacts).
  std::vector<double>& solid_surface;
  std::vector<RigidBodyDef> bodies;
  std::vector<BodyMotion> motions;  // prescribed motions of some bodies (by body name)

  std::vector<std::unique_ptr<Module<D>>> modules;

  // --- clock and counters ---
  double time = 0;
  double dt = 0;       // the last step's dt
  long step = 0;
  long removed = 0;    // particles that left the domain so far
  StepStats stats;
  PhaseTimes phases;
  // A step never passes t_stop: the driver sets it to the next output time so that snapshots
  // fall exactly on multiples of tout.
  double t_stop = std::numeric_limits<double>::infinity();

  // Sorts the solids and sets up each module (`fresh`: from the case, not a snapshot).
  void setup(bool fresh);
  // Moving solids: `d` bounds how far any solid particle moved since the last call. The grid
  // of the solids has a skin of 0.2 h when bodies exist and is re-sorted, in a canonical order
  // (by cell, kind, then id), before the force evaluation in which some solid may have moved the
  // skin.
  void solids_moved(double d) { solid_drift_ += d; }
  // The next force evaluation re-sorts the solids (the driver calls it at every snapshot, as
  // Module::reset_neighbours, so that a resumed run sorts at the same steps).
  void reset_solid_grid() { solid_sorted_ = false; }
  bool solids_move() const { return !bodies.empty(); }
  // One time step (predictor and corrector). Throws RunError if a guard trips.
  void advance();
  // "dkd": whether the modules hold the velocity-driven rates of the current state (a resumed
  // run restores them from the snapshot); otherwise the next step computes them first.
  bool dkd_rates_fresh = false;
  // Whether the evaluation under way computes forces: false in the velocity pass of "dkd", where
  // a module may skip what only its forces read (the soil's artificial stress and wall stress).
  bool forces_pass = true;
  std::size_t num_particles() const;
  std::size_t num_continuum() const;

 private:
  // One pass of every module: neighbours, prepare, then rates (`forces`) or, for "dkd" at a
  // whole step, velocity_rates (the rates the velocity drives).
  void evaluate(bool forces = true);
  void advance_dkd();
  // dt from the last rates, every module's predict, the force evaluation at the half step and
  // every module's correct: the part both schemes share. Returns dt.
  double predict_forces_correct();
  // The clock, the step statistics, the NaN check and the removal of particles that left.
  void end_step(double d);
  // Calls hook(module) for every module in order, adding its wall time to phases.module.
  template <class Hook>
  void each_module(Hook&& hook);
  void sort_solids();
  double choose_dt() const;
  void remove_outside();
  void wrap_all();
  void check_finite() const;
  double solid_skin_ = 0, solid_drift_ = 0;
  bool solid_sorted_ = false;
  std::vector<std::uint8_t> solid_kind_;  // sort_solids' key: kWallSolid or kRockSolid
};

}  // namespace talus
