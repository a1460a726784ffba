#include "rigid/bodies_module.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/errors.hpp"
#include "core/registry.hpp"
#include "core/simulation.hpp"
#include "rigid/body_mass.hpp"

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
  q0_.resize(nb);
  motion_.assign(nb, nullptr);
  kin_.assign(nb, rigid::Kinematics<D>{});
  for (std::size_t b = 0; b < nb; ++b) q0_[b] = body_[b].orientation;
  for (const BodyMotion& m : sim.motions) {
    std::size_t b = 0;
    while (b < nb && def_[b].name != m.body) ++b;
    if (b == nb) throw InputError(m.where + ": no rigid body '" + m.body + "' in the case");
    motion_[b] = &m;
  }
  drive(sim.time);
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
    // Lever arms by the minimum image: a body may straddle a periodic seam.
    (*offset_)[j] = Rt * sim.periodic.delta(s.pos()[j], body_[b].x);
    (*normal_b_)[j] = Rt * sim.solid_normal[j];
  }
  sim.solid_force_needed = true;
  contact_.assign(nb, RigidLoads<D>{});
  contact_mean_.assign(nb, RigidLoads<D>{});
  setup_contacts(sim);
  place_particles(sim);
  std::fill(sim.solid_acc.begin(), sim.solid_acc.end(), Vec<D>::Zero());  // at rest until loaded
}

// The DEM view of the bodies (exact shapes in the body frame, contact materials) and of the
// walls (the exact surface points of their first particle layer: x + surface n).
template <int D>
void BodiesModule<D>::setup_contacts(const Simulation<D>& sim) {
  using Dem = rigid::DemContacts<D>;
  std::vector<typename Dem::Body> db(body_.size());
  dem_on_ = false;
  for (std::size_t b = 0; b < body_.size(); ++b) {
    const RigidBodyDef& d = def_[b];
    const RockParams& r = rock_of_body_[b];
    typename Dem::Body& x = db[b];
    const rigid::Mat<D> Rt = rigid::rotation_matrix(body_[b].orientation).transpose();
    const auto& v = d.shape_data;
    if (d.shape == 0) {
      x.shape.kind = rigid::BodyShape::Kind::Box;
      for (int a = 0; a < 3; ++a) x.shape.half[a] = 0.5 * (v[3 + a] - v[a]);
    } else if (d.shape == 1) {
      x.shape.kind = rigid::BodyShape::Kind::Ball;
      x.shape.radius = v[3];
    } else {
      x.shape.kind = rigid::BodyShape::Kind::Polygon;
      if constexpr (D == 2)
        for (std::size_t k = 0; k + 1 < v.size(); k += 2)
          x.shape.polygon.push_back(Rt * (Vec<2>(v[k], v[k + 1]) - body_[b].x));
    }
    x.mass = d.mass;
    x.E = r.E;
    x.nu = r.nu;
    x.restitution = r.restitution;
    x.friction = r.friction;
    x.active = r.contact;
    dem_on_ = dem_on_ || r.contact;
  }
  std::vector<typename Dem::WallPoint> walls;
  const auto& s = sim.solids;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (sim.solid_body[j] >= 0 || sim.solid_normal[j].norm() < 0.5) continue;
    if (sim.solid_surface[j] > sim.dp * (1 + 1e-9)) continue;  // the first layer only
    walls.push_back({Vec<D>(s.pos()[j] + sim.solid_surface[j] * sim.solid_normal[j]), sim.solid_normal[j],
                     static_cast<int>(s.mat()[j])});
  }
  if (dem_on_) dem_.setup(std::move(db), std::move(walls), sim.dp);
}

template <int D>
RigidLoads<D> BodiesModule<D>::total_load(std::size_t b) const {
  RigidLoads<D> L = load_[b];
  L.force += body_[b].mass * gravity_ + contact_[b].force;
  L.torque += contact_[b].torque;
  return L;
}

template <int D>
template <class Pick>
void BodiesModule<D>::drive(double t, Pick&& pick) {
  for (std::size_t b = 0; b < body_.size(); ++b) {
    if (!motion_[b] || !pick(b)) continue;
    kin_[b] = rigid::prescribed_state<D>(*motion_[b], x0_[b], q0_[b], t);
    if (!kin_[b].driven) continue;  // released: the body keeps the state the motion left
    RigidBody<D>& B = body_[b];
    B.x = kin_[b].x;
    B.v = kin_[b].v;
    B.orientation = kin_[b].orientation;
    B.omega = kin_[b].omega;
  }
}

template <int D>
RigidLoads<D> BodiesModule<D>::drive_load(std::size_t b) const {
  RigidLoads<D> L;
  if (!motion_[b] || !kin_[b].driven) return L;
  const RigidBody<D>& B = body_[b];
  const Vec<D> other = load_[b].force + B.mass * gravity_ + contact_mean_[b].force;
  L.force = B.mass * kin_[b].a - other;
  if constexpr (D == 2) {
    L.torque = B.inertia * kin_[b].alpha - (load_[b].torque + contact_mean_[b].torque);
  } else {
    const Eigen::Matrix3d R = rigid::rotation_matrix(B.orientation);
    const Eigen::Matrix3d Iw = R * B.inertia * R.transpose();
    L.torque = Iw * kin_[b].alpha + B.omega.cross(Iw * B.omega) -
               (load_[b].torque + contact_mean_[b].torque);
  }
  return L;
}

template <int D>
void BodiesModule<D>::integrate_with_contacts(double t0, double T, bool keep) {
  const double hmax = dem_.max_substep();
  const long n = std::max(1L, static_cast<long>(std::ceil(T / hmax - 1e-9)));
  const double h = T / static_cast<double>(n);
  const std::size_t nb = body_.size();
  std::vector<RigidBody<D>> sub(nb);
  std::vector<RigidLoads<D>> mid(nb), mean(nb);
  auto involved = [&](std::size_t b) { return dem_.involved(b); };
  for (long k = 0; k < n; ++k) {
    for (std::size_t b = 0; b < nb; ++b)
      if (dem_.involved(b)) rigid::rigid_predict(body_[b], sub[b], total_load(b), h);
    drive(t0 + (static_cast<double>(k) + 0.5) * h, involved);
    for (auto& L : mid) L = RigidLoads<D>{};
    dem_.evaluate(body_, h, mid);
    contact_ = mid;
    if (keep)
      for (const auto& c : dem_.contacts) max_depth_ = std::max(max_depth_, c.overlap / c.length);
    for (std::size_t b = 0; b < nb; ++b) {
      if (!dem_.involved(b)) continue;
      rigid::rigid_correct(body_[b], sub[b], total_load(b), h);
      mean[b].force += (h / T) * mid[b].force;
      mean[b].torque += (h / T) * mid[b].torque;
    }
    drive(t0 + static_cast<double>(k + 1) * h, involved);
  }
  if (keep) {
    contact_mean_ = mean;
    ++steps_with_contacts_;
    substeps_ += n;
    max_substeps_ = std::max(max_substeps_, n);
    sub_dt_min_ = sub_dt_min_ > 0 ? std::min(sub_dt_min_, h) : h;
  }
}

template <int D>
void BodiesModule<D>::place_particles(Simulation<D>& sim) {
  const std::size_t nb = body_.size();
  std::vector<rigid::Mat<D>> R(nb);
  std::vector<Vec<D>> acc(nb);
  std::vector<rigid::Angular<D>> alpha(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    R[b] = rigid::rotation_matrix(body_[b].orientation);
    if (motion_[b] && kin_[b].driven) {
      acc[b] = kin_[b].a;
      alpha[b] = kin_[b].alpha;
      continue;
    }
    const RigidLoads<D> L = total_load(b);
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
    Vec<D> x = B.x + r;
    sim.periodic.wrap(x);  // a body across a periodic seam has particles on both sides
    moved2 = std::max(moved2, sim.periodic.delta(x, s.pos()[j]).squaredNorm());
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
    load_[b].torque += cross(Vec<D>(sim.periodic.delta(s.pos()[j], body_[b].x)), f);
  }
}

template <int D>
void BodiesModule<D>::predict(Simulation<D>& sim, double dt) {
  substep_ = dem_on_ && dem_.find_candidates(body_, dt);
  if (!substep_) {
    dem_.contacts.clear();
    for (auto& L : contact_) L = RigidLoads<D>{};
    for (auto& L : contact_mean_) L = RigidLoads<D>{};
    for (std::size_t b = 0; b < body_.size(); ++b)
      rigid::rigid_predict(body_[b], start_[b], total_load(b), dt);
  } else {
    // The half-step state by sub-steps over dt/2 for the bodies that may touch something, by
    // one plain step for the others; the contact histories and loads of the step start are
    // kept for the corrector, which starts again from there.
    start_ = body_;
    for (std::size_t b = 0; b < body_.size(); ++b)
      if (!dem_.involved(b)) {
        contact_[b] = RigidLoads<D>{};  // touches nothing this step
        rigid::rigid_predict(body_[b], start_[b], total_load(b), dt);
      }
    const auto histories = dem_.contacts;
    const auto loads = contact_;
    integrate_with_contacts(sim.time, 0.5 * dt, false);
    dem_.contacts = histories;
    contact_ = loads;
  }
  drive(sim.time + 0.5 * dt);
  place_particles(sim);
}

template <int D>
void BodiesModule<D>::correct(Simulation<D>& sim, double dt) {
  if (!substep_) {
    for (std::size_t b = 0; b < body_.size(); ++b)
      rigid::rigid_correct(body_[b], start_[b], total_load(b), dt);
  } else {
    for (std::size_t b = 0; b < body_.size(); ++b) {
      if (dem_.involved(b))
        body_[b] = start_[b];
      else
        rigid::rigid_correct(body_[b], start_[b], total_load(b), dt);
    }
    integrate_with_contacts(sim.time, dt, true);
  }
  drive(sim.time + dt);
  // Periodic x: a free body's centre re-enters on the other side; the reference of its
  // displacement in bodies.csv moves with it. A prescribed centre stays where its motion puts
  // it (its particles wrap).
  for (std::size_t b = 0; b < body_.size(); ++b)
    if (!(motion_[b] && kin_[b].driven)) x0_[b][0] += sim.periodic.wrap(body_[b].x);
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
    bool outside = false;  // along a periodic x the centre wraps instead
    for (int a = sim.periodic.on ? 1 : 0; a < D; ++a) outside = outside || B.x[a] < sim.lo[a] || B.x[a] > sim.hi[a];
    if (finite && !outside) continue;  // the message is built only for a failure (every step, every body)
    std::ostringstream os;
    os << "t=" << sim.time << " s, step " << sim.step << ": rigid body '" << def_[b].name << "' ";
    if (!finite) throw RunError(os.str() + "has a non-finite state (NaN/Inf): the run blew up");
    os << "left the domain (centre at [" << B.x.transpose() << "] m)";
    throw RunError(os.str());
  }
}

template <int D>
typename Module<D>::Fields BodiesModule<D>::state() const {
  std::vector<double> x, v, q, w, f, t, x0, cf, ct, pair, ref, xi;
  for (std::size_t b = 0; b < body_.size(); ++b) {
    const RigidBody<D>& B = body_[b];
    put3<D>(x, B.x);
    put3<D>(v, B.v);
    put3<D>(f, load_[b].force);
    put3<D>(x0, x0_[b]);
    put3<D>(cf, contact_[b].force);
    put(w, B.omega);
    put(t, load_[b].torque);
    put(ct, contact_[b].torque);
    if constexpr (D == 2)
      q.push_back(B.orientation);
    else
      q.insert(q.end(), {B.orientation.w(), B.orientation.x(), B.orientation.y(), B.orientation.z()});
  }
  // The contacts with their tangential springs: what a resumed run needs to go on exactly.
  for (const auto& c : dem_.contacts) {
    pair.insert(pair.end(), {static_cast<double>(c.a), static_cast<double>(c.b)});
    put3<D>(ref, c.ref_normal);
    put3<D>(xi, c.xi);
  }
  constexpr int na = D == 2 ? 1 : 3;
  return {{"x", {3, x}},          {"v", {3, v}},          {"orientation", {D == 2 ? 1 : 4, q}},
          {"omega", {na, w}},     {"force", {3, f}},      {"torque", {na, t}},
          {"x0", {3, x0}},        {"contact_force", {3, cf}}, {"contact_torque", {na, ct}},
          {"contact_pair", {2, pair}}, {"contact_ref_normal", {3, ref}}, {"contact_xi", {3, xi}}};
}

template <int D>
void BodiesModule<D>::restore_state(Simulation<D>& sim, const typename Module<D>::Fields& f) {
  const std::size_t nb = body_.size();
  constexpr int na = D == 2 ? 1 : 3;
  auto need = [&](const char* key, int nc) -> const std::vector<double>& {
    return snapshot_field(f, "body state", key, nc, nb);
  };
  const auto &x = need("x", 3), &v = need("v", 3), &q = need("orientation", D == 2 ? 1 : 4);
  const auto &w = need("omega", na), &fo = need("force", 3), &to = need("torque", na);
  const auto &cf = need("contact_force", 3), &ct = need("contact_torque", na);
  for (std::size_t b = 0; b < nb; ++b) {
    RigidBody<D>& B = body_[b];
    for (int a = 0; a < D; ++a) {
      B.x[a] = x[3 * b + a];
      B.v[a] = v[3 * b + a];
      load_[b].force[a] = fo[3 * b + a];
    }
    for (int a = 0; a < D; ++a) contact_[b].force[a] = cf[3 * b + a];
    if constexpr (D == 2) {
      B.orientation = q[b];
      B.omega = w[b];
      load_[b].torque = to[b];
      contact_[b].torque = ct[b];
    } else {
      B.orientation = Eigen::Quaterniond(q[4 * b], q[4 * b + 1], q[4 * b + 2], q[4 * b + 3]);
      for (int a = 0; a < 3; ++a) {
        B.omega[a] = w[3 * b + a];
        load_[b].torque[a] = to[3 * b + a];
        contact_[b].torque[a] = ct[3 * b + a];
      }
    }
  }
  auto rows = [&](const char* key, int nc) -> const std::vector<double>& {
    return snapshot_field(f, "contact state", key, nc, kAnyRows);
  };
  const auto &pair = rows("contact_pair", 2), &ref = rows("contact_ref_normal", 3), &xi = rows("contact_xi", 3);
  const std::size_t nc = pair.size() / 2;
  if (ref.size() != 3 * nc || xi.size() != 3 * nc) throw InputError("snapshot: contact state malformed");
  dem_.contacts.clear();
  for (std::size_t k = 0; k < nc; ++k) {
    typename rigid::DemContacts<D>::Contact c;
    c.a = static_cast<int>(pair[2 * k]);
    c.b = static_cast<int>(pair[2 * k + 1]);
    if (c.a < 0 || c.a >= static_cast<int>(nb) || c.b >= static_cast<int>(nb))
      throw InputError("snapshot: contact between unknown bodies");
    for (int a = 0; a < D; ++a) {
      c.ref_normal[a] = ref[3 * k + a];
      c.xi[a] = xi[3 * k + a];
    }
    dem_.contacts.push_back(c);
  }
  // The driven bodies' state, and their acceleration for the first evaluation, at the
  // snapshot's time (setup drove them to t = 0).
  drive(sim.time);
  place_particles(sim);
}

template <int D>
std::vector<std::string> BodiesModule<D>::series_names() const {
  if (dem_on_) return {"bodies", "contacts"};
  return {"bodies"};
}

template <int D>
std::string BodiesModule<D>::series_header(std::size_t k) const {
  if (k == 1)
    return D == 2 ? "time,body,name,other,fn,ftx,fty,nx,ny,x,y,overlap,length,sliding"
                  : "time,body,name,other,fn,ftx,fty,ftz,nx,ny,nz,x,y,z,overlap,area,sliding";
  return D == 2 ? "time,body,name,x,y,angle,vx,vy,omega,fx,fy,torque,ux,uy,cfx,cfy,ctorque,"
                  "dfx,dfy,dtorque"
                : "time,body,name,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,ux,uy,uz,"
                  "cfx,cfy,cfz,ctx,cty,ctz,dfx,dfy,dfz,dtx,dty,dtz";
}

template <int D>
std::string BodiesModule<D>::series_rows(std::size_t k, const Simulation<D>& sim) const {
  std::ostringstream o;
  o << std::setprecision(12);
  if (k == 1) {
    // One row per contact of the latest sub-step: the force on `body` from `other` (a body's
    // name or wall:<material>), its normal and point, the overlap area (2D: m^2 per m) and the
    // contact length (2D) or area (3D).
    for (const auto& c : dem_.contacts) {
      o << sim.time << "," << c.a << "," << def_[c.a].name << ","
        << (c.b >= 0 ? def_[c.b].name : "wall:" + sim.materials[-1 - c.b].name) << "," << c.f_n;
      for (int a = 0; a < D; ++a) o << "," << c.f_t[a];
      for (int a = 0; a < D; ++a) o << "," << c.normal[a];
      for (int a = 0; a < D; ++a) o << "," << c.point[a];
      o << "," << c.overlap << "," << c.length << "," << (c.sliding ? 1 : 0) << "\n";
    }
    return o.str();
  }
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
    for (int a = 0; a < D; ++a) o << "," << contact_mean_[b].force[a];
    if constexpr (D == 2)
      o << "," << contact_mean_[b].torque;
    else
      for (int a = 0; a < 3; ++a) o << "," << contact_mean_[b].torque[a];
    const RigidLoads<D> drv = drive_load(b);
    for (int a = 0; a < D; ++a) o << "," << drv.force[a];
    if constexpr (D == 2)
      o << "," << drv.torque;
    else
      for (int a = 0; a < 3; ++a) o << "," << drv.torque[a];
    o << "\n";
  }
  return o.str();
}

template <int D>
void BodiesModule<D>::log_config(std::ostream& os) const {
  os << "rigid/bodies: " << body_.size() << " rigid bodies; loads = the continuum's reactions on\n"
     << "  their particles (action = reaction) + gravity + DEM contacts; drift-kick-drift\n"
     << "  integration (second order, exact for constant loads)\n";
  if (dem_on_)
    os << "  DEM contacts: exact body shapes against each other and against the walls' surface\n"
       << "  points; linear spring-dashpot K = E* L / l with the damping from the restitution\n"
       << "  coefficient (exact relation), Cundall-Strack tangential spring k_t = 2/7 K with\n"
       << "  Coulomb limit; sub-steps of 1/30 of the shortest contact time when a contact may occur\n";
  else
    os << "  no DEM contacts (every rock has contact=\"none\")\n";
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
    if (const BodyMotion* m = motion_[b]) {
      os << "\n    prescribed motion (" << m->where << "): held until t = " << m->start << " s, "
         << m->segments.size() << " segment(s) to t = " << m->end() << " s, then "
         << (m->release ? "released to its loads" : "held at rest");
    }
    os << "\n    contact material: E = " << r.E << " Pa, nu = " << r.nu
       << ", restitution = " << r.restitution << ", friction = " << r.friction
       << (r.contact ? "" : " (contacts off for this rock)") << "\n";
  }
}

template <int D>
void BodiesModule<D>::log_summary(std::ostream& os) const {
  if (!dem_on_) return;
  os << "DEM contacts: " << steps_with_contacts_ << " steps with a possible contact, " << substeps_
     << " sub-steps (at most " << max_substeps_ << " in a step, shortest " << sub_dt_min_ << " s)\n"
     << "DEM contacts: deepest mean overlap " << max_depth_ << " m\n";
}

template <int D>
typename Module<D>::Figures BodiesModule<D>::config_figures() const {
  return {{"bodies", static_cast<double>(body_.size())}, {"dem_contacts", dem_on_ ? 1.0 : 0.0}};
}

template <int D>
typename Module<D>::Figures BodiesModule<D>::summary_figures() const {
  if (!dem_on_) return {};
  return {{"dem_steps_with_contacts", static_cast<double>(steps_with_contacts_)},
          {"dem_substeps", static_cast<double>(substeps_)},
          {"dem_max_substeps", static_cast<double>(max_substeps_)},
          {"dem_sub_dt_min_s", sub_dt_min_},
          {"dem_deepest_mean_overlap_m", max_depth_}};
}

template class BodiesModule<2>;
template class BodiesModule<3>;

void register_rigid(Registry& r) {
  // Every fill of a <rock> is one rigid body; gencase asks this type for its mass properties.
  r.add(MaterialType{"rock", "rigid/bodies", MaterialKind::Solid,
                     [](const XmlElem& e, const Constants& c) { return parse_rock(e, c).rho; },
                     false, rigid::body_mass_properties, {}, {}});
  // Its rates() sums the reactions of the soil and fluid on the rocks' particles, so it runs
  // after them.
  r.add(ModuleType{"rigid/bodies", [] { return std::make_unique<BodiesModule<2>>(); },
                   [] { return std::make_unique<BodiesModule<3>>(); }, ModuleStage::Bodies});
}

}  // namespace talus
