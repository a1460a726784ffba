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
#include <cstdint>
#include <string>
#include <vector>

#include "core/artificial_stress_factor.hpp"
#include "core/group_grid.hpp"
#include "core/module.hpp"
#include "core/pair_loop.hpp"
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
  // rock_stress="skin": the rock particles' skin stress, its value at t^n and its rate, by
  // solid id.
  std::string state_name() const override { return p_.rock_skin ? "soil_skin" : ""; }
  typename Module<D>::Fields state() const override;
  void restore_state(Simulation<D>& sim, const typename Module<D>::Fields& f) override;
  void reset_neighbours() override { grid_.invalidate(); }
  // Across a periodic seam the reference position moves with the particle, so that disp stays
  // the distance travelled.
  void wrapped(std::size_t i, double shift) override { pos0_[i][0] += shift; }
  // With hourglass control, also the velocity gradient it reads from the last rates (grad_v),
  // so that a resumed run goes on exactly as the uninterrupted one.
  // With "dkd", also the rates of the last velocity pass, which the next step starts from.
  std::vector<std::string> output_columns() const override {
    std::vector<std::string> c{"stress", "eps_p", "p", "disp"};
    if (hg_any_) c.push_back("grad_v");
    if (dkd_) c.insert(c.end(), {"acc", "drho", "dstress", "lambda_dot", "dt_stable"});
    return c;
  }
  // stress and eps_p as written; the initial positions from pos - disp; grad_v where written
  // (zero otherwise: the first rates then see the full relative velocity).
  void restore(const typename Module<D>::Fields& f) override;
  // The first soil material of the case (every material: materials()).
  const SoilParams& params() const { return p_; }

  // One <soil> material of the case and what the loops read of it.
  struct Material {
    SoilParams p;
    soil::SoilModel* model = nullptr;  // p.model
    soil::DpConstants cone;            // the model's cone in force now (select_strength)
    double cp = 0;                     // P-wave speed
    double c_damp = 0;                 // Bui & Fukagawa's c_d = xi sqrt(E / (rho h^2))
  };
  const std::vector<Material>& materials() const { return mats_; }

 private:
  // P: Periodic or NotPeriodic (core/periodic.hpp), the pair displacement's minimum image.
  template <bool kStress, class K, class P>
  void extrapolate_walls(Simulation<D>& sim, const K& kernel, const P& per);
  // Pass::All: one pass for every rate (symplectic); Velocity and Force: the two passes of
  // "dkd" (Module::supports_dkd).
  enum class Pass { All, Velocity, Force };
  // kMulti: several soil materials, whose pairs mix their viscosity and hourglass
  // coefficients (pair_mix_); without it the loop reads the one material's constants.
  template <Pass kPass, bool kMulti, class K, class P>
  void rates_with(Simulation<D>& sim, const K& kernel, const P& per);
  // After the pair loop of rates_with: its per-thread sums (nt threads) per particle, and from
  // them the accelerations and, with the velocity-driven rates, the stress rate and the dt.
  template <Pass kPass>
  void finish_rates(const Simulation<D>& sim, int nt);
  template <Pass kPass, class K, class P>
  void rates_pass(Simulation<D>& sim, const K& kernel, const P& per) {
    if (multi_)
      rates_with<kPass, true>(sim, kernel, per);
    else
      rates_with<kPass, false>(sim, kernel, per);
  }
  // "dkd": the first half drift, and the kick with the positions' second half drift.
  void drift_first_half(double dt);
  void kick_and_drift(double dt);
  void drift_state_half(const std::vector<double>& rho0, const std::vector<Sym3>& sigma0, double dt,
                        bool plastic_counts);
  // Bonet & Lok 1999: corr_ and corr_s_ from the current positions (gradient_correction).
  template <class K, class P>
  void correction_with(Simulation<D>& sim, const K& kernel, const P& per);
  void set_geostatic_stress(const Simulation<D>& sim);  // one material or several in layers
  // The case's <soil> materials: parsed, checked for the settings they must share, and the
  // pair coefficients mixed.
  void setup_materials(Simulation<D>& sim);
  void log_material(std::ostream& os, const Material& m) const;
  // The velocity gradient the hourglass control keeps for particle i (soil_module.cpp).
  std::array<double, D * D> renormalised_gradient(const Eigen::Matrix3d& L, std::size_t i,
                                                  int nt) const;
  // The cone in force at time t (SoilParams::srf_at: strength reduction), set in the model.
  // Strength reduction applies to every material with the same factor (the settings are
  // the case's: setup_materials checks that the materials agree on them).
  void select_strength(double t) {
    const double f = p_.srf_at(t);
    if (f != srf_now_) {
      srf_now_ = f;
      for (auto& m : mats_) {
        m.model->set_strength_factor(f);
        m.cone = m.model->cone();
      }
      dp_ = mats_[0].cone;
    }
  }
  // An explicit update of the stress begins: each material's flow_norm(), by index in mats_,
  // and its model told (begin_update).
  std::vector<double> flow_norms() {
    std::vector<double> f;
    for (auto& m : mats_) {
      f.push_back(m.model->flow_norm());
      m.model->begin_update(g_.size());
    }
    return f;
  }
  // Particle i's material (lmat_, a state column, follows the particles' order).
  const Material& mat_of(std::size_t i) const { return mats_[lmat_[i]]; }

  ParticleSet<D> g_{"soil"};
  GroupGrid<D> grid_;
  // State.
  std::vector<std::uint8_t>& lmat_;  // per particle: its index in mats_ (from mat: setup, restore)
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

  SoilParams p_;                // the first material: the settings every material shares
  std::vector<Material> mats_;
  bool multi_ = false;          // more than one soil material
  std::vector<std::uint8_t> local_of_mat_;  // the case's material index -> index in mats_
  // Per pair of materials (a, b), row-major: -alpha c_p and beta of Monaghan's viscosity and
  // the hourglass viscosity nu = zeta c_p h, each the mean of the two materials' own (for
  // a == b exactly the material's).
  struct PairMix {
    double minus_alpha_cp = 0, beta = 0, hg_nu = 0;
  };
  std::vector<PairMix> pair_mix_;
  bool hg_any_ = false;         // hourglass control in some material
  bool art_any_ = false;        // artificial stress in some material
  double hg_nu_max_ = 0;        // the largest hourglass viscosity, for the time step
  soil::DpConstants dp_;       // the model's cone in force now (select_strength)
  double srf_now_ = 0;         // the strength reduction factor dp_ has
  soil::ElasticModuli el_;
  // The skin of the rock particles (rock_stress="skin", soil/rock_skin.hpp), indexed by solid id
  // (the solids are re-sorted): its stress, that at t^n, and its rate; skin_ready_ once the
  // first pass (prepare) has set it from Adami's extrapolation.
  std::vector<Sym3> skin_, skin_n_, dskin_;
  bool skin_ready_ = false;
  // skin = from + h dskin, the skin's explicit update (from may be skin_ itself).
  void advance_skin(const std::vector<Sym3>& from, double h) {
    for (std::size_t k = 0; k < skin_.size(); ++k) skin_[k] = sym_axpy(from[k], h, dskin_[k]);
  }
  double cp_ = 0;        // P-wave speed (the largest of the materials')
  double art_n_ = 0;     // artificial stress exponent used
  double w_dp_ = 0;      // W(dp), for f_ij = (W_ij / W(dp))^n
  ArtificialStressFactor art_f_;  // f_ij^n tabulated in r (artificial_stress_factor.hpp)
  double dt_stable_ = 0;
  bool dkd_ = false;     // <execution integrator="dkd">
  long outside_cone_at_start_ = 0;
  bool gravity_zero_ = false;
  double h_ = 0;         // smoothing length, for the log
};

}  // namespace talus
