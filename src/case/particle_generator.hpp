// Particle generation for `talus gencase`: geometry commands fill a lattice of spacing dp whose
// points sit at (i + 1/2) dp, so a box edge on a multiple of dp lies exactly half-way between a
// wall layer and the first fluid layer (the wall surface of the Adami boundary). Commands run
// in order; a later fill replaces what an earlier one put at the same lattice point, a carve
// removes it.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "case/case_def.hpp"
#include "core/rigid_body_def.hpp"

namespace talus {

struct GeneratedParticles {
  std::vector<Eigen::Vector3d> pos, vel;  // z = 0 in 2D
  std::vector<Eigen::Vector3d> normal;    // solids: unit normal towards the continuum; else 0
  std::vector<double> surface;            // solids: distance to the surface of their shape; else 0
  std::vector<std::uint16_t> mat;
  std::vector<double> mass, rho;
  std::vector<std::uint32_t> id;
  std::vector<std::int32_t> body;  // rigid body index of each particle, -1 for none
  std::vector<RigidBodyDef> bodies;
  Eigen::Vector3d domain_lo{0, 0, 0}, domain_hi{0, 0, 0};
  std::vector<std::string> warnings;  // valid but suspicious (gencase prints them)
  std::size_t size() const { return pos.size(); }
};

// Throws InputError naming the geometry command for an empty fill or a fill outside the domain,
// the <geometry> element when no continuum particle results, a rigid body whose particles later
// commands all replaced, and a material probe that would follow no particle. Each rigid body
// gets the exact mass properties of its shape; its particles share its mass equally.
GeneratedParticles generate_particles(const CaseDef& cd);

// Signed distance helpers (negative inside), exposed for the tests.
double polygon_signed_distance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p);

}  // namespace talus
