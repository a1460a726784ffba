// Module fluid/wcsph: weakly compressible SPH (Monaghan 1994) with
//   momentum   dv_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + g
//   continuity drho_i/dt = sum_j m_j v_ij . grad_i W_ij + D_i
//   Tait EOS, Monaghan artificial viscosity Pi_ij (Monaghan 1992), density diffusion D_i
//   (Molteni & Colagrossi 2009, or with the hydrostatic part removed, Fourtakas et al. 2019).
// Walls are solid particles whose pressure and velocity are extrapolated from the fluid
// (Adami, Hu & Adams 2012, Eqs. 22-28); the same mechanism carries soil stress later.
#pragma once
#include <memory>

#include "core/group_grid.hpp"
#include "core/eos.hpp"
#include "core/module.hpp"
#include "core/pair_loop.hpp"
#include "fluid/wcsph_params.hpp"

namespace talus {

class Registry;
void register_fluid(Registry& r);

template <int D>
class WcsphModule final : public Module<D> {
 public:
  WcsphModule();
  std::string name() const override { return "fluid/wcsph"; }
  ParticleSet<D>* group() override { return &g_; }
  void setup(Simulation<D>& sim, bool fresh) override;
  void log_config(std::ostream& os) const override;
  typename Module<D>::Figures config_figures() const override;
  void neighbours(Simulation<D>& sim) override;
  void prepare(Simulation<D>& sim) override;
  void rates(Simulation<D>& sim) override;
  double stable_dt(const Simulation<D>&) const override { return dt_stable_; }
  std::string dt_limiter() const override;
  void predict(Simulation<D>& sim, double dt) override;
  void correct(Simulation<D>& sim, double dt) override;
  // "dkd" (Module::supports_dkd): the force pass gives the accelerations at the half step, the
  // velocity pass the density rate (continuity and diffusion) and the stable dt at each whole
  // step, and the density drifts over each half step with the rate of its end.
  bool supports_dkd() const override { return true; }
  void velocity_rates(Simulation<D>& sim) override;
  void finish_step(Simulation<D>& sim, double dt) override;
  void update_derived(Simulation<D>& sim) override;
  void reset_neighbours() override { grid_.invalidate(); }
  // With "dkd", also the rates of the last velocity pass, which the next step starts from, so
  // that a resumed run goes on exactly as the uninterrupted one.
  std::vector<std::string> output_columns() const override {
    std::vector<std::string> c{"p"};
    if (dkd_) c.insert(c.end(), {"acc", "drho", "dt_stable"});
    return c;
  }
  void restore(const typename Module<D>::Fields& f) override;

  const FluidParams& params() const { return p_; }
  const TaitEos& eos() const { return eos_; }

 private:
  // P: Periodic or NotPeriodic (core/periodic.hpp), the pair displacement's minimum image.
  template <class K, class P>
  void extrapolate_walls(Simulation<D>& sim, const K& kernel, const P& per);
  // All: accelerations, density rate and stable dt (the symplectic scheme); Force: the
  // accelerations and the solids' reactions only; Velocity: the density rate and the stable dt
  // only (the two passes of "dkd").
  enum class Pass { All, Velocity, Force };
  template <Pass kPass, class K, class P>
  void rates_with(Simulation<D>& sim, const K& kernel, const P& per);
  template <Pass kPass>
  void rates_pass(Simulation<D>& sim);
  void drift_density_half(const std::vector<double>& rho0, double dt);

  ParticleSet<D> g_{"fluid"};
  GroupGrid<D> grid_;
  std::vector<Vec<D>>& acc_;
  std::vector<double>& drho_;
  std::vector<double>& press_;
  std::vector<double>& prs_;   // p / rho^2, once per particle per stage
  std::vector<double>& vol_;   // m / rho
  std::vector<double>& dt_i_;  // each particle's stable dt (before the CFL factor)
  // Per-thread accumulators of the symmetric pair loop (not particle columns: never permuted).
  ThreadArrays<Vec<D>> acc_t_;
  ThreadArrays<double> sca_t_;
  ThreadArrays<Vec<D>> wall_f_t_;  // reaction on the solids (Simulation::solid_force)
  std::vector<Vec<D>>& x_n_;
  std::vector<Vec<D>>& v_n_;
  std::vector<double>& rho_n_;
  FluidParams p_;
  TaitEos eos_;
  double dt_stable_ = 0;
  bool dkd_ = false;  // <execution integrator="dkd">

};

}  // namespace talus
