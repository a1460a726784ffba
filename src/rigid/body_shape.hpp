// The exact shape of a rigid body in its body frame (centre of mass at the origin), for the
// DEM contacts (dem_contacts.hpp): a signed Euclidean distance (negative inside) and its
// gradient, the outward unit normal. Shapes: box (half extents), disc / sphere (radius),
// simple polygon (2D; vertices about the centre of mass, either orientation, convex or not).
// Pure functions; the box and the ball are exact in 2D and 3D, the polygon in 2D.
#pragma once
#include <vector>

#include "core/vec.hpp"

namespace talus::rigid {

struct BodyShape {
  enum class Kind { Box, Ball, Polygon };
  Kind kind = Kind::Box;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box half extents (m)
  double radius = 0;                               // ball (m)
  std::vector<Vec<2>> polygon;                     // 2D polygon vertices (m)
  // The largest distance of a point of the shape from the origin (m).
  double bounding_radius() const;
  // The characteristic size used for the contact stiffness: the diameter of the disc (2D) or
  // sphere (3D) of the same area or volume (m).
  double equivalent_diameter(int dim) const;
};

// Signed distance from p (body frame) to the shape's boundary: negative inside.
template <int D>
double shape_distance(const BodyShape& s, const Vec<D>& p);

// Outward unit normal at the boundary point nearest to p (the gradient of shape_distance);
// zero where it is undefined (the centre of a ball).
template <int D>
Vec<D> shape_normal(const BodyShape& s, const Vec<D>& p);

}  // namespace talus::rigid
