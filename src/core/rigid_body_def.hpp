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

}  // namespace talus
