#include "case/particle_generator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/errors.hpp"
#include "core/registry.hpp"

namespace talus {

namespace {

struct LatticePoint {
  std::uint16_t mat;
  Eigen::Vector3d vel;
  Eigen::Vector3d normal;  // solids: unit wall normal towards the continuum side
  std::int32_t body;       // rigid body index, -1 for none
  double surface;          // solids: Euclidean distance to the shape's surface (along normal)
};

constexpr std::int64_t kAxisBits = 21;
constexpr std::int64_t kAxisHalf = std::int64_t{1} << (kAxisBits - 1);

std::uint64_t pack(std::int64_t i, std::int64_t j, std::int64_t k) {
  return (static_cast<std::uint64_t>(k + kAxisHalf) << (2 * kAxisBits)) |
         (static_cast<std::uint64_t>(j + kAxisHalf) << kAxisBits) |
         static_cast<std::uint64_t>(i + kAxisHalf);
}

// Distance from p to the box, in the max norm (square corners for wall shells), 0 inside.
double box_distance_linf(const GeometryCmd& g, const Eigen::Vector3d& p, int D) {
  double d = 0;
  for (int a = 0; a < D; ++a) d = std::max({d, g.lo[a] - p[a], p[a] - g.hi[a]});
  return d;
}

bool box_inside(const GeometryCmd& g, const Eigen::Vector3d& p, int D, double eps) {
  for (int a = 0; a < D; ++a)
    if (p[a] < g.lo[a] - eps || p[a] > g.hi[a] + eps) return false;
  return true;
}

// Signed distance of p to the shape (negative inside); boxes use the max norm.
double signed_distance(const GeometryCmd& g, const Eigen::Vector3d& p, int D) {
  switch (g.shape) {
    case ShapeKind::Box: {
      if (box_inside(g, p, D, 0)) {
        double d = -std::numeric_limits<double>::infinity();
        for (int a = 0; a < D; ++a) d = std::max({d, g.lo[a] - p[a], p[a] - g.hi[a]});
        return d;
      }
      return box_distance_linf(g, p, D);
    }
    case ShapeKind::Circle:
      return (p.head(D) - g.center.head(D)).norm() - g.radius;
    case ShapeKind::Polygon:
      return polygon_signed_distance(g.polygon, p.head<2>());
  }
  return 0;
}

// Euclidean signed distance (boxes get rounded corners here): its gradient gives wall normals
// that turn smoothly round corners, where the max-norm distance would pick one face.
double euclid_distance(const GeometryCmd& g, const Eigen::Vector3d& p, int D) {
  if (g.shape != ShapeKind::Box) return signed_distance(g, p, D);
  double out2 = 0, in = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < D; ++a) {
    const double q = std::max(g.lo[a] - p[a], p[a] - g.hi[a]);
    if (q > 0) out2 += q * q;
    in = std::max(in, q);
  }
  return out2 > 0 ? std::sqrt(out2) : std::min(in, 0.0);
}

// Unit normal of a solid particle towards the continuum: a shell lines the inside of its shape
// (the continuum is inside), a solid fill is an obstacle (the continuum is outside). Central
// differences of the Euclidean distance; zero where the gradient vanishes (a shape's centre).
Eigen::Vector3d wall_normal(const GeometryCmd& g, const Eigen::Vector3d& p, int D, double dp) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const double e = 1e-4 * dp;
  for (int a = 0; a < D; ++a) {
    Eigen::Vector3d q1 = p, q0 = p;
    q1[a] += e;
    q0[a] -= e;
    n[a] = (euclid_distance(g, q1, D) - euclid_distance(g, q0, D)) / (2 * e);
  }
  const double len = n.norm();
  if (len < 1e-6) return Eigen::Vector3d::Zero();
  return (g.fill == FillMode::Shell ? -1.0 : 1.0) * n / len;
}

// A shell point beyond an open face of a box (outside the face's plane) is left empty.
bool beyond_open_face(const GeometryCmd& g, const Eigen::Vector3d& p, int D) {
  for (int a = 0; a < D; ++a) {
    if ((g.open_faces >> (2 * a)) & 1u && p[a] < g.lo[a]) return true;
    if ((g.open_faces >> (2 * a + 1)) & 1u && p[a] > g.hi[a]) return true;
  }
  return false;
}

void bounds(const GeometryCmd& g, int D, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo.setZero();
  hi.setZero();
  switch (g.shape) {
    case ShapeKind::Box:
      lo.head(D) = g.lo.head(D);
      hi.head(D) = g.hi.head(D);
      break;
    case ShapeKind::Circle:
      lo.head(D) = g.center.head(D).array() - g.radius;
      hi.head(D) = g.center.head(D).array() + g.radius;
      break;
    case ShapeKind::Polygon:
      lo.head<2>() = g.polygon[0];
      hi.head<2>() = g.polygon[0];
      for (const auto& q : g.polygon) {
        lo.head<2>() = lo.head<2>().cwiseMin(q);
        hi.head<2>() = hi.head<2>().cwiseMax(q);
      }
      break;
  }
  const double pad = g.fill == FillMode::Shell ? g.thickness : 0.0;
  lo.head(D).array() -= pad;
  hi.head(D).array() += pad;
}

// Numbers in messages as a user wrote them (0.1, not std::to_string's 0.100000).
std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// Checks that need the particles: a case with something to simulate, material probes that
// follow particles, and walls thick enough for the kernel (a warning: thin walls run, but the
// fluid next to them sees a truncated kernel).
void check_generated(const CaseDef& cd, GeneratedParticles& out) {
  const int D = cd.constants.dim;
  std::size_t continuum = 0;
  for (auto m : out.mat) continuum += cd.materials[m].kind == MaterialKind::Continuum;
  if (continuum == 0)
    throw InputError(cd.geometry_where + ": the geometry makes no continuum (fluid or soil) "
                     "particle: nothing to simulate");
  // Continuum modules share the solid particles' extrapolated values: one module per case.
  int first = -1;
  for (auto m : out.mat) {
    const MaterialDef& md = cd.materials[m];
    if (md.kind != MaterialKind::Continuum) continue;
    if (first < 0) first = m;
    if (md.module != cd.materials[first].module)
      throw InputError(md.xml().where() + ": case format v1 runs one continuum module per case: '" +
                       md.name + "' (" + md.module + ") and '" + cd.materials[first].name + "' (" +
                       cd.materials[first].module + ") both have particles");
  }
  for (const ProbeDef& p : cd.probes) {
    if (p.kind != ProbeKind::Material) continue;
    bool found = false;
    for (std::size_t i = 0; i < out.size() && !found; ++i)
      found = cd.materials[out.mat[i]].kind == MaterialKind::Continuum &&
              (out.pos[i] - p.pos).head(D).norm() <= p.radius;
    if (!found)
      throw InputError(p.where + ": no continuum particle within radius " + fmt(p.radius) +
                       " m of the probe position: it would follow nothing");
  }
  const double support = 2.0 * cd.constants.h();
  for (const GeometryCmd& g : cd.geometry)
    if (!g.carve && g.fill == FillMode::Shell &&
        cd.materials[g.material].kind == MaterialKind::Solid && g.thickness < support - 1e-9 * support)
      out.warnings.push_back(g.where + ": the wall shell (" + fmt(g.thickness) +
                             " m) is thinner than the kernel support 2h = " + fmt(support) +
                             " m; continuum particles next to it see a truncated kernel (use layers >= " +
                             std::to_string(static_cast<int>(std::ceil(support / cd.constants.dp - 1e-9))) + ")");
}

// One RigidBodyDef per fill of a rigid-body material: mass properties from the shape (exact),
// the body's particles share its mass, and the particle sums (dp cells) are kept beside the
// exact values; gencase warns when they disagree (a coarse lattice, or a body that later fills
// or carves cut into).
void make_bodies(const CaseDef& cd, GeneratedParticles& out) {
  const int D = cd.constants.dim;
  const double dp = cd.constants.dp;
  out.bodies.resize(cd.num_bodies);
  std::vector<std::vector<std::size_t>> members(cd.num_bodies);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out.body[i] >= 0) members[out.body[i]].push_back(i);
  for (const GeometryCmd& g : cd.geometry) {
    if (g.body < 0) continue;
    RigidBodyDef& b = out.bodies[g.body];
    b.name = g.body_name;
    b.material = g.material;
    const auto& idx = members[g.body];
    if (idx.empty())
      throw InputError(g.where + ": rigid body '" + g.body_name +
                       "' has no particles left: later geometry commands replaced or carved them all");
    switch (g.shape) {
      case ShapeKind::Box:
        b.shape = 0;
        b.shape_data = {g.lo[0], g.lo[1], g.lo[2], g.hi[0], g.hi[1], g.hi[2]};
        break;
      case ShapeKind::Circle:
        b.shape = 1;
        b.shape_data = {g.center[0], g.center[1], g.center[2], g.radius};
        break;
      case ShapeKind::Polygon:
        b.shape = 2;
        for (const auto& v : g.polygon) b.shape_data.insert(b.shape_data.end(), {v.x(), v.y()});
        break;
    }
    b.vel = g.vel;
    b.omega = g.omega;
    // The material's type owns the mass laws (rigid/body_mass.hpp for a <rock>).
    const MaterialDef& md = cd.materials[g.material];
    BodyMassInput in;
    in.dim = D;
    in.density = md.density;
    in.total_mass = g.body_mass;
    in.dp = dp;
    for (std::size_t i : idx) in.pos.push_back(out.pos[i]);
    const MaterialType* type = Registry::instance().material(md.tag);
    if (!type || !type->body_mass) throw RunError("gencase: material '" + md.name + "' makes no rigid bodies");
    try {
      type->body_mass(b, in);
    } catch (const InputError& err) {
      throw InputError(g.where + ": " + err.what());
    }
    const double mp = b.mass / static_cast<double>(idx.size());
    for (std::size_t i : idx) out.mass[i] = mp;
    const double vol_p = static_cast<double>(idx.size()) * std::pow(dp, D);
    const double dvol = std::abs(vol_p - b.volume) / b.volume;
    const double dcom = (b.particle_com - b.com).norm() / dp;
    const double dI = (b.particle_inertia - b.inertia).norm() / b.inertia.norm();
    if (dvol > 0.1 || dcom > 0.25 || dI > 0.1)
      out.warnings.push_back(g.where + ": rigid body '" + b.name + "': its " +
                             std::to_string(idx.size()) + " particles cover " + fmt(vol_p) +
                             (D == 2 ? " m^2" : " m^3") + " of the shape's " + fmt(b.volume) +
                             ", centre off by " + fmt(dcom) + " dp, inertia by " + fmt(100 * dI) +
                             " %; the body moves with the shape's exact values (refine dp, or "
                             "check for later fills that cut into it)");
  }
}

}  // namespace

double polygon_signed_distance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double dmin = std::numeric_limits<double>::infinity();
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = poly[j];
    const Eigen::Vector2d& b = poly[i];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    dmin = std::min(dmin, (p - (a + t * ab)).norm());
    // Even-odd crossing test for a ray towards +x.
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double xc = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (p.x() < xc) inside = !inside;
    }
  }
  return inside ? -dmin : dmin;
}

GeneratedParticles generate_particles(const CaseDef& cd) {
  const int D = cd.constants.dim;
  const double dp = cd.constants.dp;
  const double eps = 1e-9 * dp;
  std::unordered_map<std::uint64_t, LatticePoint> lattice;
  const GeometryCmd* emptied_by = nullptr;  // the carve that removed the last particle, if any

  for (const GeometryCmd& g : cd.geometry) {
    Eigen::Vector3d lo, hi;
    bounds(g, D, lo, hi);
    std::int64_t imin[3] = {0, 0, 0}, imax[3] = {0, 0, 0};
    double count = 1;
    for (int a = 0; a < D; ++a) {
      // Check the range in floating point: casting a value beyond int64 to it is undefined (on
      // x86 a huge box became an "empty fill").
      const double fmin = std::floor(lo[a] / dp - 0.5) - 1, fmax = std::ceil(hi[a] / dp - 0.5) + 1;
      if (!(fmin > -kAxisHalf && fmax < kAxisHalf))
        throw InputError(g.where + ": the shape reaches more than 1,048,576 dp (dp = " + fmt(dp) +
                         ") from the origin along an axis");
      imin[a] = static_cast<std::int64_t>(fmin);
      imax[a] = static_cast<std::int64_t>(fmax);
      count *= static_cast<double>(imax[a] - imin[a] + 1);
    }
    if (count > 4e9) throw InputError(g.where + ": the shape would need more than 4e9 lattice points");
    std::size_t touched = 0;
    for (std::int64_t k = imin[2]; k <= imax[2]; ++k)
      for (std::int64_t j = imin[1]; j <= imax[1]; ++j)
        for (std::int64_t i = imin[0]; i <= imax[0]; ++i) {
          Eigen::Vector3d p((i + 0.5) * dp, (j + 0.5) * dp, D == 3 ? (k + 0.5) * dp : 0.0);
          const double sd = signed_distance(g, p, D);
          bool hit;
          if (g.carve || g.fill == FillMode::Solid)
            hit = sd <= eps;
          else
            hit = sd > eps && sd <= g.thickness + eps && !beyond_open_face(g, p, D);
          if (!hit) continue;
          const std::uint64_t key = pack(i, j, k);
          if (g.carve) {
            auto it = lattice.find(key);
            if (it == lattice.end()) continue;
            if (!g.carve_only.empty() &&
                std::find(g.carve_only.begin(), g.carve_only.end(), it->second.mat) ==
                    g.carve_only.end())
              continue;
            lattice.erase(it);
          } else {
            if (cd.domain_given) {
              for (int a = 0; a < D; ++a)
                // Periodic x: x = max is x = min, so a point there would double one at min.
                if (p[a] < cd.domain_lo[a] || p[a] > cd.domain_hi[a] ||
                    (a == 0 && cd.periodic_x && p[a] >= cd.domain_hi[a] - eps))
                  throw InputError(g.where + ": the shape puts particles outside the <domain> (at " +
                                   fmt(p[0]) + ", " + fmt(p[1]) +
                                   (D == 3 ? ", " + fmt(p[2]) : std::string()) + ")");
            }
            const bool solid = cd.materials[g.material].kind == MaterialKind::Solid;
            lattice[key] = LatticePoint{static_cast<std::uint16_t>(g.material), g.vel,
                                        solid ? wall_normal(g, p, D, dp) : Eigen::Vector3d::Zero(),
                                        g.body, solid ? std::abs(euclid_distance(g, p, D)) : 0.0};
          }
          ++touched;
        }
    if (touched == 0 && !g.carve)
      throw InputError(g.where + ": the fill is empty: no lattice point of spacing dp = " +
                       fmt(dp) + " lies in the shape");
    if (g.carve && touched > 0 && lattice.empty()) emptied_by = &g;
  }

  std::vector<std::uint64_t> keys;
  keys.reserve(lattice.size());
  for (const auto& kv : lattice) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());  // z, then y, then x: a deterministic order

  GeneratedParticles out;
  const std::size_t n = keys.size();
  // Every fill makes particles, so an empty case was emptied by a carve, or has only carves.
  if (n == 0 && emptied_by)
    throw InputError(emptied_by->where + ": this carve removes every particle; the case has none");
  if (n == 0)
    throw InputError(cd.geometry.front().where +
                     ": no geometry command fills particles (there are only carves)");
  if (n > 0xFFFFFFF0u) throw InputError(cd.file + ": too many particles (over 4e9)");
  out.pos.reserve(n);
  const double vol = std::pow(dp, D);
  const std::uint64_t mask = (std::uint64_t{1} << kAxisBits) - 1;
  for (std::size_t q = 0; q < n; ++q) {
    const std::uint64_t key = keys[q];
    const auto i = static_cast<std::int64_t>(key & mask) - kAxisHalf;
    const auto j = static_cast<std::int64_t>((key >> kAxisBits) & mask) - kAxisHalf;
    const auto k = static_cast<std::int64_t>((key >> (2 * kAxisBits)) & mask) - kAxisHalf;
    const LatticePoint& lp = lattice.at(key);
    const MaterialDef& m = cd.materials[lp.mat];
    out.pos.emplace_back((i + 0.5) * dp, (j + 0.5) * dp, D == 3 ? (k + 0.5) * dp : 0.0);
    out.vel.push_back(lp.vel);
    out.normal.push_back(lp.normal);
    out.surface.push_back(lp.surface);
    out.mat.push_back(lp.mat);
    out.rho.push_back(m.density);
    out.mass.push_back(m.density * vol);
    out.id.push_back(static_cast<std::uint32_t>(q));
    out.body.push_back(lp.body);
  }
  if (cd.num_bodies > 0) make_bodies(cd, out);

  check_generated(cd, out);
  if (cd.domain_given) {
    out.domain_lo = cd.domain_lo;
    out.domain_hi = cd.domain_hi;
  } else {
    // Default domain: the particles' bounding box with a margin of one kernel support.
    const double margin = 2.0 * cd.constants.h();
    out.domain_lo = out.pos[0];
    out.domain_hi = out.pos[0];
    for (const auto& p : out.pos) {
      out.domain_lo = out.domain_lo.cwiseMin(p);
      out.domain_hi = out.domain_hi.cwiseMax(p);
    }
    for (int a = 0; a < D; ++a) {
      out.domain_lo[a] -= margin;
      out.domain_hi[a] += margin;
    }
  }
  return out;
}

}  // namespace talus
