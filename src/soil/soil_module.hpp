// Module soil/drucker-prager: elastic-perfectly-plastic Drucker-Prager soil in SPH after Bui et
// al. 2008 (the seed paper's Eqs. 1-12):
//   continuity  drho_i/dt = sum_j m_j v_ij . grad_i W_ij
//   momentum    dv_i/dt = sum_j m_j ((sigma_i + sigma_j)/(rho_i rho_j) - Pi_ij I
//                                    + f_ij^n (R_i + R_j)) . grad_i W_ij + g
//   stress      Jaumann rate of the strain rate and spin from the SPH velocity gradient
//               L_i = -sum_j V_j v_ij (x) grad_i W_ij, with Drucker-Prager plasticity
//               (a registered constitutive model, soil/soil_model.hpp)
// with Monaghan artificial viscosity on the P-wave speed, Gray-Monaghan artificial stress,
// optional hourglass control (soil/hourglass.hpp), optional stress diffusion with the lithostatic part removed (Feng et al. 2021), K0 initial
// stress and optional velocity damping for a settling stage. Walls are solid particles whose
// stress and velocity are extrapolated from the soil (Adami et al. 2012, applied to the
// stress tensor), the same mechanism that will carry rock surfaces.
#pragma once
#include <string>

#include "core/group_grid.hpp"
#include "core/module.hpp"
#include "core/pair_loop.hpp"
#include "soil/artificial_stress_factor.hpp"
#include "soil/soil_model.hpp"
#include "soil/soil_params.hpp"

namespace talus {

class Registry;
void register_soil(Registry& r);

template <int D>
class SoilModule final : public Module<D> {
 public:
  SoilModule();
  std::string name() const override { return "soil/drucker-prager"; }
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
  bool supports_dkd() const override { return true; }
  void velocity_rates(Simulation<D>& sim) override;
  void finish_step(Simulation<D>& sim, double dt) override;
  void update_derived(Simulation<D>& sim) override;
  void reset_neighbours() override { grid_.invalidate(); }
  // Across a periodic seam the reference position moves with the particle, so that disp stays
  // the distance travelled.
  void wrapped(std::size_t i, double shift) override { pos0_[i][0] += shift; }
  // With hourglass control, also the velocity gradient it reads from the last rates (grad_v),
  // so that a resumed run goes on exactly as the uninterrupted one.
  // With "dkd", also the rates of the last velocity pass, which the next step starts from.
  std::vector<std::string> output_columns() const override {
    std::vector<std::string> c{"stress", "eps_p", "p", "disp"};
    if (p_.hourglass > 0) c.push_back("grad_v");
    if (dkd_) c.insert(c.end(), {"acc", "drho", "dstress", "lambda_dot", "dt_stable"});
    return c;
  }
  // stress and eps_p as written; the initial positions from pos - disp; grad_v where written
  // (zero otherwise: the first rates then see the full relative velocity).
  void restore(const typename Module<D>::Fields& f) override;
  const SoilParams& params() const { return p_; }

 private:
  // P: Periodic or NotPeriodic (core/periodic.hpp), the pair displacement's minimum image.
  template <bool kStress, class K, class P>
  void extrapolate_walls(Simulation<D>& sim, const K& kernel, const P& per);
  // Pass::All: one pass for every rate (symplectic); Velocity and Force: the two passes of
  // "dkd" (Module::supports_dkd).
  enum class Pass { All, Velocity, Force };
  template <Pass kPass, class K, class P>
  void rates_with(Simulation<D>& sim, const K& kernel, const P& per);
  // "dkd": the first half drift, and the kick with the positions' second half drift.
  void drift_first_half(double dt);
  void kick_and_drift(double dt);
  void drift_state_half(const std::vector<double>& rho0, const std::vector<Sym3>& sigma0, double dt,
                        bool plastic_counts);
  // Bonet & Lok 1999: corr_ and corr_s_ from the current positions (gradient_correction).
  template <class K, class P>
  void correction_with(Simulation<D>& sim, const K& kernel, const P& per);
  void set_geostatic_stress(const Simulation<D>& sim);
  // The velocity gradient the hourglass control keeps for particle i (soil_module.cpp).
  std::array<double, D * D> renormalised_gradient(const Eigen::Matrix3d& L, std::size_t i,
                                                  int nt) const;
  // The cone in force at time t (SoilParams::srf_at: strength reduction), set in the model.
  void select_strength(double t) {
    const double f = p_.srf_at(t);
    if (f != srf_now_) {
      model_->set_strength_factor(srf_now_ = f);
      dp_ = model_->cone();
    }
  }

  ParticleSet<D> g_{"soil"};
  GroupGrid<D> grid_;
  // State.
  std::vector<Sym3>& stress_;
  std::vector<double>& eps_p_;   // accumulated equivalent plastic strain
  std::vector<Vec<D>>& pos0_;    // position at t = 0, for displacements
  std::vector<Vec<D>>& x_n_;
  std::vector<Vec<D>>& v_n_;
  std::vector<double>& rho_n_;
  std::vector<Sym3>& stress_n_;
  // Scratch.
  std::vector<Vec<D>>& acc_;
  std::vector<double>& drho_;
  std::vector<Sym3>& dstress_;
  std::vector<Sym3>& art_;       // artificial stress R_i
  std::vector<std::uint8_t> tensile_;  // R_i != 0, filled with art_ (after the sort)
  std::vector<double>& vol_;
  std::vector<double>& lambda_dot_;  // Bui rate form: plastic multiplier rate
  std::vector<double>& press_;   // mean pressure -tr(sigma)/3, for output and probes
  std::vector<Vec<D>>& disp_;    // pos - pos0, for output
  std::vector<double>& dt_i_;
  // The renormalised velocity gradient L M^-1 of the last rates (row-major D x D), for the
  // hourglass control.
  std::vector<std::array<double, D * D>>& gradv_;
  ThreadArrays<Vec<D>> acc_t_;
  ThreadArrays<double> sca_t_;   // per particle: drho, max |mu|, then D*D of L
  ThreadArrays<Sym3> diff_t_;    // stress diffusion
  ThreadArrays<Vec<D>> wall_f_t_;  // reaction on the solids (Simulation::solid_force)
  // gradient_correction: per soil particle and per solid particle the matrix C = M^-1 with
  // M = sum_j V_j grad W_ij (x) (x_j - x_i) over its pair partners (row-major D x D), and the
  // per-thread sums of M.
  using Mat = std::array<double, D * D>;
  std::vector<Mat> corr_, corr_s_;
  ThreadArrays<Mat> m_t_, ms_t_;
  // Hourglass control: per-thread sums of the same M, accumulated in the rates pass, which
  // renormalise the velocity gradient it keeps (gradv_ = L M^-1, exact for a linear field at a
  // free surface too).
  ThreadArrays<Mat> hgm_t_;

  SoilParams p_;
  soil::SoilModel* model_ = nullptr;  // p_.model: the constitutive model (soil/soil_model.hpp)
  soil::DpConstants dp_;       // the model's cone in force now (select_strength)
  double srf_now_ = 0;         // the strength reduction factor dp_ has
  soil::ElasticModuli el_;
  double cp_ = 0;        // P-wave speed
  double art_n_ = 0;     // artificial stress exponent used
  double w_dp_ = 0;      // W(dp), for f_ij = (W_ij / W(dp))^n
  soil::ArtificialStressFactor art_f_;  // f_ij^n tabulated in r (artificial_stress_factor.hpp)
  double dt_stable_ = 0;
  bool dkd_ = false;     // <execution integrator="dkd">
  long outside_cone_at_start_ = 0;
  bool gravity_zero_ = false;
  double h_ = 0;         // smoothing length, for the log
};

}  // namespace talus
