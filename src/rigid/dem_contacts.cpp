#include "rigid/dem_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "rigid/contact_law.hpp"

namespace talus::rigid {

namespace {

inline double cross2(const Vec<2>& r, const Vec<2>& f) { return r.x() * f.y() - r.y() * f.x(); }
inline double torque_of(const Vec<2>& r, const Vec<2>& f) { return cross2(r, f); }
inline Vec<3> torque_of(const Vec<3>& r, const Vec<3>& f) { return r.cross(f); }

// Samples along the segment a-b: the midpoints of ceil(L / dp) equal pieces.
void sample_segment(const Vec<2>& a, const Vec<2>& b, double dp, std::vector<Vec<2>>& pts,
                    std::vector<double>& patch) {
  const double L = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(L / dp - 1e-9)));
  for (int k = 0; k < n; ++k) {
    pts.push_back(a + (b - a) * ((k + 0.5) / n));
    patch.push_back(L / n);
  }
}

}  // namespace

template <int D>
void sample_boundary(const BodyShape& s, double dp, std::vector<Vec<D>>& pts, std::vector<double>& patch) {
  pts.clear();
  patch.clear();
  if constexpr (D == 2) {
    std::vector<Vec<2>> poly = s.polygon;
    if (s.kind == BodyShape::Kind::Box) {
      const double hx = s.half.x(), hy = s.half.y();
      poly = {Vec<2>(-hx, -hy), Vec<2>(hx, -hy), Vec<2>(hx, hy), Vec<2>(-hx, hy)};
    }
    if (s.kind == BodyShape::Kind::Ball) {
      const int n = std::max(8, static_cast<int>(std::ceil(2 * M_PI * s.radius / dp - 1e-9)));
      for (int k = 0; k < n; ++k) {
        const double t = 2 * M_PI * (k + 0.5) / n;
        pts.emplace_back(s.radius * std::cos(t), s.radius * std::sin(t));
        patch.push_back(2 * M_PI * s.radius / n);
      }
      return;
    }
    for (std::size_t i = 0; i < poly.size(); ++i) sample_segment(poly[i], poly[(i + 1) % poly.size()], dp, pts, patch);
  } else {
    if (s.kind == BodyShape::Kind::Ball) {
      // Fibonacci points: nearly equal areas 4 pi R^2 / n.
      const double area = 4 * M_PI * s.radius * s.radius;
      const int n = std::max(20, static_cast<int>(std::ceil(area / (dp * dp))));
      const double golden = M_PI * (3 - std::sqrt(5.0));
      for (int k = 0; k < n; ++k) {
        const double z = 1 - (2 * k + 1.0) / n, r = std::sqrt(1 - z * z), t = golden * k;
        pts.emplace_back(s.radius * r * std::cos(t), s.radius * r * std::sin(t), s.radius * z);
        patch.push_back(area / n);
      }
      return;
    }
    // Box faces: a grid of cell centres on each face.
    const Eigen::Vector3d h = s.half;
    for (int ax = 0; ax < 3; ++ax) {
      const int u = (ax + 1) % 3, v = (ax + 2) % 3;
      const int nu = std::max(1, static_cast<int>(std::ceil(2 * h[u] / dp - 1e-9)));
      const int nv = std::max(1, static_cast<int>(std::ceil(2 * h[v] / dp - 1e-9)));
      const double a = 4 * h[u] * h[v] / (nu * nv);
      for (int side : {-1, 1})
        for (int i = 0; i < nu; ++i)
          for (int j = 0; j < nv; ++j) {
            Vec<3> p;
            p[ax] = side * h[ax];
            p[u] = -h[u] + 2 * h[u] * (i + 0.5) / nu;
            p[v] = -h[v] + 2 * h[v] * (j + 0.5) / nv;
            pts.push_back(p);
            patch.push_back(a);
          }
    }
  }
}

template <int D>
void DemContacts<D>::setup(std::vector<Body> bodies, std::vector<WallPoint> walls, double dp) {
  bodies_ = std::move(bodies);
  dp_ = dp;
  // Split each wall patch along its tangent plane.
  walls_.clear();
  const int k = D == 2 ? kSub : kSub3;
  const double step = dp / k, patch = std::pow(step, D - 1);
  for (const WallPoint& w : walls) {
    Vec<D> t1, t2 = Vec<D>::Zero();
    if constexpr (D == 2) {
      t1 = Vec<2>(-w.n.y(), w.n.x());
    } else {
      const Vec<3> a = std::abs(w.n.x()) < 0.9 ? Vec<3>::UnitX() : Vec<3>::UnitY();
      t1 = w.n.cross(a).normalized();
      t2 = w.n.cross(t1);
    }
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < (D == 2 ? 1 : k); ++j) {
        WallPoint s = w;
        s.p += ((i + 0.5) * step - 0.5 * dp) * t1;
        if constexpr (D == 3) s.p += ((j + 0.5) * step - 0.5 * dp) * t2;
        s.patch = patch;
        walls_.push_back(s);
      }
  }
  double rmax = 0;
  for (auto& b : bodies_) {
    sample_boundary<D>(b.shape, step, b.samples, b.patch);
    b.radius = b.shape.bounding_radius();
    b.size = b.shape.equivalent_diameter(D);
    double total = 0;
    for (double w : b.patch) total += w;
    b.half_perimeter = total / 2;
    rmax = std::max(rmax, b.radius);
  }
  cell_ = std::max(rmax + dp, 4 * dp);
  cells_.clear();
  if (walls_.empty()) return;
  Vec<D> hi = walls_[0].p;
  lo_ = walls_[0].p;
  for (const auto& w : walls_) {
    lo_ = lo_.cwiseMin(w.p);
    hi = hi.cwiseMax(w.p);
  }
  std::size_t total = 1;
  for (int a = 0; a < D; ++a) {
    ncell_[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo_[a]) / cell_)) + 1);
    total *= ncell_[a];
  }
  cells_.assign(total, {});
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    std::size_t c = 0;
    for (int a = D - 1; a >= 0; --a)
      c = c * ncell_[a] + std::min(ncell_[a] - 1, static_cast<int>((walls_[k].p[a] - lo_[a]) / cell_));
    cells_[c].push_back(static_cast<int>(k));
  }
}

template <int D>
bool DemContacts<D>::find_candidates(const std::vector<RigidBody<D>>& B, double dt) {
  const std::size_t nb = bodies_.size();
  wall_candidates_.assign(nb, {});
  pair_candidates_.clear();
  max_substep_ = std::numeric_limits<double>::infinity();
  std::vector<double> reach(nb);
  for (std::size_t a = 0; a < nb; ++a) {
    const double w = [&] {
      if constexpr (D == 2) return std::abs(B[a].omega);
      else return B[a].omega.norm();
    }();
    // Room for the step's motion (twice the current speed's worth) and a twentieth of a spacing
    // (a whole spacing made every rock of a close grid a candidate, and every step sub-stepped).
    reach[a] = bodies_[a].radius + 2 * dt * (B[a].v.norm() + w * bodies_[a].radius) + 0.05 * dp_;
  }
  auto consider = [&](double K, double m, double e) {
    max_substep_ = std::min(max_substep_, contact_time(K, m, damping_ratio(e)) / 30);
  };
  for (std::size_t a = 0; a < nb; ++a) {
    const Body& A = bodies_[a];
    if (!A.active || cells_.empty()) continue;
    std::array<int, D> c0, c1;
    for (int k = 0; k < D; ++k) {
      c0[k] = std::clamp(static_cast<int>(std::floor((B[a].x[k] - reach[a] - lo_[k]) / cell_)), 0, ncell_[k] - 1);
      c1[k] = std::clamp(static_cast<int>(std::floor((B[a].x[k] + reach[a] - lo_[k]) / cell_)), 0, ncell_[k] - 1);
    }
    auto scan = [&](std::size_t c) {
      for (int k : cells_[c])
        if ((walls_[k].p - B[a].x).norm() < reach[a]) wall_candidates_[a].push_back(k);
    };
    if constexpr (D == 2) {
      for (int y = c0[1]; y <= c1[1]; ++y)
        for (int x = c0[0]; x <= c1[0]; ++x) scan(static_cast<std::size_t>(y) * ncell_[0] + x);
    } else {
      for (int z = c0[2]; z <= c1[2]; ++z)
        for (int y = c0[1]; y <= c1[1]; ++y)
          for (int x = c0[0]; x <= c1[0]; ++x)
            scan((static_cast<std::size_t>(z) * ncell_[1] + y) * ncell_[0] + x);
    }
    if (!wall_candidates_[a].empty())
      consider(A.E / (1 - A.nu * A.nu) * A.half_perimeter / A.size, A.mass, A.restitution);
  }
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = a + 1; b < nb; ++b) {
      const Body &A = bodies_[a], &Bb = bodies_[b];
      if (!A.active || !Bb.active) continue;
      if ((B[a].x - B[b].x).norm() >= reach[a] + reach[b]) continue;
      pair_candidates_.emplace_back(static_cast<int>(a), static_cast<int>(b));
      const double Es = 1 / ((1 - A.nu * A.nu) / A.E + (1 - Bb.nu * Bb.nu) / Bb.E);
      consider(Es * std::min(A.half_perimeter, Bb.half_perimeter) / std::min(A.size, Bb.size),
               A.mass * Bb.mass / (A.mass + Bb.mass), 0.5 * (A.restitution + Bb.restitution));
    }
  involved_.assign(nb, 0);
  for (const auto& [a, b] : pair_candidates_) involved_[a] = involved_[b] = 1;
  for (std::size_t a = 0; a < nb; ++a)
    if (!wall_candidates_[a].empty()) involved_[a] = 1;
  for (const auto& c : contacts) {
    involved_[c.a] = 1;
    if (c.b >= 0) involved_[c.b] = 1;
  }
  bool any = false;
  for (char f : involved_) any = any || f;
  return any;
}

template <int D>
typename DemContacts<D>::Pending& DemContacts<D>::pending_for(int a, int b, const Vec<D>& n) {
  // The points come body by body (walls) and pair by pair, so the contact a point belongs to
  // is among the last ones made: search backwards while they are this body's (this pair's).
  for (auto it = pending_.rbegin(); it != pending_.rend() && it->c.a == a && (b < 0 || it->c.b == b); ++it)
    if (it->c.b == b && (b >= 0 || it->c.ref_normal.dot(n) > std::sqrt(0.5))) return *it;
  Pending p;
  p.c.a = a;
  p.c.b = b;
  p.c.ref_normal = n;
  pending_.push_back(p);
  return pending_.back();
}

template <int D>
void DemContacts<D>::evaluate(const std::vector<RigidBody<D>>& B, double h, std::vector<RigidLoads<D>>& loads) {
  pending_.clear();
  std::vector<Mat<D>> R(B.size());
  std::vector<double> r2(B.size());
  for (std::size_t a = 0; a < B.size(); ++a) {
    R[a] = rotation_matrix(B[a].orientation);
    r2[a] = bodies_[a].radius * bodies_[a].radius;
  }
  for (std::size_t a = 0; a < wall_candidates_.size(); ++a) {
    const Mat<D> Rt = R[a].transpose();
    for (int k : wall_candidates_[a]) {
      const WallPoint& w = walls_[k];
      const Vec<D> rel = w.p - B[a].x;
      if (rel.squaredNorm() >= r2[a]) continue;  // outside the bounding circle: no contact
      const double d = shape_distance<D>(bodies_[a].shape, Vec<D>(Rt * rel));
      if (d >= 0) continue;
      Pending& p = pending_for(static_cast<int>(a), -1 - w.material, w.n);
      const double wd = -d * w.patch;
      p.sw += wd;
      p.swd += w.patch;
      p.swn += wd * w.n;
      p.swp += wd * w.p;
    }
  }
  for (const auto& ab : pair_candidates_) {
    const int a = ab.first, b = ab.second;  // not a structured binding: lambdas capture these (C++17)
    // Samples of one body inside the other, half weight each way; n is the force direction on a.
    auto probe = [&](int from, int into, double sign) {
      const Body& F = bodies_[from];
      for (std::size_t k = 0; k < F.samples.size(); ++k) {
        const Vec<D> p = B[from].x + R[from] * F.samples[k];
        const Vec<D> q = R[into].transpose() * (p - B[into].x);
        if (q.squaredNorm() >= r2[into]) continue;  // outside the bounding circle: no contact
        const double d = shape_distance<D>(bodies_[into].shape, q);
        if (d >= 0) continue;
        const Vec<D> n = sign * (R[into] * shape_normal<D>(bodies_[into].shape, q));
        Pending& pe = pending_for(a, b, n);
        const double w = 0.5 * F.patch[k], wd = -d * w;
        pe.sw += wd;
        pe.swd += w;
        pe.swn += wd * n;
        pe.swp += wd * p;
      }
    };
    // Bounding circles apart: no sample of one can be inside the other.
    if ((B[a].x - B[b].x).squaredNorm() >= (bodies_[a].radius + bodies_[b].radius) * (bodies_[a].radius + bodies_[b].radius))
      continue;
    probe(a, b, 1.0);
    probe(b, a, -1.0);
  }
  // The contacts of the previous evaluation by (a, b), to carry their tangential springs.
  std::unordered_multimap<long long, std::size_t> previous;
  auto key = [](int a, int b) { return (static_cast<long long>(a) << 32) ^ static_cast<long long>(static_cast<unsigned>(b)); };
  for (std::size_t k = 0; k < contacts.size(); ++k) previous.emplace(key(contacts[k].a, contacts[k].b), k);
  std::vector<Contact> next;
  for (Pending& p : pending_) {
    if (!(p.sw > 0)) continue;
    bool known = false;
    const auto range = previous.equal_range(key(p.c.a, p.c.b));
    for (auto it = range.first; it != range.second; ++it) {
      const Contact& old = contacts[it->second];
      if (p.c.b >= 0 || old.ref_normal.dot(p.c.ref_normal) > std::sqrt(0.5)) {
        p.c.xi = old.xi;
        known = true;
        break;
      }
    }
    finish_contact(p, known, B, h, loads);
    next.push_back(p.c);
  }
  contacts.swap(next);
}

template <int D>
void DemContacts<D>::finish_contact(Pending& p, bool known, const std::vector<RigidBody<D>>& B, double h,
                                    std::vector<RigidLoads<D>>& loads) {
  Contact& c = p.c;
  const Body& A = bodies_[c.a];
  const bool wall = c.b < 0;
  const Body* O = wall ? nullptr : &bodies_[c.b];
  // Contact parameters: a rigid wall, or the two bodies' combined moduli and means.
  const double Es = wall ? A.E / (1 - A.nu * A.nu)
                         : 1 / ((1 - A.nu * A.nu) / A.E + (1 - O->nu * O->nu) / O->E);
  const double ell = wall ? A.size : std::min(A.size, O->size);
  const double m = wall ? A.mass : A.mass * O->mass / (A.mass + O->mass);
  const double e = wall ? A.restitution : 0.5 * (A.restitution + O->restitution);
  const double mu = wall ? A.friction : 0.5 * (A.friction + O->friction);
  Vec<D> n = p.swn;
  const double nl = n.norm();
  n = nl > 0 ? Vec<D>(n / nl) : c.ref_normal;
  const Vec<D> xc = p.swp / p.sw;
  const double K = Es * p.swd / ell, zeta = damping_ratio(e);
  const double cn = 2 * zeta * std::sqrt(m * K);
  Vec<D> vrel = point_velocity(B[c.a], Vec<D>(xc - B[c.a].x));
  if (!wall) vrel -= point_velocity(B[c.b], Vec<D>(xc - B[c.b].x));
  const double vn = vrel.dot(n);
  const Vec<D> vt = vrel - vn * n;
  // The dashpot force jumps to c v_n when a contact begins and ends; a sub-step that holds the
  // onset or the separation must carry the dashpot impulse only for the time in contact, not
  // for the whole sub-step, or e is off by about zeta omega_0 h / (1 + e) (1.4 % at e = 0.5
  // with h = t_c / 30). The time from the onset (new contacts) or to the separation is
  // delta / |v_n|; this sub-step's share of it, from the evaluation at its middle, is
  // (delta / |v_n| + h / 2) / h, up to 2 for a contact found late (its onset fell in the
  // previous sub-step, whose dashpot impulse this one makes up) and up to 1 otherwise.
  const double delta = p.sw / p.swd;
  const double share = std::abs(vn) > 0 ? (delta / std::abs(vn) + 0.5 * h) / h : 1.0;
  const double damp = std::clamp(share, 0.0, known ? 1.0 : 2.0);
  const double fn = normal_force(K, damp * cn, delta, vn);  // K (A / L) = E* A / l
  const double kt = 2.0 / 7.0 * K, ct = 2 * zeta * std::sqrt(m * kt);
  Vec<D> ft;
  const TangentialResult tr = tangential_force<D>(c.xi, n, vt, h, kt, ct, mu, fn, ft);
  const Vec<D> F = fn * n + ft;
  loads[c.a].force += F;
  loads[c.a].torque += torque_of(Vec<D>(xc - B[c.a].x), F);
  if (!wall) {
    loads[c.b].force -= F;
    loads[c.b].torque -= torque_of(Vec<D>(xc - B[c.b].x), F);
  }
  c.point = xc;
  c.normal = n;
  c.f_n = fn;
  c.f_t = ft;
  c.overlap = p.sw;
  c.length = p.swd;
  c.sliding = tr.sliding;
  if (wall) c.ref_normal = n;
}

template class DemContacts<2>;
template class DemContacts<3>;
template void sample_boundary<2>(const BodyShape&, double, std::vector<Vec<2>>&, std::vector<double>&);
template void sample_boundary<3>(const BodyShape&, double, std::vector<Vec<3>>&, std::vector<double>&);

}  // namespace talus::rigid
