#include "fluid/wcsph_module.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/integrator.hpp"
#include "core/pair_loop.hpp"
#include "core/registry.hpp"
#include "core/simulation.hpp"
#include "core/sph_terms.hpp"
#include "core/wall_extrapolation.hpp"

namespace talus {


template <int D>
WcsphModule<D>::WcsphModule()
    : acc_(g_.template add<Vec<D>>("acc", false)),
      drho_(g_.template add<double>("drho", false)),
      press_(g_.template add<double>("p", false)),
      prs_(g_.template add<double>("p_over_rho2", false)),
      vol_(g_.template add<double>("vol", false)),
      dt_i_(g_.template add<double>("dt_stable", false)),
      x_n_(g_.template add<Vec<D>>("pos_n", true)),
      v_n_(g_.template add<Vec<D>>("vel_n", true)),
      rho_n_(g_.template add<double>("rho_n", true)) {}

template <int D>
void WcsphModule<D>::setup(Simulation<D>& sim, bool fresh) {
  // One fluid material per case: the registry's one_per_case refuses a second when the case
  // is read.
  int mat = -1;
  for (std::size_t m = 0; m < sim.materials.size(); ++m)
    if (sim.materials[m].module == name()) mat = static_cast<int>(m);
  if (mat < 0) throw InputError("fluid/wcsph: no <fluid> material in the case");
  // The material element is kept alive by the CaseDef the run was built from.
  p_ = parse_fluid(sim.materials[mat].xml(), sim.constants);

  const double gmag = sim.gravity.norm();
  const auto& x = g_.pos();
  double hswl = p_.hswl;
  if (hswl <= 0 && gmag > 0 && !x.empty()) {
    // DualSPHysics' automatic HSwl: the extent of the fluid along gravity.
    const Vec<D> up = -sim.gravity / gmag;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& xi : x) {
      lo = std::min(lo, xi.dot(up));
      hi = std::max(hi, xi.dot(up));
    }
    hswl = hi - lo;
  }
  p_.hswl = hswl;
  if (p_.c0 <= 0) {
    if (!(hswl > 0))
      throw InputError(sim.materials[mat].xml().where() + ": the fluid has no height along "
                       "gravity to derive c0 from (hswl = 0): give c0 or hswl");
    p_.c0 = p_.coefsound * std::sqrt(gmag * hswl);
  }
  eos_ = TaitEos{p_.rho0, p_.c0, p_.gamma};
  dkd_ = sim.exec.integrator == "dkd";

  if (fresh && p_.hydrostatic_init && gmag > 0 && !x.empty()) {
    // Hydrostatic initial density below the highest fluid particle (+ dp/2 to the surface).
    const Vec<D> up = -sim.gravity / gmag;
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& xi : x) top = std::max(top, xi.dot(up));
    top += 0.5 * sim.dp;
    auto& rho = g_.rho();
    for (std::size_t i = 0; i < x.size(); ++i)
      rho[i] = eos_.density(p_.rho0 * gmag * (top - x[i].dot(up)));
  }
  grid_.setup(sim.lo, sim.hi, sim.h, sim.periodic);
}

template <int D>
void WcsphModule<D>::log_config(std::ostream& os) const {
  os << "fluid/wcsph material '" << p_.name << "'\n"
     << "  rho0 = " << p_.rho0 << " kg/m^3, gamma = " << p_.gamma << "\n"
     << "  c0 = " << p_.c0 << " m/s (coefsound = " << p_.coefsound << ", hswl = " << p_.hswl
     << " m), B = " << eos_.B() << " Pa\n"
     << "  artificial viscosity alpha = " << p_.visco << ", beta = " << p_.visco_beta
     << ", wall factor = " << p_.visco_wall << "\n"
     << "  density diffusion = " << ddt_name(p_.ddt) << ", delta = " << p_.delta << "\n"
     << "  initial density = " << (p_.hydrostatic_init ? "hydrostatic" : "rho0") << "\n"
     << "  walls: pressure extrapolated from the fluid (Adami et al. 2012); no-slip walls also\n"
     << "         give the viscous term the extrapolated velocity, free-slip walls none\n";
}

template <int D>
typename Module<D>::Figures WcsphModule<D>::config_figures() const {
  return {{"rho0_kg_m3", p_.rho0}, {"gamma", p_.gamma}, {"c0_m_s", p_.c0}, {"B_Pa", eos_.B()},
          {"visco_alpha", p_.visco}, {"delta", p_.delta}};
}

template <int D>
void WcsphModule<D>::neighbours(Simulation<D>&) {
  grid_.update(g_);
  const auto& rho = g_.rho();
  const auto& mass = g_.mass();
  const std::size_t n = g_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    press_[i] = eos_.pressure(rho[i]);
    prs_[i] = press_[i] / (rho[i] * rho[i]);
    vol_[i] = mass[i] / rho[i];
  }
}

template <int D>
void WcsphModule<D>::prepare(Simulation<D>& sim) {
  with_kernel<D>(sim.constants.kernel, sim.h, [&](const auto& k) {
    with_periodic(sim.periodic, [&](const auto& per) { extrapolate_walls(sim, k, per); });
  });
}

// Adami et al. 2012 (core/wall_extrapolation.hpp): the wall pressure of Eq. 27 and the no-slip
// velocity of Eq. 22, a_w the solid's acceleration (0 for walls). The wall density follows from
// the EOS so that the pair terms stay symmetric.
template <int D>
template <class K, class P>
void WcsphModule<D>::extrapolate_walls(Simulation<D>& sim, const K& kernel, const P& per) {
  ParticleSet<D>& s = sim.solids;
  const std::size_t ns = s.size();
  const Vec<D>* xs = s.pos().data();
  const Vec<D>* vs = s.vel().data();
  double* rho_s = s.rho().data();
  Sym3* stress = sim.solid_stress.data();
  Vec<D>* vext = sim.solid_vel_ext.data();
  double* wsum = sim.solid_wsum.data();
  const Vec<D>* xf = g_.pos().data();
  const Vec<D>* vf = g_.vel().data();
  const double* rho_f = g_.rho().data();
  const double* pf = press_.data();
  const Vec<D> gravity = sim.gravity;
  const Vec<D>* acc_s = sim.solid_acc.data();
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < ns; ++w) {
    WallSums<D> sum;
    double sp = 0;
    for_each_in_support<D>(grid_.grid(), kernel, per, xs[w], xf, [&](std::uint32_t f, double W, const Vec<D>& dx) {
      sum.add_velocity(W, vf[f]);
      sum.add_hydrostatic(W, rho_f[f], dx);
      sp += pf[f] * W;
    });
    wsum[w] = sum.w;
    if (sum.w > 0) {
      const double pw = adami_wall_pressure<D>(sp, gravity - acc_s[w], sum.rho_r, sum.w);
      // Keep the EOS inverse defined: a wall pulled below -B/2 would otherwise reach rho <= 0.
      const double pw_safe = std::max(pw, -0.5 * eos_.B());
      stress[w] = Sym3::isotropic(-pw_safe);
      rho_s[w] = eos_.density(pw_safe);
      vext[w] = noslip_wall_velocity<D>(vs[w], sum.v / sum.w);
    } else {
      stress[w] = Sym3{};
      rho_s[w] = p_.rho0;
      vext[w] = vs[w];
    }
  }
}

template <int D>
template <typename WcsphModule<D>::Pass kPass>
void WcsphModule<D>::rates_pass(Simulation<D>& sim) {
  with_kernel<D>(sim.constants.kernel, sim.h, [&](const auto& k) {
    with_periodic(sim.periodic, [&](const auto& per) { this->template rates_with<kPass>(sim, k, per); });
  });
}

template <int D>
void WcsphModule<D>::rates(Simulation<D>& sim) {
  if (dkd_)
    rates_pass<Pass::Force>(sim);
  else
    rates_pass<Pass::All>(sim);
}

template <int D>
void WcsphModule<D>::velocity_rates(Simulation<D>& sim) {
  rates_pass<Pass::Velocity>(sim);
}

// kF: the momentum equation (pressure and viscosity) and the solids' reactions; kV: the
// continuity equation with its diffusion term, and the viscous speed |mu| of the dt criterion.
template <int D>
template <typename WcsphModule<D>::Pass kPass, class K, class P>
void WcsphModule<D>::rates_with(Simulation<D>& sim, const K& kernel, const P& per) {
  constexpr bool kV = kPass != Pass::Force, kF = kPass != Pass::Velocity;
  const std::size_t n = g_.size();
  const Vec<D>* x = g_.pos().data();
  const Vec<D>* v = g_.vel().data();
  const double* rho = g_.rho().data();
  const double* mass = g_.mass().data();
  const double* prs = prs_.data();
  const double* vol = vol_.data();

  const ParticleSet<D>& s = sim.solids;
  const Vec<D>* xs = s.pos().data();
  const Vec<D>* vs = s.vel().data();
  const double* rho_s = s.rho().data();
  const Sym3* stress_s = sim.solid_stress.data();
  const Vec<D>* vext_s = sim.solid_vel_ext.data();
  const std::uint16_t* mat_s = s.mat().data();
  const std::uint8_t* noslip = sim.noslip_of_mat.data();

  const double h = sim.h;
  const double r2max = kernel.support() * kernel.support();
  const double eta2 = 0.01 * h * h;
  const double c0 = eos_.c0;
  const double alpha = p_.visco, beta = p_.visco_beta;
  const double alpha_w = p_.visco * p_.visco_wall;
  // -alpha c of Monaghan's viscosity (core/sph_terms.hpp), for fluid pairs and for walls.
  const double minus_alpha_c = -alpha * c0, minus_alpha_w_c = -alpha_w * c0;
  const double vol_w = std::pow(sim.dp, D);
  const bool ddt = p_.ddt != DensityDiffusion::None && p_.delta > 0;
  const double ddt_coef = 2.0 * p_.delta * h * c0;
  // Fourtakas et al. 2019: remove the hydrostatic density difference, linearised
  // rho_H,ji = rho0 g.(x_j - x_i) / c0^2 = -(rho0/c0^2) g . dx  (dx = x_i - x_j).
  const Vec<D> kH = p_.ddt == DensityDiffusion::Fourtakas
                        ? Vec<D>((eos_.rho0 / (c0 * c0)) * sim.gravity)
                        : Vec<D>::Zero();

  // Each fluid pair once (core/pair_loop.hpp): the momentum and continuity terms are
  // antisymmetric in i, j up to the masses, so the pair's reaction goes to j.
  const int nt = omp_get_max_threads();
  if constexpr (kF) acc_t_.prepare(nt);
  if constexpr (kV) sca_t_.prepare(nt);
  const bool reactions = kF && sim.solid_force_needed;
  const std::size_t ns = sim.solids.size();
  if (reactions) wall_f_t_.prepare(nt);
  for_each_half_pair<D>(
      grid_.grid(), x, n, r2max, nt,
      [&](int t) {
        if constexpr (kF) acc_t_.zeroed(t, n, Vec<D>::Zero());
        if constexpr (kV) sca_t_.zeroed(t, 3 * n, 0.0);  // per particle: drho, ddt sum, max |mu|
        if (reactions) wall_f_t_.zeroed(t, ns, Vec<D>::Zero());
      },
      [&](int t, std::size_t i, const std::uint32_t* nb, const double* nb_r2, std::uint32_t cnt) {
      Vec<D>* A = kF ? acc_t_.per_thread[t].data() : nullptr;
      double* S = kV ? sca_t_.per_thread[t].data() : nullptr;
      const Vec<D> xi = x[i], vi = v[i];
      const double rhoi = rho[i], mi = mass[i], prs_i = prs[i], vol_i = vol[i];
      Vec<D> ai = Vec<D>::Zero();
      double dri = 0, ddti = 0, visc_i = kV ? S[3 * i + 2] : 0.0;
      for (std::uint32_t k = 0; k < cnt; ++k) {
        const std::uint32_t j = nb[k];
        const double r2 = nb_r2[k];
        const Vec<D> dx = per.delta(xi, x[j]);
        const double F = kernel.F(std::sqrt(r2));
        const double vdx = (vi - v[j]).dot(dx);
        const double rhoj = rho[j], mj = mass[j];
        const double mu = monaghan_mu(h, vdx, r2, eta2);
        if constexpr (kF) {
          const double pi_ij = monaghan_pi(vdx, mu, minus_alpha_c, beta, rhoi, rhoj);
          const double fac = (prs_i + prs[j] + pi_ij) * F;
          const Vec<D> fdx = fac * dx;
          ai -= mj * fdx;
          A[j] += mi * fdx;
        }
        if constexpr (kV) {
          const double amu = std::abs(mu);
          visc_i = std::max(visc_i, amu);
          const double vF = vdx * F;
          dri += mj * vF;
          double* Sj = &S[3 * j];
          Sj[0] += mi * vF;
          Sj[2] = std::max(Sj[2], amu);
          if (ddt) {
            const double psi = (rhoj - rhoi + kH.dot(dx)) * F;
            ddti += psi * vol[j];
            Sj[1] -= psi * vol_i;
          }
        }
      }

      sim.solid_grid.for_each_range(xi, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) {
          const Vec<D> dx = per.delta(xi, xs[j]);
          const double r2 = dx.squaredNorm();
          if (r2 >= r2max) continue;
          const double F = kernel.F(std::sqrt(r2));
          const double rhoj = rho_s[j];
          const double mj = rhoj * vol_w;
          // Continuity with the wall's own velocity; viscosity with the extrapolated one.
          double pi_ij = 0;
          if (noslip[mat_s[j]]) {
            const double vdx_ns = (vi - vext_s[j]).dot(dx);
            const double mu = monaghan_mu(h, vdx_ns, r2, eta2);
            if constexpr (kF) pi_ij = monaghan_pi(vdx_ns, mu, minus_alpha_w_c, beta, rhoi, rhoj);
            if constexpr (kV) visc_i = std::max(visc_i, std::abs(mu));
          }
          if constexpr (kF) {
            const double pj = -stress_s[j].c[0];
            const Vec<D> fw = (mj * (prs_i + pj / (rhoj * rhoj) + pi_ij) * F) * dx;
            ai -= fw;
            // Action = reaction: the solid particle gets minus the force it exerts on i.
            if (reactions) wall_f_t_.per_thread[t][j] += mi * fw;
          }
          if constexpr (kV) dri += mj * (vi - vs[j]).dot(dx) * F;
        }
      });
      if constexpr (kF) A[i] += ai;
      if constexpr (kV) {
        S[3 * i] += dri;
        S[3 * i + 1] += ddti;
        S[3 * i + 2] = visc_i;
      }
      });

  if (reactions) wall_f_t_.add_to(sim.solid_force, nt);

  // Sum the thread arrays (fixed order), add gravity, and find the stable dt.
  Vec<D>* acc = acc_.data();
  double* drho = drho_.data();
  double* dt_i = dt_i_.data();
  const Vec<D> gravity = sim.gravity;
  if constexpr (!kV) {
    // The accelerations alone.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      Vec<D> ai = gravity;
      for (int t = 0; t < nt; ++t) ai += acc_t_.per_thread[t][i];
      acc[i] = ai;
    }
    return;
  }
  double dt_min = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : dt_min)
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> ai = gravity;
    double dri = 0, ddti = 0, visc_max = 0;
    for (int t = 0; t < nt; ++t) {
      const double* St = &sca_t_.per_thread[t][3 * i];
      if constexpr (kF) ai += acc_t_.per_thread[t][i];
      dri += St[0];
      ddti += St[1];
      visc_max = std::max(visc_max, St[2]);
    }
    // The velocity pass alone: the force criterion on the acceleration of the last kick.
    if constexpr (kF) acc[i] = ai;
    else ai = acc[i];
    drho[i] = dri - (ddt ? ddt_coef * ddti : 0.0);
    // DualSPHysics' variable dt (Monaghan & Kos 1999): force and viscous/acoustic criteria.
    const double ci = eos_.sound_speed(rho[i]);
    dt_i[i] = particle_dt(h, ai.norm(), ci, visc_max);
    dt_min = std::min(dt_min, dt_i[i]);
  }
  dt_stable_ = dt_min;
}

template <int D>
std::string WcsphModule<D>::dt_limiter() const {
  std::size_t k = 0;
  for (std::size_t i = 1; i < dt_i_.size(); ++i)
    if (dt_i_[i] < dt_i_[k]) k = i;
  if (dt_i_.empty()) return "";
  std::ostringstream os;
  os << "particle " << g_.id()[k] << " (fluid at [" << g_.pos()[k].transpose() << "] m, |v| = "
     << g_.vel()[k].norm() << " m/s, |a| = " << acc_[k].norm() << " m/s^2, rho = " << g_.rho()[k]
     << " kg/m^3)";
  return os.str();
}

template <int D>
void WcsphModule<D>::predict(Simulation<D>&, double dt) {
  grid_.moved(0.5 * dt, g_.vel());
  if (dkd_) {
    // "dkd" (core/simulation.cpp): x' = x^n + dt/2 v^n, rho' = rho^n + dt/2 Drho^n with the
    // rate of the velocity pass at t^n; the half step's velocity, which only the viscous term
    // of the force pass reads, is predicted with the acceleration of the last kick. rho_n_
    // then holds rho', from which the second half drifts.
    symplectic_predict<D>({g_.pos().data(), g_.vel().data(), nullptr, x_n_.data(), v_n_.data(),
                           nullptr, acc_.data(), nullptr, g_.size()},
                          dt);
    drift_density_half(g_.rho(), dt);
    rho_n_ = g_.rho();
    return;
  }
  symplectic_predict<D>({g_.pos().data(), g_.vel().data(), g_.rho().data(), x_n_.data(),
                         v_n_.data(), rho_n_.data(), acc_.data(), drho_.data(), g_.size()},
                        dt);
}

template <int D>
void WcsphModule<D>::correct(Simulation<D>&, double dt) {
  if (dkd_) {
    // v^{n+1} = v^n + dt a', x^{n+1} = x' + dt/2 v^{n+1}. The velocity pass at t^{n+1} reads
    // the density extrapolated with the rate of t^n, rho' + dt/2 Drho^n (its pressures, volumes
    // and diffusion term to O(dt^2)); finish_step replaces it.
    symplectic_correct<D>({g_.pos().data(), g_.vel().data(), nullptr, x_n_.data(), v_n_.data(),
                           nullptr, acc_.data(), nullptr, g_.size()},
                          dt);
    grid_.moved(0.5 * dt, g_.vel());
    drift_density_half(rho_n_, dt);
    return;
  }
  symplectic_correct<D>({g_.pos().data(), g_.vel().data(), g_.rho().data(), x_n_.data(),
                         v_n_.data(), rho_n_.data(), acc_.data(), drho_.data(), g_.size()},
                        dt);
  grid_.moved(0.5 * dt, g_.vel());
}

// "dkd": rho^{n+1} = rho' + dt/2 Drho^{n+1}, with the rate the velocity pass has just computed.
template <int D>
void WcsphModule<D>::finish_step(Simulation<D>&, double dt) {
  drift_density_half(rho_n_, dt);
}

// rho = rho0 + dt/2 Drho, the density's half drift of "dkd" (rho0: the half step's density or
// the group's own column itself: element by element, each read before it is written).
template <int D>
void WcsphModule<D>::drift_density_half(const std::vector<double>& rho0, double dt) {
  const std::size_t n = g_.size();
  const double hdt = 0.5 * dt;
  double* rho = g_.rho().data();
  const double* drho = drho_.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) rho[i] = rho0[i] + hdt * drho[i];
}

template <int D>
void WcsphModule<D>::restore(const typename Module<D>::Fields& f) {
  if (!dkd_) return;
  const std::size_t n = g_.size();
  auto need = [&](const char* name, int nc) -> const std::vector<double>& {
    return snapshot_field(f, "fluid column", name, nc, n);
  };
  const auto& a = need("acc", 3);
  const auto& dr = need("drho", 1);
  const auto& dt = need("dt_stable", 1);
  dt_stable_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    for (int q = 0; q < D; ++q) acc_[i][q] = a[3 * i + q];
    drho_[i] = dr[i];
    dt_i_[i] = dt[i];
    dt_stable_ = std::min(dt_stable_, dt[i]);
  }
}

template <int D>
void WcsphModule<D>::update_derived(Simulation<D>&) {
  press_.resize(g_.size());
  const auto& rho = g_.rho();
  for (std::size_t i = 0; i < g_.size(); ++i) press_[i] = eos_.pressure(rho[i]);
}

template class WcsphModule<2>;
template class WcsphModule<3>;

void register_fluid(Registry& r) {
  r.add(MaterialType{"fluid", "fluid/wcsph", MaterialKind::Continuum,
                     [](const XmlElem& e, const Constants& c) { return parse_fluid(e, c).rho0; },
                     true, {}, {}, {}});
  r.add(ModuleType{"fluid/wcsph", [] { return std::make_unique<WcsphModule<2>>(); },
                   [] { return std::make_unique<WcsphModule<3>>(); }});
}

}  // namespace talus
