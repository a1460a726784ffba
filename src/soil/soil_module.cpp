#include "soil/soil_module.hpp"

#include <omp.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "core/artificial_stress.hpp"
#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/kernel.hpp"
#include "core/registry.hpp"
#include "core/simulation.hpp"
#include "core/sph_terms.hpp"
#include "core/sym_tensor.hpp"
#include "core/wall_extrapolation.hpp"
#include "soil/hourglass.hpp"
#include "soil/rock_barrier.hpp"
#include "soil/rock_skin.hpp"
#include "soil/soil_materials.hpp"
#include "soil/wall_shear.hpp"

namespace talus {

namespace {

// out = C g with C a row-major D x D matrix (a Bonet & Lok correction, corr_ and corr_s_).
template <int D, class Out, class G>
void corrected(const std::array<double, D * D>& C, const G& g, Out& out) {
  for (int a = 0; a < D; ++a) {
    out[a] = 0;
    for (int b = 0; b < D; ++b) out[a] += C[a * D + b] * g[b];
  }
}

}  // namespace

template <int D>
SoilModule<D>::SoilModule()
    : lmat_(g_.template add<std::uint8_t>("soil_mat", true)),
      stress_(g_.template add<Sym3>("stress", true)),
      eps_p_(g_.template add<double>("eps_p", true)),
      pos0_(g_.template add<Vec<D>>("pos0", true)),
      x_n_(g_.template add<Vec<D>>("pos_n", true)),
      v_n_(g_.template add<Vec<D>>("vel_n", true)),
      rho_n_(g_.template add<double>("rho_n", true)),
      stress_n_(g_.template add<Sym3>("stress_n", true)),
      acc_(g_.template add<Vec<D>>("acc", false)),
      drho_(g_.template add<double>("drho", false)),
      dstress_(g_.template add<Sym3>("dstress", false)),
      art_(g_.template add<Sym3>("art_stress", false)),
      vol_(g_.template add<double>("vol", false)),
      lambda_dot_(g_.template add<double>("lambda_dot", false)),
      press_(g_.template add<double>("p", false)),
      disp_(g_.template add<Vec<D>>("disp", false)),
      dt_i_(g_.template add<double>("dt_stable", false)),
      gradv_(g_.template add<std::array<double, D * D>>("grad_v", true)) {}

template <int D>
void SoilModule<D>::setup(Simulation<D>& sim, bool fresh) {
  setup_materials(sim);
  const auto& mat = g_.mat();
  for (std::size_t i = 0; i < g_.size(); ++i) lmat_[i] = local_of_mat_[mat[i]];
  // The geostatic start is checked against the strength at t = 0.
  srf_now_ = 0;
  select_strength(0.0);
  el_ = p_.moduli();
  // Default artificial-stress exponent n = W(0)/W(dp) (Bui 2008: 2.55 for the cubic spline at
  // h = 1.2 dp).
  if (sim.constants.kernel == KernelKind::CubicSpline) {
    const CubicSpline<D> k(sim.h);
    w_dp_ = k.W(sim.dp);
    art_n_ = p_.art_n > 0 ? p_.art_n : k.W(0) / w_dp_;
    art_f_ = ArtificialStressFactor(k, sim.dp, art_n_);
  } else {
    const WendlandC2<D> k(sim.h);
    w_dp_ = k.W(sim.dp);
    art_n_ = p_.art_n > 0 ? p_.art_n : k.W(0) / w_dp_;
    art_f_ = ArtificialStressFactor(k, sim.dp, art_n_);
  }
  gravity_zero_ = sim.gravity.norm() == 0;
  h_ = sim.h;
  dkd_ = sim.exec.integrator == "dkd";
  if (fresh) {
    pos0_ = g_.pos();
    std::fill(eps_p_.begin(), eps_p_.end(), 0.0);
    for (auto& m : gradv_) m.fill(0.0);
    std::fill(stress_.begin(), stress_.end(), Sym3{});
    set_geostatic_stress(sim);
  }
  grid_.setup(sim.lo, sim.hi, sim.h, sim.periodic);
  if (p_.rock_skin) {
    std::uint32_t nid = 0;
    for (std::uint32_t id : sim.solids.id()) nid = std::max(nid, id + 1);
    skin_.assign(nid, Sym3{});
    skin_n_.assign(nid, Sym3{});
    dskin_.assign(nid, Sym3{});
    skin_ready_ = false;  // a resumed run gets it back from the snapshot (restore_state)
  }
}

template <int D>
typename Module<D>::Fields SoilModule<D>::state() const {
  auto flat = [](const std::vector<Sym3>& v) {
    std::vector<double> out;
    out.reserve(6 * v.size());
    for (const Sym3& t : v) out.insert(out.end(), t.c.begin(), t.c.end());
    return out;
  };
  // With "dkd" the next step starts from the rate of the last velocity pass: it goes too.
  return {{"skin", {6, flat(skin_)}}, {"skin_n", {6, flat(skin_n_)}}, {"dskin", {6, flat(dskin_)}},
          {"ready", {1, {skin_ready_ ? 1.0 : 0.0}}}};
}

template <int D>
void SoilModule<D>::restore_state(Simulation<D>&, const typename Module<D>::Fields& f) {
  for (auto [key, to] : {std::pair{"skin", &skin_}, std::pair{"skin_n", &skin_n_}, std::pair{"dskin", &dskin_}}) {
    const std::vector<double>& v = snapshot_field(f, "soil skin state", key, 6, to->size());
    for (std::size_t k = 0; k < to->size(); ++k) std::copy(&v[6 * k], &v[6 * k] + 6, (*to)[k].c.begin());
  }
  skin_ready_ = snapshot_field(f, "soil skin state", "ready", 1, 1)[0] != 0;
}

template <int D>
void SoilModule<D>::neighbours(Simulation<D>& sim) {
  grid_.update(g_);
  const std::size_t n = g_.size();
  const auto& rho = g_.rho();
  const auto& mass = g_.mass();
  // Only the forces read the artificial stress.
  const bool art = sim.forces_pass && art_any_;
  if (art) tensile_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    vol_[i] = mass[i] / rho[i];
    if (art) {
      art_[i] = artificial_stress<D>(stress_[i], rho[i], mat_of(i).p.art_eps);
      const Sym3& R = art_[i];
      tensile_[i] = R.c[0] != 0 || R.c[1] != 0 || R.c[2] != 0 || R.c[3] != 0 || R.c[4] != 0 || R.c[5] != 0;
    }
  }
}

template <int D>
void SoilModule<D>::prepare(Simulation<D>& sim) {
  with_kernel<D>(sim.constants.kernel, sim.h, [&](const auto& k) {
    with_periodic(sim.periodic, [&](const auto& per) {
      // The velocity pass of "dkd" reads the walls' velocity only.
      // A skin starts from the extrapolated stress: the first pass extrapolates it, also when
      // it is a velocity pass ("dkd").
      if (sim.forces_pass || (p_.rock_skin && !skin_ready_))
        this->template extrapolate_walls<true>(sim, k, per);
      else
        this->template extrapolate_walls<false>(sim, k, per);
    });
  });
}

// Adami et al. 2012, Eq. 27, for the stress tensor: sigma_w = sum_s sigma_s W / sum_s W with the
// hydrostatic term on its isotropic part, -(g - a_w) . sum_s rho_s r_ws W / sum_s W, and the
// no-slip velocity v~_w = 2 v_w - sum_s v_s W / sum_s W (Eq. 22). a_w: Simulation::solid_acc
// (0 for fixed walls, the rigid-body point acceleration for rocks). Without kStress only the
// velocity (and the Shepard sum): what a pass without forces reads.
template <int D>
template <bool kStress, class K, class P>
void SoilModule<D>::extrapolate_walls(Simulation<D>& sim, const K& kernel, const P& per) {
  ParticleSet<D>& s = sim.solids;
  const std::size_t ns = s.size();
  const Vec<D>* xs = s.pos().data();
  const Vec<D>* vs = s.vel().data();
  Sym3* stress = sim.solid_stress.data();
  Vec<D>* vext = sim.solid_vel_ext.data();
  double* wsum = sim.solid_wsum.data();
  double* rho_s = s.rho().data();
  const Vec<D>* x = g_.pos().data();
  const Vec<D>* v = g_.vel().data();
  const double* rho = g_.rho().data();
  const Sym3* sig = stress_.data();
  const Vec<D>* normal = sim.solid_normal.data();
  const std::uint16_t* mat_s = s.mat().data();
  const std::uint8_t* noslip = sim.noslip_of_mat.data();
  const Vec<D> gravity = sim.gravity;
  const Vec<D>* acc_s = sim.solid_acc.data();
  const bool wall_shear = p_.wall_shear;
  const bool skin = p_.rock_skin;
  const std::int32_t* body_of = sim.solid_body.data();
  const std::uint32_t* sid = s.id().data();
  const double* vol = vol_.data();
  const double vol_w = std::pow(sim.dp, D);
  const double r2max = kernel.support() * kernel.support();
  // The fit along the wall needs its offsets to spread by at least 0.2 h (a kernel holds
  // about h / dp particles each side of the wall particle along it).
  const double min_var = 0.04 * sim.h * sim.h;
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < ns; ++w) {
    WallSums<D> sum;
    Sym3 ss;
    Vec<D> sd = Vec<D>::Zero();
    // The moments of the stress fit along the wall (soil/wall_shear.hpp), when it is on.
    Eigen::Matrix<double, D, D> sdd = Eigen::Matrix<double, D, D>::Zero();
    std::array<Vec<D>, 6> ssd;
    ssd.fill(Vec<D>::Zero());
    // The skin (soil/rock_skin.hpp): the rock particle's velocity gradient over the soil, in
    // the pass whose rate the skin integrates ("symplectic": every force evaluation; "dkd":
    // the velocity passes, and the first pass, which starts the skin).
    const bool skin_w = skin && body_of[w] >= 0;
    const bool skin_rate_w = skin_w && (!kStress || !dkd_ || !skin_ready_);
    Eigen::Matrix3d Lw = Eigen::Matrix3d::Zero();
    for_each_in_support<D>(grid_.grid(), kernel, per, xs[w], x, [&](std::uint32_t f, double W, const Vec<D>& dx) {
      if (skin_rate_w) {
        const double F = kernel.F(dx.norm());  // grad_w W_wf = F dx, dx = x_w - x_f
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b) Lw(a, b) -= vol[f] * (vs[w][a] - v[f][a]) * F * dx[b];
      }
      sum.add_velocity(W, v[f]);
      if constexpr (!kStress) return;
      ss = sym_axpy(ss, W, sig[f]);
      sum.add_hydrostatic(W, rho[f], dx);
      if (wall_shear) {
        sd += W * dx;
        sdd += W * dx * dx.transpose();
        for (int c = 0; c < 6; ++c) ssd[c] += (W * sig[f].c[c]) * dx;
      }
    });
    const double sw = sum.w;
    wsum[w] = sw;
    rho_s[w] = p_.rho;
    if (sw > 0) {
      // The velocity the soil sees: the extrapolated soil velocity v_s = sum v W / sum W
      // mirrored in the wall: all of it reversed relative to the wall for no-slip (Adami Eq. 22,
      // 2 v_w - v_s), only its normal part for free-slip. A mirror of each particle's own
      // velocity instead of the smooth extrapolation was unstable at free-slip walls.
      // The wall normal comes from the shape that made the wall (gencase). A normal taken
      // from the soil around the wall particle instead tilts near corners and the free
      // surface, and made a geostatic column 25x less accurate (3.5 % against 0.14 %).
      const Vec<D> vs_avg = sum.v / sw;
      const bool noslip_w = noslip[mat_s[w]];
      vext[w] = skin_w     ? vs[w]
                : noslip_w ? noslip_wall_velocity<D>(vs[w], vs_avg)
                           : freeslip_wall_velocity<D>(vs[w], vs_avg, normal[w]);
      if (skin_rate_w) {
        // The particles of its own body complete the support; moving rigidly, they add its spin.
        const int rock = Simulation<D>::kRockSolid;
        sim.solid_grid.for_each_cell_range(xs[w], rock, [&](std::uint32_t b0, std::uint32_t e0) {
          for (std::uint32_t k = b0; k < e0; ++k) {
            if (k == w || body_of[k] != body_of[w]) continue;
            const Vec<D> d = per.delta(xs[w], xs[k]);
            const double r2 = d.squaredNorm();
            if (r2 >= r2max) continue;
            const double F = kernel.F(std::sqrt(r2));
            for (int a = 0; a < D; ++a)
              for (int b = 0; b < D; ++b) Lw(a, b) -= vol_w * (vs[w][a] - vs[k][a]) * F * d[b];
          }
        });
      }
      if constexpr (!kStress) {
        // "dkd": the skin's rate with the other stress rates, in the velocity pass.
        if (skin_rate_w) dskin_[sid[w]] = soil::skin_stress_rate(skin_[sid[w]], Lw, el_);
        continue;
      }
      Sym3 sigw = sym_axpy(Sym3{}, 1.0 / sw, ss);
      // Pressure increase towards the wall (Eq. 27 without the continuum's own pressure);
      // a_w: the solid's acceleration (0 for walls).
      const double dp = adami_wall_pressure<D>(0.0, gravity - acc_s[w], sum.rho_r, sw);
      for (int c = 0; c < 3; ++c) sigw.c[c] -= dp;
      if (noslip_w) {
        if (wall_shear) {
          const Vec<D> m = sd / sw;
          const Eigen::Matrix<double, D, D> cov = sdd / sw - m * m.transpose();
          std::array<Vec<D>, 6> cross;
          for (int c = 0; c < 6; ++c) cross[c] = ssd[c] / sw - (ss.c[c] / sw) * m;
          Vec<D> div_t;
          const Vec<D>& n = normal[w];
          if (soil::tangential_stress_divergence<D>(n, cov, cross, min_var, div_t)) {
            const Sym3 shear =
                soil::wall_shear_term<D>(n, gravity - acc_s[w], sum.rho_r.dot(n) / sw, m.dot(n), div_t);
            sigw = sym_axpy(sigw, soil::admissible_shear_fraction(sigw, shear, dp_), shear);
          }
        }
      } else {
        // A free-slip wall carries no shear traction: mirror the stress in the wall plane,
        // sigma_w -> M sigma_w M with M = I - 2 n n^T, which reverses the normal-tangential
        // components, so that they cancel in the pair sum sigma_i + sigma_w.
        sigw = reflect(sigw, normal[w]);
      }
      if (skin_w) {
        Sym3& sk = skin_[sid[w]];
        if (!skin_ready_) sk = sigw;  // the first pass: Adami's extrapolation
        if (skin_rate_w) dskin_[sid[w]] = soil::skin_stress_rate(sk, Lw, el_);
        sigw = sk;
      }
      stress[w] = sigw;
    } else {
      if constexpr (kStress) stress[w] = Sym3{};
      vext[w] = vs[w];
      if (skin_w) dskin_[sid[w]] = Sym3{};  // no soil in reach: the skin rests
    }
  }
  if constexpr (kStress)
    if (skin) skin_ready_ = true;
}

template <int D>
void SoilModule<D>::rates(Simulation<D>& sim) {
  select_strength(sim.time);
  with_kernel<D>(sim.constants.kernel, sim.h, [&](const auto& k) {
    with_periodic(sim.periodic, [&](const auto& per) {
      if (p_.gradient_correction) correction_with(sim, k, per);
      if (dkd_)
        this->template rates_pass<Pass::Force>(sim, k, per);
      else
        this->template rates_pass<Pass::All>(sim, k, per);
    });
  });
}

template <int D>
void SoilModule<D>::velocity_rates(Simulation<D>& sim) {
  select_strength(sim.time);
  with_kernel<D>(sim.constants.kernel, sim.h, [&](const auto& k) {
    with_periodic(sim.periodic,
                  [&](const auto& per) { this->template rates_pass<Pass::Velocity>(sim, k, per); });
  });
}

// Bonet & Lok 1999 (corrected kernel gradient), in the form that makes the stress pair force
// conserve angular momentum: with C_k = M_k^-1, M_k = sum_j V_j grad_k W_kj (x) (x_j - x_k)
// over k's pair partners (soil and solids for a soil particle, soil for a solid one), the sum
// sum_j V_j x_kj x (sigma_k C_k grad_k W_kj) is -eps : sigma_k = 0 for a symmetric sigma_k, so
// the torques of (sigma_i C_i + sigma_j C_j) grad W / (rho_i rho_j) cancel over all pairs.
// Where M is poorly conditioned (an isolated particle; a solid particle whose soil partners
// sit near the edge of its support) C is zero rather than the identity: that particle's own
// stress term drops out of its pairs and angular momentum stays exact (the identity left
// 5.5e-7 of it in the closed test, zero leaves round-off).
template <int D>
template <class K, class P>
void SoilModule<D>::correction_with(Simulation<D>& sim, const K& kernel, const P& per) {
  const std::size_t n = g_.size(), ns = sim.solids.size();
  const Vec<D>* x = g_.pos().data();
  const double* vol = vol_.data();
  const Vec<D>* xs = sim.solids.pos().data();
  const double r2max = kernel.support() * kernel.support();
  const double vol_w = std::pow(sim.dp, D);
  const int nt = omp_get_max_threads();
  m_t_.prepare(nt);
  ms_t_.prepare(nt);
  // -F dx (x) dx = grad_i W_ij (x) (x_j - x_i) with grad_i W_ij = F (x_i - x_j); the same
  // product serves j, whose gradient and separation both change sign.
  auto outer = [](double F, const Vec<D>& dx, Mat& to, double w) {
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) to[a * D + b] -= w * F * dx[a] * dx[b];
  };
  for_each_half_pair<D>(
      grid_.grid(), x, n, r2max, nt,
      [&](int t) {
        m_t_.zeroed(t, n, Mat{});
        ms_t_.zeroed(t, ns, Mat{});
      },
      [&](int t, std::size_t i, const std::uint32_t* nb, const double* nb_r2, std::uint32_t cnt) {
        std::vector<Mat>& Mt = m_t_.per_thread[t];
        Mat Mi{};
        for (std::uint32_t k = 0; k < cnt; ++k) {
          const std::uint32_t j = nb[k];
          const Vec<D> dx = per.delta(x[i], x[j]);
          const double F = kernel.F(std::sqrt(nb_r2[k]));
          outer(F, dx, Mi, vol[j]);
          outer(F, dx, Mt[j], vol[i]);
        }
        sim.solid_grid.for_each_range(x[i], [&](std::uint32_t b, std::uint32_t e) {
          for (std::uint32_t j = b; j < e; ++j) {
            const Vec<D> dx = per.delta(x[i], xs[j]);
            const double r2 = dx.squaredNorm();
            if (r2 >= r2max) continue;
            const double F = kernel.F(std::sqrt(r2));
            outer(F, dx, Mi, vol_w);
            outer(F, dx, ms_t_.per_thread[t][j], vol[i]);
          }
        });
        for (int q = 0; q < D * D; ++q) Mt[i][q] += Mi[q];
      });
  // Below these smallest eigenvalues of M (about 1 for a full support, 0.5 at a flat free
  // surface) C is zero. Soil: only a particle with next to no neighbours. Solids: a wall or
  // rock particle that soil covers thinly (a back layer): their inverses reached 1e3 and blew
  // T-Case 1 up at 1e-8 on det M; 0.1 keeps it stable (docs/validation.md, "Rigid rocks").
  constexpr double kSoilMinEig = 1e-4, kSolidMinEig = 0.1;
  auto invert = [&](ThreadArrays<Mat>& parts, std::size_t k, double min_eig) {
    Eigen::Matrix<double, D, D> M = Eigen::Matrix<double, D, D>::Zero();
    for (int t = 0; t < nt; ++t)
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) M(a, b) += parts.per_thread[t][k][a * D + b];
    const Eigen::Matrix<double, D, D> Ms = 0.5 * (M + M.transpose());
    const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>>(
                            Ms, Eigen::EigenvaluesOnly).eigenvalues()[0];
    const Eigen::Matrix<double, D, D> Cm =
        lmin > min_eig ? Eigen::Matrix<double, D, D>(M.inverse())
                       : Eigen::Matrix<double, D, D>::Zero();
    Mat c;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) c[a * D + b] = Cm(a, b);
    return c;
  };
  corr_.resize(n);
  corr_s_.resize(ns);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) corr_[i] = invert(m_t_, i, kSoilMinEig);
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < ns; ++j) corr_s_[j] = invert(ms_t_, j, kSolidMinEig);
}

// L M^-1 for the hourglass control, M summed over the threads: exact for a linear velocity
// field wherever M is invertible, at a free surface (smallest eigenvalue of M about 0.5) and
// a corner too, where L alone falls short by the kernel's missing part and the control would
// damp the resolved flow. Where M is poorly conditioned (a particle with few neighbours) L is
// kept as it is.
template <int D>
typename SoilModule<D>::Mat SoilModule<D>::renormalised_gradient(const Eigen::Matrix3d& L,
                                                                 std::size_t i, int nt) const {
  constexpr double kMinEig = 0.2;
  Eigen::Matrix<double, D, D> M = Eigen::Matrix<double, D, D>::Zero();
  for (int t = 0; t < nt; ++t)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) M(a, b) += hgm_t_.per_thread[t][i][a * D + b];
  const Eigen::Matrix<double, D, D> Ld = L.template topLeftCorner<D, D>();
  // M is symmetric (M_ab = -sum_j V_j F_ij x_a x_b): its eigenvalues in closed form (Eigen's
  // computeDirect, 2x2 and 3x3), not the iterative QR, which took a tenth of a soil run.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> eig;
  eig.computeDirect(M, Eigen::EigenvaluesOnly);
  const double lmin = eig.eigenvalues()[0];
  const Eigen::Matrix<double, D, D> Lc =
      lmin > kMinEig ? Eigen::Matrix<double, D, D>(Ld * M.inverse()) : Ld;
  Mat out;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) out[a * D + b] = Lc(a, b);
  return out;
}

template <int D>
template <typename SoilModule<D>::Pass kPass, bool kMulti, class K, class P>
void SoilModule<D>::rates_with(Simulation<D>& sim, const K& kernel, const P& per) {
  // kV: the rates the velocity drives (density rate, velocity gradient, stress rate, dt);
  // kF: the accelerations and the solids' reactions. The symplectic scheme computes both in
  // one pass, "dkd" each in its own (Module::supports_dkd).
  constexpr bool kV = kPass != Pass::Force, kF = kPass != Pass::Velocity;
  const std::size_t n = g_.size();
  const Vec<D>* x = g_.pos().data();
  const Vec<D>* v = g_.vel().data();
  const double* rho = g_.rho().data();
  const double* mass = g_.mass().data();
  const double* vol = vol_.data();
  const Sym3* sig = stress_.data();
  const Sym3* art = art_.data();

  const ParticleSet<D>& s = sim.solids;
  const Vec<D>* xs = s.pos().data();
  const Vec<D>* vs = s.vel().data();
  const Sym3* stress_s = sim.solid_stress.data();
  const Vec<D>* vext_s = sim.solid_vel_ext.data();

  const double h = sim.h;
  const double r2max = kernel.support() * kernel.support();
  const double eta2 = 0.01 * h * h;
  const bool corr = p_.gradient_correction;
  // One material: its coefficients; several: per pair from pair_mix_ (kMulti).
  const std::size_t nm = mats_.size();
  const PairMix* mix = pair_mix_.data();
  const std::uint8_t* lm = lmat_.data();
  const double beta = mix[0].beta;
  const double minus_alpha_cp = mix[0].minus_alpha_cp;  // -alpha c of Monaghan's viscosity, on c_p
  // The walls take the density of the soil particle they face.
  const double rho_w = p_.rho, m_w = p_.rho * std::pow(sim.dp, D), vol_w = std::pow(sim.dp, D);
  const bool art_on = art_any_;
  // Whether a particle has an artificial stress (a principal stress in tension): most of a
  // slope is in compression, and a pair with none skips the factor f_ij^n.
  const std::uint8_t* tensile = tensile_.data();
  const bool diffuse = p_.stress_diffusion > 0;
  const double diff_coef = 2.0 * p_.stress_diffusion * h * cp_;
  // Lithostatic stress difference sigma_L(j) - sigma_L(i) = rho g (z_j - z_i) (K0 laterally):
  // removed from the diffused difference (Feng et al. 2021) so that a geostatic state is steady.
  const double gmag = sim.gravity.norm();
  const bool hg = hg_any_;
  const double hg_nu = mix[0].hg_nu;
  const std::array<double, D * D>* Lg = gradv_.data();
  constexpr int S = 2 + D * D;  // per particle: drho, max |mu|, L (row-major)

  const int nt = omp_get_max_threads();
  acc_t_.prepare(nt);
  sca_t_.prepare(nt);
  if (diffuse) diff_t_.prepare(nt);
  const bool reactions = kF && sim.solid_force_needed;
  const std::size_t ns = s.size();
  // Rock particles also repel soil particles that come within their barrier radius
  // (rock_barrier.hpp).
  const bool rocks = sim.solids_move();
  const soil::RockBarrier barrier = soil::rock_barrier(sim.dp, h, cp_);
  if (reactions) wall_f_t_.prepare(nt);
  if (hg) hgm_t_.prepare(nt);


  for_each_half_pair<D>(
      grid_.grid(), x, n, r2max, nt,
      [&](int t) {
        if (kF) acc_t_.zeroed(t, n, Vec<D>::Zero());
        if (kV) sca_t_.zeroed(t, S * n, 0.0);
        if (kV && diffuse) diff_t_.zeroed(t, n, Sym3{});
        if (reactions) wall_f_t_.zeroed(t, ns, Vec<D>::Zero());
        if (kV && hg) hgm_t_.zeroed(t, n, Mat{});
      },
      [&](int t, std::size_t i, const std::uint32_t* nb, const double* nb_r2, std::uint32_t cnt) {
        Vec<D>* A = kF ? acc_t_.per_thread[t].data() : nullptr;
        double* Sc = kV ? sca_t_.per_thread[t].data() : nullptr;
        Sym3* Df = kV && diffuse ? diff_t_.per_thread[t].data() : nullptr;
        const Vec<D> xi = x[i], vi = v[i];
        const double rhoi = rho[i], mi = mass[i], voli = vol[i];
        const Sym3 si = sig[i], Ri = art[i];
        const PairMix* mix_i = kMulti ? mix + lm[i] * nm : mix;
        const double rho_wi = kMulti ? mats_[lm[i]].p.rho : rho_w;
        const double m_wi = kMulti ? rho_wi * vol_w : m_w;
        Vec<D> ai = Vec<D>::Zero();
        double dri = 0, visc_i = kV ? Sc[S * i + 1] : 0.0;
        double Li[D * D] = {};
        Mat Mhg{};
        Sym3 Dfi;
        for (std::uint32_t k = 0; k < cnt; ++k) {
          // Plain scalar arrays, not Eigen 2-vectors: with Eigen the pair force was computed
          // lane by lane, stored and reloaded as one packed value, a load the CPU cannot
          // forward from the two stores (perf annotate put a quarter of this loop's samples
          // on it; the gain measured was a few per cent, docs/performance.md step 6). Same
          // operations in the same order: results bitwise the same.
          const std::uint32_t j = nb[k];
          const double r2 = nb_r2[k];
          const double r = std::sqrt(r2);
          const double F = kernel.F(r);
          const Vec<D>& xj = x[j];
          const Vec<D>& vj = v[j];
          double xij[D], gW[D], dv[D];
          double vdx = 0;
          for (int a = 0; a < D; ++a) {
            // x_i - x_j by the minimum image along x (core/periodic.hpp).
            xij[a] = a == 0 ? per.image(xi[0] - xj[0]) : xi[a] - xj[a];
            gW[a] = F * xij[a];
            dv[a] = vi[a] - vj[a];
            vdx += dv[a] * xij[a];
          }
          // The terms in the order of the symplectic scheme's single pass (All), each under the
          // pass it belongs to.
          const double rhoj = rho[j], mj = mass[j];
          const double mu = monaghan_mu(h, vdx, r2, eta2);
          const double pi_ij =
              kF ? (kMulti ? monaghan_pi(vdx, mu, mix_i[lm[j]].minus_alpha_cp, mix_i[lm[j]].beta, rhoi, rhoj)
                           : monaghan_pi(vdx, mu, minus_alpha_cp, beta, rhoi, rhoj))
                 : 0.0;
          if constexpr (kV) visc_i = std::max(visc_i, std::abs(mu));
          const double inv_rr = 1.0 / (rhoi * rhoj);
          const Sym3& sj = sig[j];
          double vg = 0;
          if constexpr (kV)
            for (int a = 0; a < D; ++a) vg += dv[a] * gW[a];
          if constexpr (kF) {
            Vec<D>& Aj = A[j];
            if (!corr) {
              double T[6];
              for (int c = 0; c < 6; ++c) T[c] = (si.c[c] + sj.c[c]) * inv_rr;
              if (art_on && (tensile[i] | tensile[j])) {
                const double fn = art_f_(r);
                const Sym3& Rj = art[j];
                for (int c = 0; c < 6; ++c) T[c] += fn * (Ri.c[c] + Rj.c[c]);
              }
              for (int a = 0; a < D; ++a) {
                double s = 0;
                for (int b = 0; b < D; ++b) s += T[kSymIndex[a][b]] * gW[b];
                const double f = s - pi_ij * gW[a];  // (T - Pi I) grad W, component a
                ai[a] += mj * f;
                Aj[a] -= mi * f;
              }
            } else {
              // Bonet & Lok: each particle's stress acts through its own corrected gradient,
              // (sigma_i C_i + sigma_j C_j) grad W / (rho_i rho_j).
              double gi[D], gj[D];
              corrected<D>(corr_[i], gW, gi);
              corrected<D>(corr_[j], gW, gj);
              const bool art_ij = art_on && (tensile[i] | tensile[j]);
              const double fn = art_ij ? art_f_(r) : 0.0;
              const Sym3& Rj = art[j];
              for (int a = 0; a < D; ++a) {
                double s = 0;
                for (int b = 0; b < D; ++b) {
                  const int q = kSymIndex[a][b];
                  s += (si.c[q] * gi[b] + sj.c[q] * gj[b]) * inv_rr;
                  if (art_ij) s += fn * (Ri.c[q] + Rj.c[q]) * gW[b];
                }
                const double f = s - pi_ij * gW[a];
                ai[a] += mj * f;
                Aj[a] -= mi * f;
              }
            }
          }
          if (hg) {
            // Hourglass control (soil/hourglass.hpp), on the pair's v_ij = dv and x_ij.
            double e[D];
            if constexpr (kV) {
              // M = sum_j V_j grad_i W_ij (x) (x_j - x_i) = -sum_j V_j F x_ij (x) x_ij, both
              // ends, which renormalises the velocity gradient the control keeps.
              Mat& Mj = hgm_t_.per_thread[t][j];
              for (int a = 0; a < D; ++a)
                for (int b = 0; b < D; ++b) {
                  const double o = F * xij[a] * xij[b];
                  Mhg[a * D + b] -= vol[j] * o;
                  Mj[a * D + b] -= voli * o;
                }
            }
            if constexpr (kF) {
              Vec<D>& Aj = A[j];
              soil::hourglass_residual<D>(dv, Lg[i].data(), Lg[j].data(), xij, e);
              const double q = soil::hourglass_pair_factor(kMulti ? mix_i[lm[j]].hg_nu : hg_nu, rhoi,
                                                           rho[j], F, nb_r2[k], eta2);
              for (int a = 0; a < D; ++a) {
                ai[a] += mass[j] * q * e[a];
                Aj[a] -= mi * q * e[a];
              }
            }
          }
          if constexpr (!kV) continue;
          dri += mj * vg;
          double* Sj = &Sc[S * j];
          Sj[0] += mi * vg;
          Sj[1] = std::max(Sj[1], std::abs(mu));
          // L = -sum V (v_i - v_j) (x) grad_i W for both ends (grad_j W_ji = -grad_i W_ij).
          const double volj = vol[j];
          for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b) {
              const double o = dv[a] * gW[b];
              Li[a * D + b] -= volj * o;
              Sj[2 + a * D + b] -= voli * o;
            }
          if (diffuse) {
            const double rd2 = nb_r2[k];
            const double dz = x[j][D - 1] - xi[D - 1];
            Sym3 psi = sym_axpy(sig[j], -1.0, si);
            const double dL = p_.rho * gmag * dz;
            for (int c = 0; c < 3; ++c) psi.c[c] -= (c == D - 1 ? 1.0 : p_.k0) * dL;
            const double w = -diff_coef * F * rd2 / (rd2 + eta2);
            Dfi = sym_axpy(Dfi, w * vol[j], psi);
            Df[j] = sym_axpy(Df[j], -w * voli, psi);
          }
        }
        // Solids: pair terms with the extrapolated stress; their density and mass are the
        // soil's. The fixed walls' pairs, then the rocks' (kRock), which add the barrier.
        auto solid_pairs = [&](auto rock_pairs) {
          constexpr bool kRock = decltype(rock_pairs)::value;
          const int kind = kRock ? Simulation<D>::kRockSolid : Simulation<D>::kWallSolid;
          sim.solid_grid.for_each_cell_range(xi, kind, [&](std::uint32_t b, std::uint32_t e) {
            for (std::uint32_t j = b; j < e; ++j) {
              const Vec<D> dx = per.delta(xi, xs[j]);
              const double r2 = dx.squaredNorm();
              if (r2 >= r2max) continue;
              const double r = std::sqrt(r2);
              const double F = kernel.F(r);
              const Vec<D> gW = F * dx;
              // The wall's velocity as the soil sees it (prepare): no-slip or free-slip mirror.
              const Vec<D> dv = vi - vext_s[j];
              const double vdx = dv.dot(dx);
              const double mu = monaghan_mu(h, vdx, r2, eta2);
              if constexpr (kV) {
                visc_i = std::max(visc_i, std::abs(mu));
                for (int a = 0; a < D; ++a)
                  for (int bb = 0; bb < D; ++bb) Li[a * D + bb] -= vol_w * dv[a] * gW[bb];
                if (hg)
                  for (int a = 0; a < D; ++a)
                    for (int b = 0; b < D; ++b) Mhg[a * D + b] -= vol_w * F * dx[a] * dx[b];
                dri += m_wi * (vi - vs[j]).dot(gW);
              }
              if constexpr (!kF) continue;
              const double inv_rr = 1.0 / (rhoi * rho_wi);
              Sym3 Rw;  // the wall's artificial stress term, R_i mirrored: 2 f^n R_i
              if (art_on && tensile[i]) {
                const double fn = art_f_(r);
                for (int c = 0; c < 6; ++c) Rw.c[c] = 2.0 * fn * Ri.c[c];
              }
              const double pi_ij = kMulti ? monaghan_pi(vdx, mu, mix_i[lm[i]].minus_alpha_cp, mix_i[lm[i]].beta,
                                                        rhoi, rho_wi)
                                          : monaghan_pi(vdx, mu, minus_alpha_cp, beta, rhoi, rho_w);
              Vec<D> fw;
              if (!corr) {
                Sym3 T = sym_axpy(si, 1.0, stress_s[j]);
                for (int c = 0; c < 6; ++c) T.c[c] = T.c[c] * inv_rr + Rw.c[c];
                fw = m_wi * (contract<D>(T, gW) - pi_ij * gW);
              } else {
                // Bonet & Lok, as for soil pairs.
                Vec<D> gi, gw;
                corrected<D>(corr_[i], gW, gi);
                corrected<D>(corr_s_[j], gW, gw);
                fw = m_wi * ((contract<D>(si, gi) + contract<D>(stress_s[j], gw)) * inv_rr +
                            contract<D>(Rw, gW) - pi_ij * gW);
              }
              if (hg) {
                // The wall moves as the soil sees it (vext); its gradient is taken as i's.
                double e[D];
                soil::hourglass_residual<D>(dv.data(), Lg[i].data(), Lg[i].data(), dx.data(), e);
                const double q =
                    soil::hourglass_pair_factor(kMulti ? mix_i[lm[i]].hg_nu : hg_nu, rhoi, rho_wi, F, r2, eta2);
                for (int a = 0; a < D; ++a) fw[a] += m_wi * q * e[a];
              }
              if constexpr (kRock) {
                if (r < barrier.r0 && r > 0) {
                  const Vec<D> nrm = dx / r;
                  fw += soil::barrier_acceleration(barrier, r, (vi - vs[j]).dot(nrm)) * nrm;
                }
              }
              ai += fw;
              // Action = reaction: the solid particle gets minus the force it exerts on i.
              if (reactions) wall_f_t_.per_thread[t][j] -= mi * fw;
            }
          });
        };
        solid_pairs(std::false_type{});
        if (rocks) solid_pairs(std::true_type{});
        if constexpr (kF) A[i] += ai;
        if constexpr (kV) {
          double* Si = &Sc[S * i];
          Si[0] += dri;
          Si[1] = visc_i;
          for (int q = 0; q < D * D; ++q) Si[2 + q] += Li[q];
          if (diffuse) Df[i] = sym_axpy(Df[i], 1.0, Dfi);
          if (hg)
            for (int q = 0; q < D * D; ++q) hgm_t_.per_thread[t][i][q] += Mhg[q];
        }
      });

  if (reactions) wall_f_t_.add_to(sim.solid_force, nt);
  finish_rates<kPass>(sim, nt);
}

// The per-thread sums of the pair loop, per particle: the acceleration (with gravity and
// damping), and in a pass with kV the density rate, the velocity gradient, the stress rate of
// the particle's model and its stable dt.
template <int D>
template <typename SoilModule<D>::Pass kPass>
void SoilModule<D>::finish_rates(const Simulation<D>& sim, int nt) {
  constexpr bool kV = kPass != Pass::Force, kF = kPass != Pass::Velocity;
  constexpr int S = 2 + D * D;  // per particle: drho, max |mu|, L (row-major)
  const std::size_t n = g_.size();
  const std::size_t nm = mats_.size();
  const Vec<D>* v = g_.vel().data();
  const Sym3* sig = stress_.data();
  const std::uint8_t* lm = lmat_.data();
  const bool diffuse = p_.stress_diffusion > 0;
  const bool hg = hg_any_;
  const double h = sim.h;
  const double cfl = sim.constants.cfl;
  const Vec<D> gravity = sim.gravity;
  // Bui & Fukagawa's damping force -c_d v, per material while its damping lasts.
  std::vector<double> c_d(nm);
  for (std::size_t m = 0; m < nm; ++m)
    c_d[m] = mats_[m].p.damping > 0 && sim.time < mats_[m].p.damping_until ? mats_[m].c_damp : 0.0;
  double dt_min = std::numeric_limits<double>::infinity();
  if constexpr (!kV) {
    // The accelerations alone.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      Vec<D> ai = gravity - c_d[lm[i]] * v[i];
      for (int t = 0; t < nt; ++t) ai += acc_t_.per_thread[t][i];
      acc_[i] = ai;
    }
    return;
  }
  for (auto& m : mats_) m.model->begin_rates(n);
#pragma omp parallel for schedule(static) reduction(min : dt_min)
  for (std::size_t i = 0; i < n; ++i) {
    const Material& mat = mats_[lm[i]];
    Vec<D> ai = gravity - c_d[lm[i]] * v[i];
    double dri = 0, visc = 0;
    double L[D * D] = {};
    Sym3 Dfi;
    for (int t = 0; t < nt; ++t) {
      const double* St = &sca_t_.per_thread[t][S * i];
      if constexpr (kF) ai += acc_t_.per_thread[t][i];
      dri += St[0];
      visc = std::max(visc, St[1]);
      for (int q = 0; q < D * D; ++q) L[q] += St[2 + q];
      if (diffuse) Dfi = sym_axpy(Dfi, 1.0, diff_t_.per_thread[t][i]);
    }
    // The velocity pass alone: the force criterion on the acceleration of the last kick.
    if constexpr (kF) acc_[i] = ai;
    else ai = acc_[i];
    drho_[i] = dri;
    Eigen::Matrix3d Lm = Eigen::Matrix3d::Zero();
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) Lm(a, b) = L[a * D + b];
    if (hg) gradv_[i] = renormalised_gradient(Lm, i, nt);
    const Sym3 eps_dot = strain_rate(Lm);
    const Spin3 omega = spin_rate(Lm);
    double lambda_dot = 0;
    Sym3 ds = mat.model->stress_rate(i, sig[i], eps_p_[i], eps_dot, omega, lambda_dot);
    lambda_dot_[i] = lambda_dot;
    if (diffuse) ds = sym_axpy(ds, 1.0, Dfi);
    dstress_[i] = ds;
    // Monaghan & Kos 1999 criteria on the P-wave speed (docs/case-format.md).
    dt_i_[i] = particle_dt(h, ai.norm(), mat.cp, visc);
    // The explicit viscous limit of the hourglass term, dt <= 0.125 h^2 / nu (Morris et al.
    // 1997), a bound that already holds its own safety margin: divided by the cfl that the
    // step multiplies every limit by, so that it binds only past that bound.
    if (hg) dt_i_[i] = std::min(dt_i_[i], 0.125 * h * h / (hg_nu_max_ * cfl));
    dt_min = std::min(dt_min, dt_i_[i]);
  }
  dt_stable_ = dt_min;
}

template <int D>
std::string SoilModule<D>::dt_limiter() const {
  if (dt_i_.empty()) return "";
  std::size_t k = 0;
  for (std::size_t i = 1; i < dt_i_.size(); ++i)
    if (dt_i_[i] < dt_i_[k]) k = i;
  std::ostringstream os;
  os << "particle " << g_.id()[k] << " (soil at [" << g_.pos()[k].transpose() << "] m, |v| = "
     << g_.vel()[k].norm() << " m/s, |a| = " << acc_[k].norm() << " m/s^2)";
  return os.str();
}

template <int D>
void SoilModule<D>::predict(Simulation<D>& sim, double dt) {
  select_strength(sim.time);
  if (dkd_) return drift_first_half(dt);
  grid_.moved(0.5 * dt, g_.vel());
  symplectic_predict<D>({g_.pos().data(), g_.vel().data(), g_.rho().data(), x_n_.data(),
                         v_n_.data(), rho_n_.data(), acc_.data(), drho_.data(), g_.size()},
                        dt);
  const std::size_t n = g_.size();
  for (auto& m : mats_) m.model->begin_update(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    stress_n_[i] = stress_[i];
    stress_[i] = sym_axpy(stress_[i], 0.5 * dt, dstress_[i]);
    mat_of(i).model->admissible(i, stress_[i], eps_p_[i]);
  }
  // The rock particles' skin (rock_stress="skin"), as the soil's stress: to t^n + dt/2.
  skin_n_ = skin_;
  advance_skin(skin_n_, 0.5 * dt);
}

template <int D>
void SoilModule<D>::correct(Simulation<D>& sim, double dt) {
  select_strength(sim.time);
  if (dkd_) return kick_and_drift(dt);
  symplectic_correct<D>({g_.pos().data(), g_.vel().data(), g_.rho().data(), x_n_.data(),
                         v_n_.data(), rho_n_.data(), acc_.data(), drho_.data(), g_.size()},
                        dt);
  grid_.moved(0.5 * dt, g_.vel());
  const std::size_t n = g_.size();
  const std::vector<double> flow_norm = flow_norms();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    stress_[i] = sym_axpy(stress_n_[i], dt, dstress_[i]);
    eps_p_[i] += mat_of(i).model->admissible(i, stress_[i], eps_p_[i]) + lambda_dot_[i] * dt * flow_norm[lmat_[i]];
  }
  // The skin, with the rate at the half step.
  advance_skin(skin_n_, dt);
}

// "dkd" (core/simulation.cpp): x' = x^n + dt/2 v^n, sigma' and rho' with the rates of the
// velocity pass at t^n; the velocity at the half step, for the viscous terms of the force
// pass only, is predicted with the acceleration of the last kick. The half step's return to
// the cone is a real update: its plastic strain counts. rho_n_ and stress_n_ then hold the
// half step's density and stress, from which the second half drifts.
template <int D>
void SoilModule<D>::drift_first_half(double dt) {
  grid_.moved(0.5 * dt, g_.vel());
  symplectic_predict<D>({g_.pos().data(), g_.vel().data(), nullptr, x_n_.data(), v_n_.data(),
                         nullptr, acc_.data(), nullptr, g_.size()},
                        dt);
  drift_state_half(g_.rho(), stress_, dt, true);
  rho_n_ = g_.rho();
  stress_n_ = stress_;
  advance_skin(skin_, 0.5 * dt);
  skin_n_ = skin_;
}

// v^{n+1} = v^n + dt a', x^{n+1} = x^n + dt (v^n + v^{n+1}) / 2 (= x' + dt/2 v^{n+1}). The
// velocity pass at t^{n+1} then reads the stress and density extrapolated with the rates of
// t^n, sigma' + dt/2 Dsigma^n and rho' + dt/2 Drho^n, so that its volumes and stress rates are
// those of t^{n+1} to O(dt^2); finish_step replaces them.
template <int D>
void SoilModule<D>::kick_and_drift(double dt) {
  symplectic_correct<D>({g_.pos().data(), g_.vel().data(), nullptr, x_n_.data(), v_n_.data(),
                         nullptr, acc_.data(), nullptr, g_.size()},
                        dt);
  grid_.moved(0.5 * dt, g_.vel());
  drift_state_half(rho_n_, stress_n_, dt, false);
  advance_skin(skin_n_, 0.5 * dt);
}

template <int D>
void SoilModule<D>::finish_step(Simulation<D>& sim, double dt) {
  select_strength(sim.time);
  drift_state_half(rho_n_, stress_n_, dt, true);
  advance_skin(skin_n_, 0.5 * dt);
}

// rho = rho0 + dt/2 Drho, sigma = sigma0 + dt/2 Dsigma returned to the cone, with the rates of
// the last velocity pass (rho0, sigma0: the half step's state, or the current one itself); the
// return and lambda_dot dt/2 count in eps_p where `plastic_counts` (not for the provisional
// state of kick_and_drift).
template <int D>
void SoilModule<D>::drift_state_half(const std::vector<double>& rho0, const std::vector<Sym3>& sigma0,
                                     double dt, bool plastic_counts) {
  const std::size_t n = g_.size();
  const double hdt = 0.5 * dt;
  const std::vector<double> flow_norm = flow_norms();
  auto& rho = g_.rho();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = rho0[i] + hdt * drho_[i];
    stress_[i] = sym_axpy(sigma0[i], hdt, dstress_[i]);
    const double ret = mat_of(i).model->admissible(i, stress_[i], eps_p_[i]);
    if (plastic_counts) eps_p_[i] += ret + lambda_dot_[i] * hdt * flow_norm[lmat_[i]];
  }
}

template <int D>
void SoilModule<D>::restore(const typename Module<D>::Fields& f) {
  const std::size_t n = g_.size();
  // The material column is the group's own (mat); lmat_ is derived from it.
  for (std::size_t i = 0; i < n; ++i) lmat_[i] = local_of_mat_[g_.mat()[i]];
  auto need = [&](const char* name, int nc) -> const std::vector<double>& {
    return snapshot_field(f, "soil column", name, nc, n);
  };
  const auto& s = need("stress", 6);
  const auto& e = need("eps_p", 1);
  const auto& d = need("disp", 3);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 6; ++c) stress_[i].c[c] = s[6 * i + c];
    eps_p_[i] = e[i];
    for (int a = 0; a < D; ++a) pos0_[i][a] = g_.pos()[i][a] - d[3 * i + a];
  }
  if (dkd_) {
    const auto& a = need("acc", 3);
    const auto& dr = need("drho", 1);
    const auto& ds = need("dstress", 6);
    const auto& ld = need("lambda_dot", 1);
    const auto& dt = need("dt_stable", 1);
    dt_stable_ = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      for (int q = 0; q < D; ++q) acc_[i][q] = a[3 * i + q];
      drho_[i] = dr[i];
      for (int c = 0; c < 6; ++c) dstress_[i].c[c] = ds[6 * i + c];
      lambda_dot_[i] = ld[i];
      dt_i_[i] = dt[i];
      dt_stable_ = std::min(dt_stable_, dt[i]);
    }
  }
  auto it = f.find("grad_v");
  if (it != f.end()) {
    const auto& L = need("grad_v", 9);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) gradv_[i][a * D + b] = L[9 * i + 3 * a + b];
  } else {
    for (auto& m : gradv_) m.fill(0.0);
  }
}

template <int D>
void SoilModule<D>::update_derived(Simulation<D>&) {
  const std::size_t n = g_.size();
  press_.resize(n);
  disp_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    press_[i] = -stress_[i].mean();
    disp_[i] = g_.pos()[i] - pos0_[i];
  }
}

template class SoilModule<2>;
template class SoilModule<3>;

void register_soil(Registry& r) {
  r.add(MaterialType{"soil", "soil/drucker-prager", MaterialKind::Continuum,
                     [](const XmlElem& e, const Constants& c) { return parse_soil(e, c).rho; },
                     false, {},
                     [](const XmlElem& e, const Constants& c) {
                       const SoilParams p = parse_soil(e, c);
                       return MaterialStrength{p.c, p.phi, p.rho, p.srf};
                     },
                     [](const std::vector<XmlElem>& es, const Constants& c, const std::string& integrator) {
                       std::vector<SoilParams> ps;
                       for (const auto& e : es) ps.push_back(parse_soil(e, c));
                       check_soil_set(es, ps, integrator == "dkd");
                     }});
  r.add(ModuleType{"soil/drucker-prager", [] { return std::make_unique<SoilModule<2>>(); },
                   [] { return std::make_unique<SoilModule<3>>(); }});
}

}  // namespace talus
