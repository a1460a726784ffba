#include "rigid/body_shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace talus::rigid {

namespace {

// Nearest boundary point of a simple polygon and whether p is inside (even-odd rule).
Vec<2> polygon_nearest(const std::vector<Vec<2>>& poly, const Vec<2>& p, bool& inside) {
  double best = std::numeric_limits<double>::infinity();
  Vec<2> nearest = poly[0];
  inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec<2>& a = poly[j];
    const Vec<2>& b = poly[i];
    const Vec<2> ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Vec<2> c = a + t * ab;
    const double d2 = (p - c).squaredNorm();
    if (d2 < best) {
      best = d2;
      nearest = c;
    }
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double xc = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (p.x() < xc) inside = !inside;
    }
  }
  return nearest;
}

// The outward normal of the polygon edge nearest to p (for a point on the boundary, where the
// direction to the nearest point is undefined).
Vec<2> polygon_edge_normal(const std::vector<Vec<2>>& poly, const Vec<2>& p) {
  double best = std::numeric_limits<double>::infinity(), area2 = 0;
  Vec<2> edge = Vec<2>::UnitX();
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec<2> ab = poly[i] - poly[j];
    area2 += poly[j].x() * poly[i].y() - poly[i].x() * poly[j].y();
    const double t = std::clamp((p - poly[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double d2 = (p - (poly[j] + t * ab)).squaredNorm();
    if (d2 < best) best = d2, edge = ab;
  }
  // Counter-clockwise polygons have their outside on the right of each edge.
  Vec<2> nrm(edge.y(), -edge.x());
  if (area2 < 0) nrm = -nrm;
  return nrm.normalized();
}

}  // namespace

double BodyShape::bounding_radius() const {
  switch (kind) {
    case Kind::Box: return half.norm();
    case Kind::Ball: return radius;
    case Kind::Polygon: {
      double r = 0;
      for (const auto& v : polygon) r = std::max(r, v.norm());
      return r;
    }
  }
  return 0;
}

double BodyShape::equivalent_diameter(int dim) const {
  double measure = 0;  // area (2D) or volume (3D)
  switch (kind) {
    case Kind::Box: measure = dim == 2 ? 4 * half.x() * half.y() : 8 * half.x() * half.y() * half.z(); break;
    case Kind::Ball: return 2 * radius;
    case Kind::Polygon: {
      double a2 = 0;
      for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
        a2 += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
      measure = std::abs(a2) / 2;
      break;
    }
  }
  return dim == 2 ? std::sqrt(4 * measure / M_PI) : std::cbrt(6 * measure / M_PI);
}

template <int D>
double shape_distance(const BodyShape& s, const Vec<D>& p) {
  switch (s.kind) {
    case BodyShape::Kind::Box: {
      // Euclidean distance to a box: |max(q, 0)| outside, max_k q_k inside, q = |p| - half.
      const Vec<D> q = p.cwiseAbs() - s.half.template head<D>();
      const double out = q.cwiseMax(0.0).norm();
      return out > 0 ? out : q.maxCoeff();
    }
    case BodyShape::Kind::Ball: return p.norm() - s.radius;
    case BodyShape::Kind::Polygon: {
      if constexpr (D == 2) {
        bool inside;
        const Vec<2> c = polygon_nearest(s.polygon, p, inside);
        const double d = (p - c).norm();
        return inside ? -d : d;
      }
      return 0;
    }
  }
  return 0;
}

template <int D>
Vec<D> shape_normal(const BodyShape& s, const Vec<D>& p) {
  switch (s.kind) {
    case BodyShape::Kind::Box: {
      const Vec<D> q = p.cwiseAbs() - s.half.template head<D>();
      Vec<D> g = Vec<D>::Zero();
      if ((q.array() > 0).any()) {
        g = q.cwiseMax(0.0);
      } else {
        int k;
        q.maxCoeff(&k);
        g[k] = 1;
      }
      for (int a = 0; a < D; ++a) g[a] = p[a] < 0 ? -g[a] : g[a];
      return g.normalized();
    }
    case BodyShape::Kind::Ball: {
      const double r = p.norm();
      return r > 0 ? Vec<D>(p / r) : Vec<D>::Zero();
    }
    case BodyShape::Kind::Polygon: {
      if constexpr (D == 2) {
        bool inside;
        const Vec<2> c = polygon_nearest(s.polygon, p, inside);
        const Vec<2> d = p - c;
        const double len = d.norm();
        if (len < 1e-14 * (1 + c.norm())) return polygon_edge_normal(s.polygon, p);
        return inside ? Vec<2>(-d / len) : Vec<2>(d / len);
      }
      return Vec<D>::Zero();
    }
  }
  return Vec<D>::Zero();
}

template double shape_distance<2>(const BodyShape&, const Vec<2>&);
template double shape_distance<3>(const BodyShape&, const Vec<3>&);
template Vec<2> shape_normal<2>(const BodyShape&, const Vec<2>&);
template Vec<3> shape_normal<3>(const BodyShape&, const Vec<3>&);

}  // namespace talus::rigid
