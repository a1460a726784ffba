// The mass properties of one rigid body as gencase computes them (MaterialType::body_mass of a
// <rock>): exact from its shape, and as sums over its particles for the gencase report.
#pragma once
#include "core/rigid_body_def.hpp"

namespace talus::rigid {

// Fills b.volume, mass, com, inertia from the shape b.shape / b.shape_data (box, disc or
// sphere, polygon; rigid/mass_properties.hpp), with the mass from in.total_mass when it is
// given and from in.density otherwise; and b.particles, particle_mass, particle_com and
// particle_inertia from in.pos, the body's mass shared equally, each particle a dp cell.
// Throws InputError for a degenerate shape (the generator prefixes the fill's file and line).
void body_mass_properties(RigidBodyDef& b, const BodyMassInput& in);

}  // namespace talus::rigid
