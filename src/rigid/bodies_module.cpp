#include "rigid/bodies_module.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/errors.hpp"
#include "core/registry.hpp"
#include "core/simulation.hpp"

namespace talus {

namespace {

using rigid::RigidBody;
using rigid::RigidLoads;

// r x f: the z component in 2D.
inline double cross(const Vec<2>& r, const Vec<2>& f) { return r.x() * f.y() - r.y() * f.x(); }
inline Vec<3> cross(const Vec<3>& r, const Vec<3>& f) { return r.cross(f); }

// Angular acceleration from the torque about the centre: 2D T / I; 3D Euler's equations in the
// world frame, alpha = I_w^-1 (T - Omega x I_w Omega), I_w = R I R^T.
inline double angular_acc(const RigidBody<2>& b, double torque) { return torque / b.inertia; }
inline Vec<3> angular_acc(const RigidBody<3>& b, const Vec<3>& torque) {
  const Eigen::Matrix3d R = rigid::rotation_matrix(b.orientation);
  const Eigen::Matrix3d Iw = R * b.inertia * R.transpose();
  return Iw.ldlt().solve(torque - b.omega.cross(Iw * b.omega));
}

// Angular quantities as flat values (2D: 1, 3D: 3) for the snapshot state.
inline void put(std::vector<double>& out, double a) { out.push_back(a); }
inline void put(std::vector<double>& out, const Vec<3>& a) { out.insert(out.end(), a.data(), a.data() + 3); }
template <int D>
void put3(std::vector<double>& out, const Vec<D>& v) {
  for (int a = 0; a < 3; ++a) out.push_back(a < D ? v[a] : 0.0);
}

}  // namespace

template <int D>
void BodiesModule<D>::setup(Simulation<D>& sim, bool) {
  gravity_ = sim.gravity;
  std::vector<int> rock_index(sim.materials.size(), -1);
  std::vector<RockParams> rocks;
  for (std::size_t m = 0; m < sim.materials.size(); ++m) {
    if (sim.materials[m].module != name()) continue;
    rocks.push_back(parse_rock(sim.materials[m].xml(), sim.constants));
    rock_index[m] = static_cast<int>(rocks.size() - 1);
    sim.noslip_of_mat[m] = rocks.back().noslip ? 1 : 0;
  }
  def_ = sim.bodies;
  const std::size_t nb = def_.size();
  body_.resize(nb);
  start_.resize(nb);
  load_.assign(nb, RigidLoads<D>{});
  x0_.resize(nb);
  rock_of_body_.clear();
  for (std::size_t b = 0; b < nb; ++b) {
    const RigidBodyDef& d = def_[b];
    if (d.material < 0 || rock_index[d.material] < 0)
      throw InputError("rigid/bodies: body '" + d.name + "' is not made of a <rock> material");
    rock_of_body_.push_back(rocks[rock_index[d.material]]);
    rigid::MassProperties<D> mp;
    mp.volume = d.volume;
    mp.mass = d.mass;
    mp.com = d.com.template head<D>();
    rigid::Angular<D> omega;
    if constexpr (D == 2) {
      mp.inertia = d.inertia(2, 2);
      omega = d.omega[2];
    } else {
      mp.inertia = d.inertia;
      omega = d.omega;
    }
    try {
      body_[b] = rigid::make_rigid_body<D>(mp, d.vel.template head<D>(), omega);
    } catch (const InputError& e) {
      throw InputError("body '" + d.name + "': " + e.what());
    }
    x0_[b] = body_[b].x;
  }
  // Body-frame offsets and normals of every body particle, from the positions at t = 0 (the
  // case's, also when resuming: restore_state then moves the particles).
  ParticleSet<D>& s = sim.solids;
  offset_ = &s.template add<Vec<D>>("body_offset", true);
  normal_b_ = &s.template add<Vec<D>>("body_normal", true);
  for (std::size_t j = 0; j < s.size(); ++j) {
    const int b = sim.solid_body[j];
    if (b < 0) continue;
    if (static_cast<std::size_t>(b) >= nb) throw RunError("rigid/bodies: solid particle with a bad body index");
    const rigid::Mat<D> Rt = rigid::rotation_matrix(body_[b].orientation).transpose();
    (*offset_)[j] = Rt * (s.pos()[j] - body_[b].x);
    (*normal_b_)[j] = Rt * sim.solid_normal[j];
  }
  sim.solid_force_needed = true;
  place_particles(sim);
  std::fill(sim.solid_acc.begin(), sim.solid_acc.end(), Vec<D>::Zero());  // at rest until loaded
}

template <int D>
RigidLoads<D> BodiesModule<D>::total_load(std::size_t b, const Vec<D>& gravity) const {
  RigidLoads<D> L = load_[b];
  L.force += body_[b].mass * gravity;
  return L;
}

template <int D>
void BodiesModule<D>::place_particles(Simulation<D>& sim) {
  const std::size_t nb = body_.size();
  std::vector<rigid::Mat<D>> R(nb);
  std::vector<Vec<D>> acc(nb);
  std::vector<rigid::Angular<D>> alpha(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    R[b] = rigid::rotation_matrix(body_[b].orientation);
    const RigidLoads<D> L = total_load(b, gravity_);
    acc[b] = L.force / body_[b].mass;
    alpha[b] = angular_acc(body_[b], L.torque);
  }
  ParticleSet<D>& s = sim.solids;
  const std::size_t ns = s.size();
  double moved2 = 0;
  for (std::size_t j = 0; j < ns; ++j) {
    const int b = sim.solid_body[j];
    if (b < 0) continue;
    const RigidBody<D>& B = body_[b];
    const Vec<D> r = R[b] * (*offset_)[j];
    const Vec<D> x = B.x + r;
    moved2 = std::max(moved2, (x - s.pos()[j]).squaredNorm());
    s.pos()[j] = x;
    s.vel()[j] = rigid::point_velocity(B, r);
    sim.solid_normal[j] = R[b] * (*normal_b_)[j];
    // a = A + alpha x r + Omega x (Omega x r).
    sim.solid_acc[j] = acc[b] + rigid::cross_omega(alpha[b], r) +
                       rigid::cross_omega(B.omega, rigid::cross_omega(B.omega, r));
  }
  sim.solids_moved(std::sqrt(moved2));
}

template <int D>
void BodiesModule<D>::rates(Simulation<D>& sim) {
  // Eq. 14: F = sum_r m_r f_r, T = sum_r (r_r - R_0) x m_r f_r over the body's particles, with
  // m_r f_r = -sum_s m_s f_sr the reactions the continuum modules stored (Eq. 13, action =
  // reaction). One serial pass in the solids' (canonical) order: reproducible sums.
  for (auto& L : load_) L = RigidLoads<D>{};
  const auto& s = sim.solids;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const int b = sim.solid_body[j];
    if (b < 0) continue;
    const Vec<D>& f = sim.solid_force[j];
    load_[b].force += f;
    load_[b].torque += cross(Vec<D>(s.pos()[j] - body_[b].x), f);
  }
}

template <int D>
void BodiesModule<D>::predict(Simulation<D>& sim, double dt) {
  for (std::size_t b = 0; b < body_.size(); ++b)
    rigid::rigid_predict(body_[b], start_[b], total_load(b, sim.gravity), dt);
  place_particles(sim);
}

template <int D>
void BodiesModule<D>::correct(Simulation<D>& sim, double dt) {
  for (std::size_t b = 0; b < body_.size(); ++b)
    rigid::rigid_correct(body_[b], start_[b], total_load(b, sim.gravity), dt);
  check_bodies(sim);
  place_particles(sim);
}

template <int D>
void BodiesModule<D>::check_bodies(const Simulation<D>& sim) const {
  for (std::size_t b = 0; b < body_.size(); ++b) {
    const RigidBody<D>& B = body_[b];
    bool finite = B.x.allFinite() && B.v.allFinite();
    if constexpr (D == 2)
      finite = finite && std::isfinite(B.orientation) && std::isfinite(B.omega);
    else
      finite = finite && B.orientation.coeffs().allFinite() && B.omega.allFinite();
    std::ostringstream os;
    os << "t=" << sim.time << " s, step " << sim.step << ": rigid body '" << def_[b].name << "' ";
    if (!finite) throw RunError(os.str() + "has a non-finite state (NaN/Inf): the run blew up");
    if ((B.x.array() < sim.lo.array()).any() || (B.x.array() > sim.hi.array()).any()) {
      os << "left the domain (centre at [" << B.x.transpose() << "] m)";
      throw RunError(os.str());
    }
  }
}

template <int D>
typename Module<D>::Fields BodiesModule<D>::state() const {
  std::vector<double> x, v, q, w, f, t, x0;
  for (std::size_t b = 0; b < body_.size(); ++b) {
    const RigidBody<D>& B = body_[b];
    put3<D>(x, B.x);
    put3<D>(v, B.v);
    put3<D>(f, load_[b].force);
    put3<D>(x0, x0_[b]);
    put(w, B.omega);
    put(t, load_[b].torque);
    if constexpr (D == 2)
      q.push_back(B.orientation);
    else
      q.insert(q.end(), {B.orientation.w(), B.orientation.x(), B.orientation.y(), B.orientation.z()});
  }
  constexpr int na = D == 2 ? 1 : 3;
  return {{"x", {3, x}},      {"v", {3, v}},      {"orientation", {D == 2 ? 1 : 4, q}},
          {"omega", {na, w}}, {"force", {3, f}},  {"torque", {na, t}},
          {"x0", {3, x0}}};
}

template <int D>
void BodiesModule<D>::restore_state(Simulation<D>& sim, const typename Module<D>::Fields& f) {
  const std::size_t nb = body_.size();
  constexpr int na = D == 2 ? 1 : 3;
  auto need = [&](const char* key, int nc) -> const std::vector<double>& {
    auto it = f.find(key);
    if (it == f.end() || it->second.first != nc || it->second.second.size() != nb * nc)
      throw InputError(std::string("snapshot: body state '") + key + "' missing or malformed");
    return it->second.second;
  };
  const auto &x = need("x", 3), &v = need("v", 3), &q = need("orientation", D == 2 ? 1 : 4);
  const auto &w = need("omega", na), &fo = need("force", 3), &to = need("torque", na);
  for (std::size_t b = 0; b < nb; ++b) {
    RigidBody<D>& B = body_[b];
    for (int a = 0; a < D; ++a) {
      B.x[a] = x[3 * b + a];
      B.v[a] = v[3 * b + a];
      load_[b].force[a] = fo[3 * b + a];
    }
    if constexpr (D == 2) {
      B.orientation = q[b];
      B.omega = w[b];
      load_[b].torque = to[b];
    } else {
      B.orientation = Eigen::Quaterniond(q[4 * b], q[4 * b + 1], q[4 * b + 2], q[4 * b + 3]);
      for (int a = 0; a < 3; ++a) {
        B.omega[a] = w[3 * b + a];
        load_[b].torque[a] = to[3 * b + a];
      }
    }
  }
  place_particles(sim);
}

template <int D>
std::string BodiesModule<D>::series_header() const {
  return D == 2 ? "time,body,name,x,y,angle,vx,vy,omega,fx,fy,torque,ux,uy"
                : "time,body,name,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,ux,uy,uz";
}

template <int D>
std::string BodiesModule<D>::series_rows(const Simulation<D>& sim) const {
  std::ostringstream o;
  o << std::setprecision(12);
  for (std::size_t b = 0; b < body_.size(); ++b) {
    const RigidBody<D>& B = body_[b];
    o << sim.time << "," << b << "," << def_[b].name;
    for (int a = 0; a < D; ++a) o << "," << B.x[a];
    if constexpr (D == 2)
      o << "," << B.orientation;
    else
      o << "," << B.orientation.w() << "," << B.orientation.x() << "," << B.orientation.y() << ","
        << B.orientation.z();
    for (int a = 0; a < D; ++a) o << "," << B.v[a];
    if constexpr (D == 2)
      o << "," << B.omega;
    else
      for (int a = 0; a < 3; ++a) o << "," << B.omega[a];
    for (int a = 0; a < D; ++a) o << "," << load_[b].force[a];
    if constexpr (D == 2)
      o << "," << load_[b].torque;
    else
      for (int a = 0; a < 3; ++a) o << "," << load_[b].torque[a];
    for (int a = 0; a < D; ++a) o << "," << B.x[a] - x0_[b][a];
    o << "\n";
  }
  return o.str();
}

template <int D>
void BodiesModule<D>::log_config(std::ostream& os) const {
  os << "rigid/bodies: " << body_.size() << " rigid bodies; loads = the continuum's reactions on\n"
     << "  their particles (action = reaction) + gravity; drift-kick-drift integration (second\n"
     << "  order, exact for constant loads); no contacts between bodies or with walls\n";
  for (std::size_t b = 0; b < body_.size(); ++b) {
    const RigidBodyDef& d = def_[b];
    const RockParams& r = rock_of_body_[b];
    os << "  body " << b << " '" << d.name << "' (rock '" << r.name << "', " << d.particles
       << " particles, surface " << (r.noslip ? "no-slip" : "free-slip") << "): mass = " << d.mass
       << (D == 2 ? " kg/m" : " kg") << ", centre = [" << body_[b].x.transpose() << "] m, ";
    if constexpr (D == 2)
      os << "I = " << body_[b].inertia << " kg m";
    else
      os << "principal I = [" << body_[b].inertia.diagonal().transpose() << "] kg m^2";
    os << "\n    contact material: E = " << r.E << " Pa, nu = " << r.nu
       << ", restitution = " << r.restitution << ", friction = " << r.friction
       << " (for the DEM contacts; unused by rigid/bodies)\n";
  }
}

template class BodiesModule<2>;
template class BodiesModule<3>;

void register_rigid(Registry& r) {
  MaterialType rock{"rock", "rigid/bodies", MaterialKind::Solid,
                    [](const XmlElem& e, const Constants& c) { return parse_rock(e, c).rho; }};
  rock.rigid_body = true;
  r.add(rock);
  r.add(ModuleType{"rigid/bodies", [] { return std::make_unique<BodiesModule<2>>(); },
                   [] { return std::make_unique<BodiesModule<3>>(); }});
}

}  // namespace talus
