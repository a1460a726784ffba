#include "run/probes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/interpolation.hpp"
#include "core/kernel.hpp"

namespace talus {

namespace {
const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }
void put(std::ostringstream& o, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, ",%.9g", v);
  o << buf;
}
}  // namespace

template <int D>
ProbeSet<D>::ProbeSet(const std::vector<ProbeDef>& defs, Simulation<D>& sim) : defs_(defs) {
  tracked_.resize(defs_.size());
  for (const ProbeDef& d : defs_)
    if (d.kind == ProbeKind::Force) sim.solid_force_needed = true;
  for (std::size_t k = 0; k < defs_.size(); ++k) {
    const ProbeDef& d = defs_[k];
    if (d.kind != ProbeKind::Material) continue;
    const Vec<D> c = d.pos.head<D>();
    Tracked& t = tracked_[k];
    Vec<D> sum = Vec<D>::Zero();
    for (auto& m : sim.modules) {
      const ParticleSet<D>* g = m->group();
      if (!g) continue;
      for (std::size_t i = 0; i < g->size(); ++i)
        if ((g->pos()[i] - c).norm() <= d.radius) {
          t.ids.push_back(g->id()[i]);
          sum += g->pos()[i];
        }
    }
    if (t.ids.empty())
      throw InputError(d.where + ": no continuum particle within radius " +
                       std::to_string(d.radius) + " m of the probe position");
    t.x0 = sum / static_cast<double>(t.ids.size());
  }
}

template <int D>
std::string ProbeSet<D>::header() const {
  std::ostringstream o;
  o << "time";
  for (const ProbeDef& d : defs_) {
    const std::string& n = d.name;
    if (d.kind == ProbeKind::Point) {
      for (const auto& v : d.vars) {
        if (v == "vel")
          for (int a = 0; a < D; ++a) o << "," << n << ".v" << axis_name(a);
        else
          o << "," << n << "." << v;
      }
    } else if (d.kind == ProbeKind::Material) {
      for (int a = 0; a < D; ++a) o << "," << n << "." << axis_name(a);
      for (int a = 0; a < D; ++a) o << "," << n << ".u" << axis_name(a);
      o << "," << n << ".R";
      for (int a = 0; a < D; ++a) o << "," << n << ".v" << axis_name(a);
    } else if (d.kind == ProbeKind::Energy) {
      o << "," << n << ".ke," << n << ".vmax," << n << ".umax";
    } else if (d.kind == ProbeKind::Force) {
      for (int a = 0; a < D; ++a) o << "," << n << ".f" << axis_name(a);
    } else {
      o << "," << n;
    }
  }
  return o.str();
}

template <int D>
std::string ProbeSet<D>::sample(Simulation<D>& sim) {
  std::ostringstream o;
  char tb[40];
  std::snprintf(tb, sizeof tb, "%.9g", sim.time);
  o << tb;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto& m : sim.modules) m->update_derived(sim);
  for (std::size_t k = 0; k < defs_.size(); ++k) {
    const ProbeDef& d = defs_[k];
    if (d.kind == ProbeKind::Point) {
      // Brute force over each group: exact whatever the particles did since the last sort,
      // and cheap next to a force evaluation for the few probes a case has.
      PointSample<D> best;
      for (auto& m : sim.modules) {
        ParticleSet<D>* g = m->group();
        if (!g || g->size() == 0) continue;
        const auto* press = g->template find<double>("p");
        const Vec<D> x = d.pos.head<D>();
        const PointSample<D> s =
            sim.constants.kernel == KernelKind::CubicSpline
                ? shepard_sample<D>(*g, all_particles<D>(*g), CubicSpline<D>(sim.h), x, press, 0.5, sim.periodic)
                : shepard_sample<D>(*g, all_particles<D>(*g), WendlandC2<D>(sim.h), x, press, 0.5, sim.periodic);
        if (s.kernel_sum > best.kernel_sum) best = s;
      }
      for (const auto& v : d.vars) {
        if (v == "vel")
          for (int a = 0; a < D; ++a) put(o, best.vel[a]);
        else if (v == "rho")
          put(o, best.rho);
        else
          put(o, best.p);
      }
    } else if (d.kind == ProbeKind::Material) {
      const Tracked& t = tracked_[k];
      std::unordered_map<std::uint32_t, int> want;
      for (auto id : t.ids) want[id] = 1;
      Vec<D> xs = Vec<D>::Zero(), vs = Vec<D>::Zero();
      std::size_t found = 0;
      for (auto& m : sim.modules) {
        const ParticleSet<D>* g = m->group();
        if (!g) continue;
        for (std::size_t i = 0; i < g->size(); ++i)
          if (want.count(g->id()[i])) {
            xs += g->pos()[i];
            vs += g->vel()[i];
            ++found;
          }
      }
      if (found == 0) {
        for (int c = 0; c < 3 * D + 1; ++c) put(o, nan);
      } else {
        xs /= static_cast<double>(found);
        vs /= static_cast<double>(found);
        const Vec<D> u = xs - t.x0;
        for (int a = 0; a < D; ++a) put(o, xs[a]);
        for (int a = 0; a < D; ++a) put(o, u[a]);
        put(o, u.norm());
        for (int a = 0; a < D; ++a) put(o, vs[a]);
      }
    } else if (d.kind == ProbeKind::Force) {
      // The continuum's load on the wall, from the step's last force evaluation (t - dt/2);
      // none before the first step.
      Vec<D> f = Vec<D>::Zero();
      const auto& mat = sim.solids.mat();
      for (std::size_t j = 0; j < sim.solids.size(); ++j)
        if (static_cast<int>(mat[j]) == d.material) f += sim.solid_force[j];
      for (int a = 0; a < D; ++a) put(o, sim.step == 0 ? nan : f[a]);
    } else if (d.kind == ProbeKind::Energy) {
      // Kinetic energy sum m v^2 / 2 (J; J per metre of depth in 2D), the largest speed and
      // the largest displacement since t = 0 (groups that keep one, "disp": soil).
      double ke = 0, vmax = 0, umax = 0;
      bool has_disp = false;
      for (auto& m : sim.modules) {
        ParticleSet<D>* g = m->group();
        if (!g) continue;
        const auto* disp = g->template find<Vec<D>>("disp");
        has_disp = has_disp || disp != nullptr;
        for (std::size_t i = 0; i < g->size(); ++i) {
          if (d.material >= 0 && g->mat()[i] != d.material) continue;
          const double v2 = g->vel()[i].squaredNorm();
          ke += 0.5 * g->mass()[i] * v2;
          vmax = std::max(vmax, v2);
          if (disp) umax = std::max(umax, (*disp)[i].squaredNorm());
        }
      }
      put(o, ke);
      put(o, std::sqrt(vmax));
      put(o, has_disp ? std::sqrt(umax) : nan);
    } else {
      double best = nan;
      for (auto& m : sim.modules) {
        const ParticleSet<D>* g = m->group();
        if (!g) continue;
        for (std::size_t i = 0; i < g->size(); ++i) {
          if (d.material >= 0 && g->mat()[i] != d.material) continue;
          const double v = d.sign * g->pos()[i][d.axis];
          if (std::isnan(best) || v > best) best = v;
        }
      }
      put(o, std::isnan(best) ? nan : d.sign * best);
    }
  }
  return o.str();
}

template class ProbeSet<2>;
template class ProbeSet<3>;

}  // namespace talus
