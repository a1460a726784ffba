// A physics module is a plug-in of the core (docs/design.md, "Modules and models are
// plug-ins"): it registers by name, owns the particle group of its materials, and contributes
// per-step work through these hooks. The core calls each hook once per stage per module; pair
// loops live inside the module, specialised on the kernel at start-up, so there is no virtual
// call per particle or pair.
#pragma once
#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/particle_set.hpp"

namespace talus {

template <int D>
class Simulation;

// A snapshot's fields as a module gets them back: name -> (components per row, the values row
// after row).
using SnapshotFields = std::map<std::string, std::pair<int, std::vector<double>>>;
constexpr std::size_t kAnyRows = std::numeric_limits<std::size_t>::max();

// The field `name` of `f` with `nc` components per row and `rows` rows (kAnyRows: any number),
// or an InputError "snapshot: <what> '<name>' missing or malformed".
inline const std::vector<double>& snapshot_field(const SnapshotFields& f, const std::string& what,
                                                 const std::string& name, int nc, std::size_t rows) {
  const auto it = f.find(name);
  const bool ok = it != f.end() && it->second.first == nc &&
                  (rows == kAnyRows ? it->second.second.size() % nc == 0
                                    : it->second.second.size() == rows * nc);
  if (!ok) throw InputError("snapshot: " + what + " '" + name + "' missing or malformed");
  return it->second.second;
}

template <int D>
class Module {
 public:
  virtual ~Module() = default;
  virtual std::string name() const = 0;
  // The continuum group this module integrates (nullptr if it owns none).
  virtual ParticleSet<D>* group() { return nullptr; }
  const ParticleSet<D>* group() const { return const_cast<Module*>(this)->group(); }

  // Called once after the particles are loaded into group(), before the first step.
  // `fresh` is false when resuming from a snapshot (no initial-state set-up then).
  virtual void setup(Simulation<D>& sim, bool fresh) = 0;
  // Every knob with its value, one per line, for run.log.
  virtual void log_config(std::ostream& os) const = 0;
  // Named numbers of those settings for run.json (the ones the tools read), unit in the name.
  using Figures = std::map<std::string, double>;
  virtual Figures config_figures() const { return {}; }

  // One force evaluation: rebuild neighbour data, fill solid-particle values, compute rates.
  virtual void neighbours(Simulation<D>& sim) = 0;
  virtual void prepare(Simulation<D>&) {}
  virtual void rates(Simulation<D>& sim) = 0;
  // The largest stable dt given the rates just computed (before the CFL factor is applied).
  virtual double stable_dt(const Simulation<D>&) const {
    return std::numeric_limits<double>::infinity();
  }
  // The particle that limits stable_dt(), in words, for the message when dt collapses.
  virtual std::string dt_limiter() const { return ""; }
  // Time integration of the module's own state (symplectic predictor, then corrector).
  virtual void predict(Simulation<D>& sim, double dt) = 0;
  virtual void correct(Simulation<D>& sim, double dt) = 0;

  // The drift-kick-drift integrator (<execution integrator="dkd">, core/simulation.cpp): one
  // force evaluation per step, at the half step, and one pass over the pairs at each whole step
  // for the rates that the velocity drives (the velocity gradient, hence the stress rate, and
  // the density rate). A module that takes part says so; with "dkd", rates() computes only the
  // accelerations (and the solids' reactions), predict() drifts to the half step with the
  // rates of velocity_rates(), correct() kicks the velocity and drifts the positions to the
  // whole step, and finish_step() drifts the stress and density the second half with the rates
  // velocity_rates() has just computed there.
  virtual bool supports_dkd() const { return false; }
  virtual void velocity_rates(Simulation<D>&) {}
  virtual void finish_step(Simulation<D>&, double /*dt*/) {}

  // Refreshes derived per-particle fields (e.g. pressure) from the current state, for output.
  virtual void update_derived(Simulation<D>&) {}
  // Columns of group() written to snapshots beyond the core ones (pos, vel, rho, mass, id, mat).
  virtual std::vector<std::string> output_columns() const { return {}; }
  // After the core columns of group() were loaded from a snapshot (talus run --resume): restore
  // the module's own state from the snapshot's fields (name -> components per particle, flat).
  using Fields = SnapshotFields;
  virtual void restore(const Fields&) {}
  // State that is not a particle group (a rigid body's centre, orientation, velocities): the
  // driver writes it to every snapshot under /<state_name()>/ (each field a rows x ncomp
  // dataset) and gives it back on resume, after the groups (restore_state may then move solid
  // particles to where the state puts them). An empty name: the module has none.
  virtual std::string state_name() const { return ""; }
  virtual Fields state() const { return {}; }
  virtual void restore_state(Simulation<D>&, const Fields&) {}
  // Time series the driver writes to <name>.csv (bodies.csv, contacts.csv): for series k its
  // header line, and the rows for the current time (none, one or several lines, each ending in
  // a newline, each starting with the time). Sampled every <output bodies_every>, flushed at
  // each snapshot, cut back to the snapshot on resume.
  virtual std::vector<std::string> series_names() const { return {}; }
  virtual std::string series_header(std::size_t) const { return ""; }
  virtual std::string series_rows(std::size_t, const Simulation<D>&) const { return ""; }
  // Figures for the end of run.log (after the run's own), and as named numbers for run.json.
  virtual void log_summary(std::ostream&) const {}
  virtual Figures summary_figures() const { return {}; }
  // The core moved particle i of group() by `shift` along x across a periodic seam (after the
  // step's correct): a module that keeps positions of its own (a reference position for the
  // displacement) shifts them too.
  virtual void wrapped(std::size_t /*i*/, double /*shift*/) {}
  // Makes the next neighbours() rebuild its grid from scratch. The driver calls it at every
  // snapshot, so that a resumed run and an uninterrupted one sort at the same steps.
  virtual void reset_neighbours() {}
};

}  // namespace talus
