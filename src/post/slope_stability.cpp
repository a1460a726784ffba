#include "post/slope_stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/errors.hpp"

namespace talus {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Whitman & Bailey (1967): where m_alpha = cos(alpha) + sin(alpha) tan(phi)/F falls below about
// 0.2, on the slices of the toe side whose base rises against the motion (alpha < 0, where the
// friction term lowers m_alpha), Bishop's normal force grows without bound and the factor of
// safety means nothing. Such circles are rejected, not clamped: a clamped m_alpha would give a
// number for a surface the method cannot analyse. (On the head side, alpha > 0, m_alpha >=
// cos(alpha) and a small value only means a steep arc: c b / cos(alpha) is its length times c.)
constexpr double kMinMAlpha = 0.2;
constexpr double kFosTol = 1e-6;  // |F_{k+1} - F_k| at convergence
constexpr int kMaxIter = 200;

// Distance from (xc, yc) to the rigid base under the soil: the segment [x0, x1] at y_base. A
// circle of larger radius has base points inside it: its arc passes below the base under soil.
double base_distance(const SlopeProfile& p, double xc, double yc) {
  const double xp = std::clamp(xc, p.x0(), p.x1());
  return std::hypot(xc - xp, yc - p.y_base);
}

double point_segment_distance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

// Where circle s cuts the ground: x1 < x2. The circle must cut the surface polyline at exactly
// two points, both on its lower half, must not meet the vertical ends of the soil at x[0] and
// x.back(), and must not pass below the base under the soil.
SlipStatus slip_interval(const SlopeProfile& p, const SlipCircle& s, double& x1, double& x2) {
  const double R = s.r, scale = std::max(p.height(), 1e-300);
  if (!(R > 0) || p.x.size() < 2) return SlipStatus::NoSlipMass;
  // Base points under the soil inside the circle: its arc passes below the base there.
  if (base_distance(p, s.xc, s.yc) < R - 1e-9 * scale) return SlipStatus::BelowBase;
  const std::size_t n = p.x.size();
  // The vertical ends of the soil, from the base to the surface.
  for (std::size_t k : {std::size_t(0), n - 1}) {
    const double dx = p.x[k] - s.xc;
    if (std::abs(dx) > R) continue;
    const double q = std::sqrt(R * R - dx * dx);
    for (double y : {s.yc - q, s.yc + q})
      if (y >= p.y_base && y < p.y[k]) return SlipStatus::NoSlipMass;
  }
  std::vector<double> lower;
  const double xa = s.xc - R, xb = s.xc + R;
  std::size_t k = std::upper_bound(p.x.begin(), p.x.end(), xa) - p.x.begin();
  k = k > 0 ? k - 1 : 0;
  for (; k + 1 < n && p.x[k] <= xb; ++k) {
    const double dx = p.x[k + 1] - p.x[k], dy = p.y[k + 1] - p.y[k];
    const double fx = p.x[k] - s.xc, fy = p.y[k] - s.yc;
    const double a = dx * dx + dy * dy, b = 2 * (fx * dx + fy * dy), c = fx * fx + fy * fy - R * R;
    const double disc = b * b - 4 * a * c;
    if (disc <= 0) continue;  // a tangent point is no crossing
    const double sq = std::sqrt(disc);
    for (double t : {(-b - sq) / (2 * a), (-b + sq) / (2 * a)}) {
      // Half-open segments, so that a crossing at a vertex counts once.
      if (t < 0 || t > 1 || (t == 1 && k + 2 < n)) continue;
      if (p.y[k] + t * dy >= s.yc) return SlipStatus::NoSlipMass;  // the upper half
      lower.push_back(p.x[k] + t * dx);
    }
  }
  if (lower.size() != 2) return SlipStatus::NoSlipMass;
  x1 = std::min(lower[0], lower[1]);
  x2 = std::max(lower[0], lower[1]);
  const double xm = 0.5 * (x1 + x2);
  if (!(x2 > x1) || p.ground(xm) <= s.yc - std::sqrt(std::max(R * R - (xm - s.xc) * (xm - s.xc), 0.0)))
    return SlipStatus::NoSlipMass;
  return SlipStatus::Ok;
}

}  // namespace

const char* slip_status_name(SlipStatus s) {
  switch (s) {
    case SlipStatus::Ok: return "ok";
    case SlipStatus::NoSlipMass: return "no slip mass";
    case SlipStatus::BelowBase: return "below the base";
    case SlipStatus::SmallMAlpha: return "m_alpha <= 0.2";
    case SlipStatus::NoDriving: return "no driving moment";
    case SlipStatus::NoConvergence: return "no convergence";
  }
  return "?";
}

double SlopeProfile::ground(double xq) const {
  if (x.empty()) return y_base;
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const std::size_t k = std::upper_bound(x.begin(), x.end(), xq) - x.begin();
  const double t = (xq - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

double SlopeProfile::height() const {
  double top = y_base;
  for (double v : y) top = std::max(top, v);
  return top - y_base;
}

SlopeProfile profile_from_particles(const std::vector<Eigen::Vector2d>& pos, double dp,
                                    double* base_spread) {
  if (pos.empty()) throw InputError("no soil particles to take a ground surface from");
  // Lattice columns: centres at (i + 1/2) dp.
  std::map<long, std::pair<double, double>> col;  // i -> (min y, max y)
  for (const auto& q : pos) {
    const long i = static_cast<long>(std::floor(q.x() / dp));
    auto it = col.find(i);
    if (it == col.end())
      col.emplace(i, std::make_pair(q.y(), q.y()));
    else
      it->second = {std::min(it->second.first, q.y()), std::max(it->second.second, q.y())};
  }
  SlopeProfile p;
  double base_lo = kInf, base_hi = -kInf;
  long prev = col.begin()->first - 1;
  for (const auto& [i, mm] : col) {
    if (i != prev + 1)
      throw InputError("the soil has no particles between x = " + std::to_string((prev + 1) * dp) +
                       " and " + std::to_string(i * dp) +
                       " m: talus fos needs one soil body with one ground surface");
    prev = i;
    base_lo = std::min(base_lo, mm.first - 0.5 * dp);
    base_hi = std::max(base_hi, mm.first - 0.5 * dp);
  }
  p.y_base = base_lo;
  if (base_spread) *base_spread = base_hi - base_lo;
  const double thin = dp * (1 + 1e-9);
  auto end_height = [&](double top) { return top - p.y_base <= thin ? p.y_base : top; };
  p.x.push_back(col.begin()->first * dp);
  p.y.push_back(end_height(col.begin()->second.second + 0.5 * dp));
  for (const auto& [i, mm] : col) {
    p.x.push_back((i + 0.5) * dp);
    p.y.push_back(mm.second + 0.5 * dp);
  }
  p.x.push_back((col.rbegin()->first + 1) * dp);
  p.y.push_back(end_height(col.rbegin()->second.second + 0.5 * dp));
  return p;
}

SlipStatus bishop_check(const SlopeProfile& p, const SlipCircle& s) {
  double x1, x2;
  return slip_interval(p, s, x1, x2);
}

const std::vector<SoilColumns::Run>& SoilColumns::column_at(double x) const {
  const long k = static_cast<long>(std::floor(x / dp)) - first;
  return columns[static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(columns.size()) - 1))];
}

double SoilColumns::weight_between(double x, double yb, double ys) const {
  double w = 0, top = kInf;
  for (const Run& run : column_at(x)) {
    const double hi = std::min(top, ys), lo = std::max(run.y_bottom, yb);
    if (hi > lo) w += materials[run.mat].gamma * (hi - lo);
    top = run.y_bottom;
    if (top <= yb) break;
  }
  return w;
}

const SoilStrength& SoilColumns::at(double x, double y) const {
  const auto& col = column_at(x);
  for (const Run& run : col)
    if (y >= run.y_bottom) return materials[run.mat];
  return materials[col.back().mat];
}

SoilColumns columns_from_particles(const std::vector<Eigen::Vector2d>& pos, const std::vector<int>& mat,
                                   std::vector<SoilStrength> materials, double dp) {
  if (pos.empty()) throw InputError("no soil particles to take the layers from");
  std::map<long, std::vector<std::pair<double, int>>> col;  // column -> (y, material)
  for (std::size_t i = 0; i < pos.size(); ++i)
    col[static_cast<long>(std::floor(pos[i].x() / dp))].emplace_back(pos[i].y(), mat[i]);
  SoilColumns sc;
  sc.dp = dp;
  sc.materials = std::move(materials);
  sc.first = col.begin()->first;
  sc.columns.resize(static_cast<std::size_t>(col.rbegin()->first - sc.first + 1));
  for (auto& [k, pts] : col) {
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    auto& runs = sc.columns[static_cast<std::size_t>(k - sc.first)];
    for (std::size_t q = 0; q + 1 < pts.size(); ++q)
      if (pts[q].second != pts[q + 1].second) runs.push_back({0.5 * (pts[q].first + pts[q + 1].first), pts[q].second});
    runs.push_back({-kInf, pts.back().second});
  }
  // A column without particles (a gap; profile_from_particles refuses it) takes its neighbour's.
  for (std::size_t k = 1; k < sc.columns.size(); ++k)
    if (sc.columns[k].empty()) sc.columns[k] = sc.columns[k - 1];
  return sc;
}

namespace {

// Bishop's simplified method on the slices of circle s, whose weight W and base strength c,
// tan(phi) `slice(xm, yb, ys, b, W, c, t)` gives (xm: the slice's mid-point, yb and ys its base
// on the arc and the ground there, b its width).
template <class Slice>
BishopResult bishop_slices(const SlopeProfile& p, const SlipCircle& s, int nslices, const Slice& slice) {
  BishopResult r;
  double x1 = 0, x2 = 0;
  r.status = slip_interval(p, s, x1, x2);
  if (r.status != SlipStatus::Ok) return r;
  const int n = std::max(nslices, 1);
  const double R = s.r, b = (x2 - x1) / n;
  // Slices: weight from the mid-point height, base inclination from the mid-point of the arc.
  std::vector<double> W(n), u(n), ca(n);  // u = (xc - x)/R, the sine of alpha for dir = +1
  std::vector<double> cs(n), ts(n);       // the base's c and tan(phi)
  double moment = 0;
  bool frictionless = true;
  for (int i = 0; i < n; ++i) {
    const double xm = x1 + (i + 0.5) * b, dx = xm - s.xc;
    const double q = std::sqrt(std::max(R * R - dx * dx, 0.0));
    slice(xm, s.yc - q, p.ground(xm), b, W[i], cs[i], ts[i]);
    frictionless = frictionless && ts[i] == 0;
    u[i] = -dx / R;
    ca[i] = q / R;
    moment += W[i] * u[i];
    r.weight += W[i];
  }
  // The mass turns about the centre the way its weight does: it moves towards +x when its
  // weight acts on the -x side of the centre. alpha is positive where the base rises against
  // the motion (the driving part of the arc).
  r.dir = moment >= 0 ? 1 : -1;
  const double driving = std::abs(moment);  // sum W sin(alpha)
  if (!(driving > 1e-12 * std::max(r.weight, 1e-300))) {
    r.status = SlipStatus::NoDriving;
    return r;
  }
  // Start from the ordinary method of slices (Fellenius 1936):
  // F0 = sum[c b / cos(alpha) + W cos(alpha) tan(phi)] / sum W sin(alpha).
  double F = 0;
  for (int i = 0; i < n; ++i) F += cs[i] * b / std::max(ca[i], 1e-12) + W[i] * ca[i] * ts[i];
  F /= driving;
  // Bishop (1955), simplified: F = sum[(c b + W tan(phi)) / m_alpha] / sum W sin(alpha),
  // m_alpha = cos(alpha) + sin(alpha) tan(phi) / F. During the iteration m_alpha of the toe-side
  // slices (alpha < 0) is kept at or above 0.2, so that early iterates cannot flip its sign; a
  // circle whose converged F needs m_alpha <= 0.2 there is rejected below, so this limit never
  // acts on a result. Head-side slices have m_alpha > 0 for every F > 0.
  auto sin_alpha = [&](int i) { return r.dir * u[i]; };
  auto malpha = [&](int i, double f) { return ca[i] + sin_alpha(i) * ts[i] / f; };
  bool converged = frictionless;  // phi = 0: m_alpha = cos(alpha), F is the start value
  for (r.iterations = 0; !converged && r.iterations < kMaxIter; ++r.iterations) {
    if (!(F > 0)) break;
    double num = 0;
    for (int i = 0; i < n; ++i) {
      const double m = malpha(i, F);
      num += (cs[i] * b + W[i] * ts[i]) / (sin_alpha(i) < 0 ? std::max(m, kMinMAlpha) : std::max(m, 1e-12));
    }
    const double Fn = num / driving;
    const double dF = Fn - F;
    F = Fn;
    if (std::abs(dF) < kFosTol) converged = true;
  }
  r.fos = F;
  if (!converged || !std::isfinite(F)) {
    r.status = SlipStatus::NoConvergence;
    return r;
  }
  r.min_malpha = 1;  // m_alpha at alpha = 0
  for (int i = 0; i < n; ++i)
    if (sin_alpha(i) < 0) r.min_malpha = std::min(r.min_malpha, F > 0 ? malpha(i, F) : ca[i]);
  if (r.min_malpha <= kMinMAlpha) r.status = SlipStatus::SmallMAlpha;
  auto arc_y = [&](double x) {
    return s.yc - std::sqrt(std::max(R * R - (x - s.xc) * (x - s.xc), 0.0));
  };
  r.x1 = x1;
  r.x2 = x2;
  r.y1 = arc_y(x1);
  r.y2 = arc_y(x2);
  return r;
}

// The critical circle for `fos(circle)`, a bishop_fos of one soil description.
template <class Fos>
FosSearchResult search_circles(const SlopeProfile& p, const FosSearchOptions& opt, const Fos& fos) {
  FosSearchResult res;
  const double H = p.height();
  if (!(H > 0) || p.x.size() < 2) return res;
  const std::size_t n = p.x.size();

  // The circles of a centre stay above the base up to the radius that reaches it (the
  // distance to the base under the soil): deeper ones are rejected, as Bishop & Morgenstern
  // (1960) and Griffiths & Lane (1999) take a rigid base at toe level ("D = 1"): the slip
  // surface cannot enter the base. (The other practice, truncating the circle along the base,
  // gives a composite surface on which the normal forces no longer pass through the centre,
  // which Bishop's moment equation assumes.) The search therefore evaluates a radius beyond
  // that limit as the deepest admissible circle of its centre, tangent to the base (or through
  // the toe where the soil ends on the base): the objective stays continuous and the pattern
  // search can follow the limit, where the critical circle of a rigid-base slope usually lies.
  auto admissible_circle = [&](double xc, double yc, double r) {
    const double rmax = base_distance(p, xc, yc) - 1e-9 * H;
    return SlipCircle{xc, yc, std::min(r, rmax)};
  };
  auto eval = [&](const SlipCircle& s, BishopResult* out) {
    ++res.tried;
    if (!(s.r > 0)) return kInf;
    const BishopResult b = fos(s);
    if (b.status != SlipStatus::Ok) return kInf;
    ++res.admissible;
    if (out) *out = b;
    return b.fos;
  };

  // Grid of centres over the sloping part of the ground (where the surface is steeper than
  // about 1 deg), widened by the slope height on each side, from the base up to four slope
  // heights above it; centres below the ground are skipped.
  double xs0 = kInf, xs1 = -kInf;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double dx = p.x[k + 1] - p.x[k], dy = p.y[k + 1] - p.y[k];
    if (std::abs(dy) > 0.02 * dx) {
      xs0 = std::min(xs0, p.x[k]);
      xs1 = std::max(xs1, p.x[k + 1]);
    }
  }
  if (!(xs1 > xs0)) {
    xs0 = p.x0();
    xs1 = p.x1();
  }
  res.grid_x0 = xs0 - H;
  res.grid_x1 = xs1 + H;
  res.grid_y0 = p.y_base;
  res.grid_y1 = p.y_base + 4 * H;
  const int nx = std::max(opt.grid_x, 2), ny = std::max(opt.grid_y, 2), nr = std::max(opt.grid_r, 1);
  struct Cand {
    double f;
    SlipCircle s;
  };
  std::vector<Cand> cands;
  for (int ix = 0; ix < nx; ++ix) {
    const double xc = res.grid_x0 + (res.grid_x1 - res.grid_x0) * ix / (nx - 1);
    for (int iy = 1; iy < ny; ++iy) {
      const double yc = res.grid_y0 + (res.grid_y1 - res.grid_y0) * iy / (ny - 1);
      if (xc >= p.x.front() && xc <= p.x.back() && yc <= p.ground(xc) + 0.01 * H) continue;
      // Radii from just reaching the surface to the deepest admissible circle.
      double dmin = kInf;
      for (std::size_t k = 0; k + 1 < n; ++k)
        dmin = std::min(dmin, point_segment_distance(xc, yc, p.x[k], p.y[k], p.x[k + 1], p.y[k + 1]));
      const double rmax = base_distance(p, xc, yc);
      if (!(rmax > dmin)) continue;
      Cand best{kInf, {}};
      for (int ir = 1; ir <= nr; ++ir) {
        const SlipCircle s = admissible_circle(xc, yc, dmin + (rmax - dmin) * ir / nr);
        const double f = eval(s, nullptr);
        if (f < best.f) best = {f, s};
      }
      if (best.f < kInf) cands.push_back(best);
    }
  }
  if (cands.empty()) return res;
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.f < b.f; });
  // Starting circles: the best grid circles whose centres are at least two grid steps apart,
  // so that separate local minima (toe and base circles, say) are each refined.
  const double sep = 2 * std::max((res.grid_x1 - res.grid_x0) / (nx - 1),
                                  (res.grid_y1 - res.grid_y0) / (ny - 1));
  std::vector<Cand> starts;
  for (const Cand& cd : cands) {
    bool far = true;
    for (const Cand& s0 : starts)
      far = far && std::hypot(cd.s.xc - s0.s.xc, cd.s.yc - s0.s.yc) >= sep;
    if (far) starts.push_back(cd);
    if (static_cast<int>(starts.size()) >= std::max(opt.starts, 1)) break;
  }

  // Pattern search (compass search with the 26 directions of the cube, Hooke & Jeeves style
  // polling; Kolda, Lewis & Torczon 2003) in (xc, yc, r): move to the best improving neighbour
  // at distance `step`, halve the step when none improves, stop below tol * H. The diagonal
  // directions let it slide along the base-tangent limit, which is diagonal in (yc, r).
  res.best.fos = kInf;
  for (const Cand& st : starts) {
    SlipCircle cur = st.s;
    BishopResult curb;
    double fcur = eval(cur, &curb);
    double step = 0.5 * sep;
    while (step > opt.tol * H) {
      double fbest = fcur;
      SlipCircle sbest = cur;
      BishopResult bbest = curb;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dr = -1; dr <= 1; ++dr) {
            if (!dx && !dy && !dr) continue;
            const SlipCircle s =
                admissible_circle(cur.xc + dx * step, cur.yc + dy * step, cur.r + dr * step);
            BishopResult b;
            const double f = eval(s, &b);
            if (f < fbest - 1e-12) {
              fbest = f;
              sbest = s;
              bbest = b;
            }
          }
      if (fbest < fcur) {
        fcur = fbest;
        cur = sbest;
        curb = bbest;
      } else {
        step *= 0.5;
      }
    }
    if (fcur < res.best.fos) {
      res.best = curb;
      res.circle = cur;
      res.found = true;
    }
  }
  return res;
}

}  // namespace

BishopResult bishop_fos(const SlopeProfile& p, const SlipCircle& s, double c, double phi,
                        double gamma, int nslices) {
  const double t = std::tan(phi);
  return bishop_slices(p, s, nslices, [&](double, double yb, double ys, double b, double& W, double& cb, double& tb) {
    W = gamma * b * std::max(ys - yb, 0.0);
    cb = c;
    tb = t;
  });
}

BishopResult bishop_fos(const SlopeProfile& p, const SlipCircle& s, const SoilColumns& soil, int nslices) {
  return bishop_slices(p, s, nslices, [&](double xm, double yb, double ys, double b, double& W, double& cb, double& tb) {
    W = b * soil.weight_between(xm, yb, ys);
    const SoilStrength& m = soil.at(xm, yb);
    cb = m.c;
    tb = std::tan(m.phi);
  });
}

FosSearchResult search_critical_circle(const SlopeProfile& p, double c, double phi, double gamma,
                                       const FosSearchOptions& opt) {
  return search_circles(p, opt, [&](const SlipCircle& s) { return bishop_fos(p, s, c, phi, gamma, opt.nslices); });
}

FosSearchResult search_critical_circle(const SlopeProfile& p, const SoilColumns& soil,
                                       const FosSearchOptions& opt) {
  return search_circles(p, opt, [&](const SlipCircle& s) { return bishop_fos(p, s, soil, opt.nslices); });
}

std::vector<Eigen::Vector2d> slip_arc_points(const SlipCircle& s, const BishopResult& r, int n) {
  std::vector<Eigen::Vector2d> pts;
  n = std::max(n, 1);
  const Eigen::Vector2d a = r.entry(), b = r.exit();
  for (int i = 0; i <= n; ++i) {
    const double x = a.x() + (b.x() - a.x()) * i / n;
    const double y = s.yc - std::sqrt(std::max(s.r * s.r - (x - s.xc) * (x - s.xc), 0.0));
    pts.emplace_back(x, y);
  }
  pts.front() = a;
  pts.back() = b;
  return pts;
}

std::vector<Eigen::Vector2d> slide_mass_polygon(const SlopeProfile& p, const SlipCircle& s,
                                                const BishopResult& r, int n) {
  std::vector<Eigen::Vector2d> poly = slip_arc_points(s, r, n);
  // Back along the ground from the exit to the entry, through the profile's vertices.
  const double xa = r.entry().x(), xb = r.exit().x();
  const double lo = std::min(xa, xb), hi = std::max(xa, xb);
  std::vector<Eigen::Vector2d> ground;
  for (std::size_t k = 0; k < p.x.size(); ++k)
    if (p.x[k] > lo && p.x[k] < hi) ground.emplace_back(p.x[k], p.y[k]);
  if (xb > xa) std::reverse(ground.begin(), ground.end());
  poly.back() = Eigen::Vector2d(xb, p.ground(xb));
  poly.insert(poly.end(), ground.begin(), ground.end());
  return poly;  // closes back to the entry, the first point
}

}  // namespace talus
