// A rigid body as the case defines it: what `talus gencase` computes for each fill of a
// rigid-body material (a rock) and stores in case.h5, and what the module that moves the body
// starts from. Core knows bodies only as groups of solid particles (Simulation::solid_body);
// their dynamics belong to a module (rigid/bodies).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace talus {

struct RigidBodyDef {
  std::string name;
  int material = -1;  // index into the case's materials
  // Mass properties of the shape, exact (src/rigid/mass_properties.hpp): 2D per metre of depth,
  // inertia(2, 2) is the moment about z; 3D the full tensor about the centre, world axes.
  double volume = 0, mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  // The same from the body's particles (dp cells), for the gencase report and the tests.
  std::size_t particles = 0;
  double particle_mass = 0;
  Eigen::Vector3d particle_com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d particle_inertia = Eigen::Matrix3d::Zero();
  // Initial motion: velocity of the centre and angular velocity (2D: omega(2) about +z).
  Eigen::Vector3d vel = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
  // The shape, for the contacts, in world coordinates at t = 0: kind 0 box (lo xyz, hi xyz),
  // 1 disc or sphere (centre xyz, radius), 2 polygon (x y of each vertex).
  int shape = 0;
  std::vector<double> shape_data;
};

// What a rigid-body material's type needs to give one body its mass properties
// (MaterialType::body_mass, core/registry.hpp): the body's mass as a density or a total, and its
// particles, each standing for one dp cell.
struct BodyMassInput {
  int dim = 2;
  double density = 0;     // kg/m^3, used when total_mass is 0
  double total_mass = 0;  // kg (2D: kg per metre of depth); 0 when the density gives it
  double dp = 0;
  std::vector<Eigen::Vector3d> pos;  // the body's particles (z = 0 in 2D)
};

// A prescribed motion of one rigid body (`<motion>` in the case file, docs/case-format.md): a
// sequence of segments that fix the body's velocity and angular velocity as functions of time,
// starting at `start`. Before `start` the body is held where the case put it; after the last
// segment it is held at rest (release = false) or left to its loads (release = true). The
// kinematics are evaluated in closed form (src/rigid/prescribed_motion.hpp).
struct MotionSegment {
  enum class Kind { Rect, Rot, Table };
  Kind kind = Kind::Rect;
  double duration = 0;  // s; a table's is its last time
  // Rect: the centre's velocity (no rotation). Rot: the angular velocity (2D: z only) about the
  // fixed world point `center` (has_center false: the body's centre at the segment's start).
  Eigen::Vector3d vel = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  bool has_center = false;
  // Table: times from the segment's start (the first 0, increasing) and at each time the
  // centre's velocity and (2D) the angular velocity about the centre, linear between rows.
  std::vector<double> times;
  std::vector<Eigen::Vector3d> table_vel;
  std::vector<double> table_omega;
  std::string where;  // file:line: <element>
};

struct BodyMotion {
  std::string body;  // the body's name (a fill's name attribute)
  double start = 0;
  bool release = false;
  std::vector<MotionSegment> segments;
  std::string where;
  double end() const {
    double t = start;
    for (const auto& s : segments) t += s.duration;
    return t;
  }
};

}  // namespace talus
