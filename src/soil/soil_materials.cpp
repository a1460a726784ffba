// The soil module's materials: each <soil> of a case with its parameters and model, the
// checks of what they must share, the geostatic start of one or several materials, and what
// run.log and run.json say of them (SoilModule, soil_module.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <string>

#include "core/errors.hpp"
#include "core/simulation.hpp"
#include "soil/soil_materials.hpp"
#include "soil/soil_module.hpp"

namespace talus {

// The checks across the <soil> materials of one case (`where`: their elements, `ps`: their
// parameters): gencase and the run's setup both make them. Settings of the whole run (strength
// reduction, the gradient correction, the artificial-stress exponent) must agree; stress
// diffusion and the equilibrium wall stress are written for one material; mu(I) keeps each
// particle's cone from the last rate pass, which a snapshot does not hold, so a resumed dkd run
// would start from the static cone.
void check_soil_set(const std::vector<XmlElem>& where, const std::vector<SoilParams>& ps, bool dkd) {
  if (ps.size() > 255) where[255].fail("at most 255 <soil> materials per case");
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (dkd && ps[k].model->name() == "mu-i") where[k].fail("model=\"mu-i\" needs integrator=\"symplectic\"");
  const SoilParams& a = ps[0];
  for (std::size_t k = 1; k < ps.size(); ++k) {
    const SoilParams& b = ps[k];
    auto same = [&](bool eq, const char* attr, const char* why) {
      if (!eq)
        where[k].fail(std::string("attribute '") + attr + "' differs from soil '" + a.name +
                      "': it must be the same in every <soil> of the case (" + why + ")");
    };
    const char* srf_why = "strength reduction weakens the whole soil by one factor";
    same(b.srf == a.srf, "srf", srf_why);
    same(b.srf_from == a.srf_from, "srf_from", srf_why);
    same(b.srf_ramp == a.srf_ramp, "srf_ramp", srf_why);
    same(b.gradient_correction == a.gradient_correction, "gradient_correction",
         "the correction acts on pairs of any two materials");
    same(b.art_n == a.art_n, "art_stress_n", "the pair factor f_ij^n is tabulated once");
  }
  if (ps.size() > 1)
    for (std::size_t k = 0; k < ps.size(); ++k) {
      if (ps[k].stress_diffusion > 0)
        where[k].fail("attribute 'stress_diffusion': written for a case with one soil material "
                      "(its lithostatic part assumes one density and K0)");
      if (ps[k].wall_shear)
        where[k].fail("wall_shear=\"equilibrium\": written for a case with one soil material "
                      "(its limit is one cone)");
      if (ps[k].rock_skin)
        where[k].fail("rock_stress=\"skin\": written for a case with one soil material "
                      "(the skin takes that soil's elastic moduli)");
    }
}

// Each <soil> of the case is a material with its own parameters and model (check_soil_set:
// what they must share).
template <int D>
void SoilModule<D>::setup_materials(Simulation<D>& sim) {
  mats_.clear();
  local_of_mat_.assign(sim.materials.size(), 0);
  std::vector<XmlElem> where;
  std::vector<SoilParams> ps;
  for (std::size_t m = 0; m < sim.materials.size(); ++m) {
    if (sim.materials[m].module != name()) continue;
    where.push_back(sim.materials[m].xml());
    ps.push_back(parse_soil(where.back(), sim.constants));
    local_of_mat_[m] = static_cast<std::uint8_t>(std::min<std::size_t>(ps.size() - 1, 255));
  }
  if (ps.empty()) throw InputError("soil/drucker-prager: no <soil> material in the case");
  check_soil_set(where, ps, sim.exec.integrator == "dkd");
  for (auto& p : ps) {
    Material mt;
    mt.p = std::move(p);
    mt.model = mt.p.model.get();
    mt.cp = mt.p.p_wave_speed();
    // Bui & Fukagawa: damping force -c_d v with c_d = xi sqrt(E / (rho h^2)).
    mt.c_damp = mt.p.damping * std::sqrt(mt.p.E / (mt.p.rho * sim.h * sim.h));
    mats_.push_back(std::move(mt));
  }
  multi_ = mats_.size() > 1;
  const SoilParams& a = mats_[0].p;
  p_ = a;
  cp_ = 0;
  hg_any_ = art_any_ = false;
  hg_nu_max_ = 0;
  for (const auto& m : mats_) {
    cp_ = std::max(cp_, m.cp);
    hg_any_ = hg_any_ || m.p.hourglass > 0;
    art_any_ = art_any_ || m.p.art_eps > 0;
    hg_nu_max_ = std::max(hg_nu_max_, m.p.hourglass * m.cp * sim.h);
  }
  // A pair of two materials takes the mean of their coefficients; a pair within one material
  // its own, computed as the single-material loop does.
  const std::size_t nm = mats_.size();
  pair_mix_.assign(nm * nm, PairMix{});
  for (std::size_t i = 0; i < nm; ++i)
    for (std::size_t j = 0; j < nm; ++j) {
      auto own = [&](std::size_t k) {
        const Material& m = mats_[k];
        return PairMix{-m.p.visco * m.cp, m.p.visco_beta, m.p.hourglass * m.cp * sim.h};
      };
      const PairMix pi = own(i), pj = own(j);
      pair_mix_[i * nm + j] =
          i == j ? pi
                 : PairMix{0.5 * (pi.minus_alpha_cp + pj.minus_alpha_cp), 0.5 * (pi.beta + pj.beta),
                           0.5 * (pi.hg_nu + pj.hg_nu)};
    }
}

// The geostatic start, down each lattice column of soil from its top z_top (the top particle
// + dp/2): sigma_v = sum_k rho_k g_v t_k over the layers above plus rho g_v (z_top - z) in the
// particle's own, with t_k the thickness of each material's run of particles (the interface
// midway between the last particle of one material and the first of the next); sigma_h =
// K0 sigma_v in the other directions (plane strain: sigma_zz too) with the particle's own K0.
// One material: sigma_v = rho0 g_v d at the depth d. A gravity tilted off the vertical axis
// adds the shear sigma_av = rho g_a d (a = x, y): the exact equilibrium of a layer with a level
// top, d sigma_av / dz + rho g_a = 0 with no traction at the top (an infinite slope with the
// axes along it). A material with k0="none" starts unstressed but still loads the layers below
// it. A state outside the cone is counted (the first step returns it).
template <int D>
void SoilModule<D>::set_geostatic_stress(const Simulation<D>& sim) {
  // parse_soil has checked that gravity, if any, has a downward vertical component.
  if (sim.gravity.norm() == 0) return;
  const auto& x = g_.pos();
  auto column = [&](const Vec<D>& xi) {
    long key = static_cast<long>(std::floor(xi[0] / sim.dp));
    if constexpr (D == 3) key = key * 2000003L + static_cast<long>(std::floor(xi[1] / sim.dp));
    return key;
  };
  std::map<long, std::vector<std::uint32_t>> columns;
  for (std::size_t i = 0; i < x.size(); ++i) columns[column(x[i])].push_back(static_cast<std::uint32_t>(i));
  outside_cone_at_start_ = 0;
  for (auto& [key, idx] : columns) {
    std::sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return x[a][D - 1] > x[b][D - 1]; });
    Vec<D> above = Vec<D>::Zero();  // sum over the layers above of rho_k g t_k
    double z_top = x[idx[0]][D - 1] + 0.5 * sim.dp;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i = idx[k];
      if (k > 0 && lmat_[i] != lmat_[idx[k - 1]]) {
        const double z_if = 0.5 * (x[idx[k - 1]][D - 1] + x[i][D - 1]);
        above += (mat_of(idx[k - 1]).p.rho * (z_top - z_if)) * sim.gravity;
        z_top = z_if;
      }
      const Material& m = mat_of(i);
      if (m.p.k0_mode == K0Mode::None) continue;
      const double depth = z_top - x[i][D - 1];
      Vec<D> w;
      for (int a = 0; a < D; ++a) w[a] = above[a] + m.p.rho * sim.gravity[a] * depth;
      const double sv = w[D - 1], sh = m.p.k0 * sv;
      Sym3 s{{sh, sh, sh, 0, 0, 0}};
      s.c[D - 1] = sv;
      for (int a = 0; a < D - 1; ++a) s.c[kSymIndex[a][D - 1]] = w[a];
      stress_[i] = s;
      if (soil::yield_f(s, m.cone) > 1e-12 * (m.cone.k_c + std::abs(s.trace()))) ++outside_cone_at_start_;
    }
  }
}

template <int D>
void SoilModule<D>::log_config(std::ostream& os) const {
  // One block per material, each complete (the settings every material shares repeat).
  for (const Material& m : mats_) log_material(os, m);
  if (multi_)
    os << "soil: " << mats_.size() << " materials; the geostatic start sums the weight of the layers "
       << "above each particle,\n  and a pair of two materials takes the mean of their viscosity "
       << "and hourglass coefficients\n";
}

template <int D>
void SoilModule<D>::log_material(std::ostream& os, const Material& m) const {
  const SoilParams& p = m.p;
  const soil::ElasticModuli el = p.moduli();
  os << "soil/drucker-prager material '" << p.name << "'\n"
     << "  rho = " << p.rho << " kg/m^3, E = " << p.E << " Pa, nu = " << p.nu
     << " (K = " << el.K << " Pa, G = " << el.G << " Pa, P-wave speed " << m.cp << " m/s)\n"
     << "  c = " << p.c << " Pa, phi = " << p.phi * 180 / kPi << " deg, psi = "
     << p.psi * 180 / kPi << " deg\n";
  m.model->log_config(os);
  os << "  artificial viscosity alpha = " << p.visco << ", beta = " << p.visco_beta
     << " (on the P-wave speed)\n"
     << "  artificial stress eps = " << p.art_eps << ", n = " << art_n_
     << (p.art_n > 0 ? "" : " (W(0)/W(dp))") << "\n"
     << "  gradient correction = "
     << (p.gradient_correction ? "bonet-lok (the stress terms of the momentum equation)" : "none")
     << "\n"
     << "  hourglass control = " << p.hourglass
     << (p.hourglass > 0 ? " (nu = hourglass c_p h = " + std::to_string(p.hourglass * m.cp * h_) +
                                " m^2/s on the pair velocity that L does not explain)"
                          : std::string(" (off)"))
     << "\n"
     << "  wall stress = "
     << (p.wall_shear ? "equilibrium (Adami's isotropic term and the shear traction along no-slip walls)"
                       : "adami (the isotropic hydrostatic term)")
     << "\n"
     << "  rock stress = "
     << (p.rock_skin ? "skin (each rock particle: the body's velocity and its own elastic stress)"
                     : "adami (extrapolated stress, mirrored velocity; it does not bond rocks that move with "
                       "the soil, docs/validation.md \"The upper-bound check\": skin does)")
     << "\n"
     << "  stress diffusion zeta = " << p.stress_diffusion
     << (p.stress_diffusion > 0 ? " (lithostatic part removed, K0 = " + std::to_string(p.k0) + ")" : " (off)")
     << "\n"
     << "  initial stress = "
     << (p.k0_mode == K0Mode::None || gravity_zero_ ? std::string("zero")
                                    : "geostatic, K0 = " + std::to_string(p.k0) +
                                          (p.k0_mode == K0Mode::Jaky ? " (Jaky, 1 - sin phi)" : ""))
     << "; particles outside the cone at t = 0: " << outside_cone_at_start_ << "\n"
     << "  velocity damping xi = " << p.damping
     << (p.damping > 0 ? " until t = " + std::to_string(p.damping_until) + " s" : " (off)") << "\n"
     << "  strength reduction SRF = " << p.srf;
  if (p.srf < 1)
    os << " from t = 0";
  else if (p.srf > 1)
    os << " from t = " << p.srf_from << " s";
  if (p.srf != 1)
    os << ": c = " << p.c / p.srf << " Pa, phi = "
       << std::atan(std::tan(p.phi) / p.srf) * 180 / kPi << " deg, k_c = "
       << p.dp_reduced(p.srf).k_c << " Pa, alpha_phi = " << p.dp_reduced(p.srf).alpha_phi
       << (p.srf > 1 && p.srf_ramp > 0 ? ", reached over " + std::to_string(p.srf_ramp) + " s" : "");
  os << "\n"
     << "  walls: stress and velocity extrapolated from the soil (Adami et al. 2012 on sigma),\n"
     << "         the stress mirrored in free-slip walls (no shear traction);\n"
     << "         in the velocity gradient and the viscosity the wall moves with the extrapolated\n"
     << "         soil velocity mirrored in it: all of it (no-slip) or its normal part (free-slip)\n";
}

// The first material's figures under their plain names, every other's prefixed with its
// name and a dot ("crust.phi_deg").
template <int D>
typename Module<D>::Figures SoilModule<D>::config_figures() const {
  typename Module<D>::Figures f;
  for (std::size_t k = 0; k < mats_.size(); ++k) {
    const SoilParams& p = mats_[k].p;
    const auto& cone = mats_[k].model->cone();
    const std::string pre = k == 0 ? "" : p.name + ".";
    const typename Module<D>::Figures one{
        {"rho_kg_m3", p.rho},  {"E_Pa", p.E},
        {"nu", p.nu},          {"c_Pa", p.c},
        {"phi_deg", p.phi * 180 / kPi},  {"psi_deg", p.psi * 180 / kPi},
        {"alpha_phi", cone.alpha_phi},    {"k_c_Pa", cone.k_c},
        {"alpha_psi", cone.alpha_psi},    {"p_wave_speed_m_s", mats_[k].cp},
        {"visco_alpha", p.visco},        {"hourglass", p.hourglass}};
    for (const auto& [key, v] : one) f[pre + key] = v;
  }
  return f;
}

template void SoilModule<2>::setup_materials(Simulation<2>&);
template void SoilModule<2>::set_geostatic_stress(const Simulation<2>&);
template void SoilModule<2>::log_config(std::ostream&) const;
template void SoilModule<2>::log_material(std::ostream&, const Material&) const;
template Module<2>::Figures SoilModule<2>::config_figures() const;
template void SoilModule<3>::setup_materials(Simulation<3>&);
template void SoilModule<3>::set_geostatic_stress(const Simulation<3>&);
template void SoilModule<3>::log_config(std::ostream&) const;
template void SoilModule<3>::log_material(std::ostream&, const Material&) const;
template Module<3>::Figures SoilModule<3>::config_figures() const;

}  // namespace talus
