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
struct PhaseTimes {
  double neighbours = 0, prepare = 0, rates = 0, integrate = 0, output = 0;
  double total() const { return neighbours + prepare + rates + integrate + output; }
};

template <int D>
class Simulation {
 public:
  Simulation(const Constants& c, std::vector<MaterialDef> materials, const Execution& ex,
             const Vec<D>& lo, const Vec<D>& hi);

  // --- configuration (read-only for modules) ---
  Constants constants;
  std::vector<MaterialDef> materials;
  Execution exec;
  Vec<D> gravity;
  double dp, h;
  Vec<D> lo, hi;  // particles outside [lo, hi] are removed

  // --- solid particles, with the values continuum modules extrapolate onto them ---
  ParticleSet<D> solids{"solid"};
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
  // One time step (predictor and corrector). Throws RunError if a guard trips.
  void advance();
  std::size_t num_particles() const;
  std::size_t num_continuum() const;

 private:
  void evaluate();
  double choose_dt() const;
  void remove_outside();
  void check_finite() const;
};

}  // namespace talus
