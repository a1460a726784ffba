#include "core/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/solid.hpp"

namespace talus {

template <int D>
Simulation<D>::Simulation(const Constants& c, std::vector<MaterialDef> mats, const Execution& ex,
                          const Vec<D>& lo_, const Vec<D>& hi_, bool periodic_x)
    : constants(c),
      materials(std::move(mats)),
      exec(ex),
      gravity(c.gravity.template head<D>()),
      dp(c.dp),
      h(c.h()),
      lo(lo_),
      hi(hi_),
      solid_stress(solids.template add<Sym3>("stress", false)),
      solid_vel_ext(solids.template add<Vec<D>>("vel_ext", false)),
      solid_wsum(solids.template add<double>("wsum", false)),
      solid_normal(solids.template add<Vec<D>>("normal", true)),
      solid_force(solids.template add<Vec<D>>("force", false)),
      solid_body(solids.template add<std::int32_t>("body", true)),
      solid_acc(solids.template add<Vec<D>>("acc", true)),
      solid_surface(solids.template add<double>("surface", true)) {
  noslip_of_mat.assign(materials.size(), 1);
  if (periodic_x) periodic = Periodic::along_x(lo[0], hi[0]);
}

template <int D>
void Simulation<D>::setup(bool fresh) {
  // Fixed walls need no skin; moving bodies get the continuum groups' 0.2 h (GroupGrid).
  solid_skin_ = solids_move() ? 0.2 * h : 0.0;
  solid_grid.setup(lo, hi, 2.0 * h + solid_skin_, kCellSplit, periodic);
  // A case may put a particle on the seam's far side (x = hi): it belongs at x = lo.
  if (periodic.on) {
    for (auto& x : solids.pos()) periodic.wrap(x);
    wrap_all();
  }
  sort_solids();
  if (exec.integrator == "dkd")
    for (const auto& m : modules)
      if (!m->supports_dkd())
        throw InputError("execution: integrator 'dkd' is not available with module '" + m->name() +
                         "' (it supports 'symplectic' only)");
  for (auto& m : modules) m->setup(*this, fresh);
}

// Canonical order: by id first, so that the stable sort by cell gives (cell, kind, id) whatever
// the order before; a resumed run then holds its solids in the same order as the uninterrupted
// one.
template <int D>
void Simulation<D>::sort_solids() {
  if (solids_move()) {
    const auto& id = solids.id();
    std::vector<std::uint32_t> order(solids.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return id[a] < id[b]; });
    solids.permute(order);
  }
  // Within each cell the fixed walls come first, then the rocks, so that a continuum module
  // loops over each pair type alone (CellGrid::for_each_cell_range).
  solid_kind_.resize(solids.size());
  for (std::size_t j = 0; j < solids.size(); ++j)
    solid_kind_[j] = solid_body[j] >= 0 ? kRockSolid : kWallSolid;
  solid_grid.sort(solids, solid_kind_);
  solid_drift_ = 0;
  solid_sorted_ = true;
}

template <int D>
std::size_t Simulation<D>::num_continuum() const {
  std::size_t n = 0;
  for (const auto& m : modules)
    if (const auto* g = m->group()) n += g->size();
  return n;
}

template <int D>
std::size_t Simulation<D>::num_particles() const {
  return num_continuum() + solids.size();
}

template <int D>
double Simulation<D>::choose_dt() const {
  double dt_stable = std::numeric_limits<double>::infinity();
  const Module<D>* limiter = nullptr;
  for (const auto& m : modules) {
    const double d = m->stable_dt(*this);
    if (d < dt_stable || !limiter) {
      dt_stable = std::min(dt_stable, d);
      limiter = m.get();
    }
  }
  double d = constants.cfl * dt_stable;
  if (step == 0 && exec.dtini > 0) d = std::min(d, exec.dtini);
  d = std::min(d, exec.dtmax);
  if (!(d >= exec.dtmin)) {
    std::ostringstream os;
    os << "t=" << time << " s, step " << step << ": time step " << d
       << " s fell below dtmin = " << exec.dtmin << " s (the run is unstable)";
    if (limiter && !limiter->dt_limiter().empty()) os << "; limited by " << limiter->dt_limiter();
    throw RunError(os.str());
  }
  // Land on t_stop rather than step over it (this only ever shortens the step).
  if (time + d > t_stop && t_stop > time) d = t_stop - time;
  return d;
}

template <int D>
template <class Hook>
void Simulation<D>::each_module(Hook&& hook) {
  phases.module.resize(modules.size(), 0.0);
  for (std::size_t k = 0; k < modules.size(); ++k) {
    const double t0 = omp_get_wtime();
    hook(*modules[k]);
    phases.module[k] += omp_get_wtime() - t0;
  }
}

template <int D>
void Simulation<D>::evaluate(bool forces) {
  double t0 = omp_get_wtime();
  forces_pass = forces;
  if (solids_move() && (!solid_sorted_ || solid_drift_ >= solid_skin_)) sort_solids();
  each_module([&](Module<D>& m) { m.neighbours(*this); });
  double t1 = omp_get_wtime();
  phases.neighbours += t1 - t0;
  each_module([&](Module<D>& m) { m.prepare(*this); });
  t0 = omp_get_wtime();
  phases.prepare += t0 - t1;
  if (forces) {
    if (solid_force_needed) std::fill(solid_force.begin(), solid_force.end(), Vec<D>::Zero());
    each_module([&](Module<D>& m) { m.rates(*this); });
  } else {
    each_module([&](Module<D>& m) { m.velocity_rates(*this); });
  }
  phases.rates += omp_get_wtime() - t0;
}

// Drift-kick-drift (position Verlet with the stress and density drifting like the positions):
//   x' = x^n + dt/2 v^n,  sigma' = sigma^n + dt/2 Dsigma(L^n),  rho' = rho^n + dt/2 Drho^n
//   v^{n+1} = v^n + dt a(x', sigma', rho'),  x^{n+1} = x' + dt/2 v^{n+1}
//   sigma^{n+1} = sigma' + dt/2 Dsigma(L^{n+1}),  rho^{n+1} = rho' + dt/2 Drho^{n+1}
// with L^{n+1} from x^{n+1}, v^{n+1}. For the elastic wave sigma <-> v it is the leapfrog: second
// order, time reversible and without growth below its stability limit, where the symplectic
// predictor-corrector, a midpoint rule for that pair, grows a little at every dt (docs/
// case-format.md, integrator="dkd"). One force evaluation and one velocity pass per step,
// against two full evaluations.
template <int D>
void Simulation<D>::advance_dkd() {
  if (!dkd_rates_fresh) evaluate(false);
  const double d = predict_forces_correct();
  evaluate(false);
  const double t0 = omp_get_wtime();
  each_module([&](Module<D>& m) { m.finish_step(*this, d); });
  const long removed_before = removed;
  end_step(d);
  phases.integrate += omp_get_wtime() - t0;
  // Removed particles no longer push their neighbours: the rates of those left are recomputed
  // now, before a snapshot may store them.
  if (removed != removed_before) evaluate(false);
  dkd_rates_fresh = true;
}

template <int D>
double Simulation<D>::predict_forces_correct() {
  const double d = choose_dt();
  double t0 = omp_get_wtime();
  each_module([&](Module<D>& m) { m.predict(*this, d); });
  phases.integrate += omp_get_wtime() - t0;
  evaluate();
  t0 = omp_get_wtime();
  each_module([&](Module<D>& m) { m.correct(*this, d); });
  phases.integrate += omp_get_wtime() - t0;
  return d;
}

template <int D>
void Simulation<D>::end_step(double d) {
  dt = d;
  time = time + d == t_stop || d == t_stop - time ? t_stop : time + d;
  ++step;
  stats.add(d);
  check_finite();
  remove_outside();
}

template <int D>
void Simulation<D>::advance() {
  if (exec.integrator == "dkd") return advance_dkd();
  // Stage 1: rates at t^n, dt from them, predictor to t^n + dt/2; stage 2: rates at the half
  // step, corrector to t^n + dt.
  evaluate();
  const double d = predict_forces_correct();
  const double t0 = omp_get_wtime();
  end_step(d);
  phases.integrate += omp_get_wtime() - t0;
}

template <int D>
void Simulation<D>::check_finite() const {
  for (const auto& m : modules) {
    const ParticleSet<D>* g = m->group();
    if (!g) continue;
    const auto& x = g->pos();
    const auto& v = g->vel();
    const auto& r = g->rho();
    for (std::size_t i = 0; i < g->size(); ++i) {
      const char* bad = !x[i].allFinite()   ? "position"
                        : !v[i].allFinite() ? "velocity"
                        : !std::isfinite(r[i]) ? "density"
                                               : nullptr;
      if (bad) {
        std::ostringstream os;
        os << "t=" << time << " s, step " << step << ": particle " << g->id()[i] << " ("
           << g->name() << ", material '" << materials[g->mat()[i]].name << "') has a non-finite "
           << bad << " (NaN/Inf): the run blew up";
        throw RunError(os.str());
      }
    }
  }
}

// Periodic x: continuum particles that left through x = lo or x = hi re-enter on the other
// side; the module hears of each (Module::wrapped) to shift positions it keeps itself.
template <int D>
void Simulation<D>::wrap_all() {
  for (auto& m : modules) {
    ParticleSet<D>* g = m->group();
    if (!g) continue;
    auto& x = g->pos();
    for (std::size_t i = 0; i < g->size(); ++i) {
      const double s = periodic.wrap(x[i]);
      if (s != 0) m->wrapped(i, s);
    }
  }
}

template <int D>
void Simulation<D>::remove_outside() {
  if (periodic.on) wrap_all();
  for (auto& m : modules) {
    ParticleSet<D>* g = m->group();
    if (!g) continue;
    const auto& x = g->pos();
    std::vector<std::uint8_t> keep(g->size(), 1);
    std::size_t out = 0;
    for (std::size_t i = 0; i < g->size(); ++i) {
      // Periodic x: wrap_all has put every particle inside along x (up to round-off at the
      // seam, which must not remove it), so only the other axes count.
      bool inside = true;
      for (int d = periodic.on ? 1 : 0; d < D; ++d) inside = inside && x[i][d] >= lo[d] && x[i][d] <= hi[d];
      if (!inside) {
        keep[i] = 0;
        ++out;
      }
    }
    if (out) {
      g->compact(keep);
      removed += static_cast<long>(out);
    }
  }
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace talus
