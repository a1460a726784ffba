// DEM contacts between rigid bodies and with fixed walls.
//
// Detection is geometric on the body side and particle-based on the wall side:
//   - a body is its exact shape (body_shape.hpp: box, disc/sphere, polygon), sampled on its
//     boundary at spacing <= dp for body-body contacts;
//   - a wall is the exact surface points of its first particle layer, x_w + s_w n_w (the
//     particle, its distance to the shape that made it, and that shape's normal).
// A body-wall contact point is a wall surface point inside the body, with the wall's normal
// (each wall particle's surface patch, dp wide, is split into kSub points along the wall);
// a body-body contact point a boundary sample of one body inside the other (both ways, half
// weight each), with the other body's outward normal. Penetration depths come from the exact
// signed distance, so a flat face sliding on a flat wall sees the same depth at every wall
// point: no particle "bumps", unlike sphere-sphere particle contacts (DualSPHysics' DEM).
//
// The points of one body pair, or of one body and one wall material whose normals lie within
// 45 degrees (one contact per face: a rock in a corner has two), make ONE contact:
//   overlap area A = sum w delta (w: the patch length, 2D, or area, 3D, of each point),
//   contact length L = sum w, normal n = the delta-weighted mean normal, point x_c = the
//   delta-weighted mean point, stiffness K = E* L / l (E*: the contact modulus; l: the smaller
//   body's equivalent diameter), so the elastic force is E* A / l: the body squeezed by the
//   mean strain A / (L l). The laws (contact_law.hpp): linear spring-dashpot with the damping
//   from the restitution coefficient by the exact relation, Cundall-Strack tangential spring
//   with history (k_t = 2/7 K) and a Coulomb limit. Each contact's force acts on both sides at
//   x_c, equal and opposite: linear and angular momentum are conserved to round-off.
#pragma once
#include <vector>

#include "rigid/body_shape.hpp"
#include "rigid/rigid_motion.hpp"

namespace talus::rigid {

template <int D>
class DemContacts {
 public:
  struct Body {
    BodyShape shape;
    std::vector<Vec<D>> samples;   // boundary points, body frame
    std::vector<double> patch;     // length (2D) or area (3D) each sample stands for
    double mass = 0, E = 0, nu = 0, restitution = 0.5, friction = 0, size = 0, radius = 0;
    double half_perimeter = 0;     // half the boundary length (2D) or area (3D)
    bool active = true;            // false: this body takes part in no contact
  };
  struct WallPoint {
    Vec<D> p, n;                   // exact surface point and outward normal (towards the continuum)
    int material = -1;
    double patch = 0;              // the length (2D) or area (3D) it stands for (set by setup)
  };
  // One contact: body a with body b (b >= 0) or with wall material -b - 1 (b < 0).
  struct Contact {
    int a = -1, b = -1;
    Vec<D> ref_normal = Vec<D>::Zero();  // tells the faces of one wall material apart
    Vec<D> xi = Vec<D>::Zero();          // tangential spring history
    // The latest evaluation, for the output: force on a (normal and tangential parts), where.
    Vec<D> point = Vec<D>::Zero(), normal = Vec<D>::Zero(), f_t = Vec<D>::Zero();
    double f_n = 0, overlap = 0, length = 0;
    bool sliding = false;
  };

  // `walls`: one surface point per first-layer wall particle (its patch: dp, 2D, or dp^2, 3D);
  // each is split here into kSub (2D) or kSub3 x kSub3 (3D) points along the wall's tangent, and
  // the bodies' boundaries are sampled as finely, so that a contact of a few dp (a rock tipped
  // onto its edge by friction) still has several points and a centroid that moves smoothly.
  static constexpr int kSub = 4, kSub3 = 2;
  void setup(std::vector<Body> bodies, std::vector<WallPoint> walls, double dp);
  bool empty() const { return bodies_.empty(); }

  // Pairs that may touch within the coming step of length dt (states at the step start);
  // returns whether there is any. Sub-steps must then be no longer than max_substep().
  bool find_candidates(const std::vector<RigidBody<D>>& B, double dt);
  double max_substep() const { return max_substep_; }
  // Whether body b is in a candidate pair or near a wall this step (only those need sub-steps).
  bool involved(std::size_t b) const { return involved_[b] != 0; }

  // The contact loads on every body (added to `loads`) for the states B, stepping each
  // contact's tangential spring by h. Contacts that have separated are dropped.
  void evaluate(const std::vector<RigidBody<D>>& B, double h, std::vector<RigidLoads<D>>& loads);

  std::vector<Contact> contacts;  // the current ones, with their history

 private:
  struct Pending {
    Contact c;
    double sw = 0, swd = 0;  // sum w delta, sum w
    Vec<D> swn = Vec<D>::Zero(), swp = Vec<D>::Zero();
  };
  Pending& pending_for(int a, int b, const Vec<D>& n);
  void finish_contact(Pending& p, bool known, const std::vector<RigidBody<D>>& B, double h,
                      std::vector<RigidLoads<D>>& loads);

  std::vector<Body> bodies_;
  std::vector<WallPoint> walls_;
  double dp_ = 0, cell_ = 1;
  // Uniform grid over the wall points (cell >= the largest body radius), for the candidates.
  std::vector<std::vector<int>> cells_;
  Vec<D> lo_ = Vec<D>::Zero();
  std::array<int, D> ncell_{};
  std::vector<std::vector<int>> wall_candidates_;   // per body
  std::vector<std::pair<int, int>> pair_candidates_;
  double max_substep_ = 0;
  std::vector<char> involved_;
  std::vector<Pending> pending_;
};

// Boundary samples of a shape at spacing <= dp (body frame) with the patch each stands for.
template <int D>
void sample_boundary(const BodyShape& s, double dp, std::vector<Vec<D>>& pts, std::vector<double>& patch);

}  // namespace talus::rigid
