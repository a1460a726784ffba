// gencase for rigid bodies: each fill of a <rock> is one
// body with the exact mass properties of its shape, checked against the sums over its
// particles (with each particle's dp cell, rigid/mass_properties.hpp):
//   - a lattice-aligned box: equal to round-off (the cells tile the box exactly);
//   - a disc and a polygon: the staircase error of the lattice, within its a-priori bound and
//     shrinking with dp (measured: disc area 1.9 % / 0.6 %, inertia 2.9 % / 0.7 % at R/dp 5 / 20);
// the body's particles share its mass, a given `mass` overrides the density, and case.h5 keeps
// the body table exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "case/case_def.hpp"
#include "case/particle_generator.hpp"
#include "core/errors.hpp"
#include "core/registry.hpp"
#include "io/case_file.hpp"
#include "test_helpers.hpp"

using namespace talus;

namespace {

std::string rock_case(const std::string& geometry, double dp) {
  return "<?xml version=\"1.0\"?>\n<talus version=\"1\" name=\"r\" dim=\"2\">\n"
         "  <constants dp=\"" + std::to_string(dp) + "\"/>\n"
         "  <materials>\n    <fluid name=\"water\"/>\n    <rock name=\"granite\" rho=\"2650\"/>\n  </materials>\n"
         "  <geometry>\n    <box material=\"water\" min=\"0 0\" max=\"0.2 0.2\"/>\n    " + geometry +
         "\n  </geometry>\n  <execution tmax=\"0.01\" tout=\"0.005\"/>\n</talus>\n";
}

GeneratedParticles gen(const std::string& geometry, double dp) {
  return generate_particles(read_case_text(rock_case(geometry, dp), "r.xml"));
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST(RigidGencase, LatticeBoxMatchesParticleSumsToRoundOff) {
  const auto g = gen(R"(<box material="granite" name="b" min="1 1" max="1.3 1.2" vel="1 2" omega="3"/>)", 0.02);
  ASSERT_EQ(g.bodies.size(), 1u);
  const RigidBodyDef& b = g.bodies[0];
  EXPECT_EQ(b.name, "b");
  EXPECT_EQ(b.particles, 15u * 10u);
  const double M = 2650 * 0.3 * 0.2;
  EXPECT_NEAR(b.mass, M, 1e-12 * M);
  EXPECT_NEAR(b.inertia(2, 2), M * (0.09 + 0.04) / 12, 1e-12 * M);
  EXPECT_NEAR(b.particle_mass, b.mass, 1e-12 * M);
  EXPECT_NEAR(b.particle_com[0], 1.15, 1e-12);
  EXPECT_NEAR(b.particle_com[1], 1.1, 1e-12);
  EXPECT_NEAR(b.particle_inertia(2, 2), b.inertia(2, 2), 1e-12 * b.inertia(2, 2));
  EXPECT_DOUBLE_EQ(b.vel[0], 1);
  EXPECT_DOUBLE_EQ(b.omega[2], 3);
  // The particles of the body carry its index and share its mass.
  double msum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.body[i] == 0) msum += g.mass[i], ++n;
    else EXPECT_EQ(g.body[i], -1);
  EXPECT_EQ(n, b.particles);
  EXPECT_NEAR(msum, M, 1e-12 * M);
}

TEST(RigidGencase, DiscAndPolygonParticleSumsConverge) {
  // Disc R = 0.1 at R/dp = 5 and 20; a quadrilateral (shoelace exact values). The particle sums
  // use the shape's mass shared equally, so the mass always agrees; their cell area n dp^2 and
  // inertia carry the lattice's staircase error. A priori bound (every boundary cell wholly in
  // or out): area dp/R, inertia 2 dp/R (R: the disc radius, the polygon's inradius scale); the
  // error must also shrink from the coarse to the fine lattice.
  double err[2][4];
  int k = 0;
  for (double dp : {0.02, 0.005}) {
    const auto g = gen(R"(<circle material="granite" center="1.0 1.0" radius="0.1"/>
    <polygon material="granite" points="1.4 0.6  1.7 0.65  1.68 0.8  1.42 0.72"/>)", dp);
    ASSERT_EQ(g.bodies.size(), 2u);
    const RigidBodyDef& d = g.bodies[0];
    const double M = 2650 * M_PI * 0.01, R = 0.1;
    EXPECT_NEAR(d.mass, M, 1e-12 * M);
    EXPECT_NEAR(d.inertia(2, 2), M * 0.01 / 2, 1e-12 * M);
    const RigidBodyDef& p = g.bodies[1];
    err[k][0] = rel(d.particles * dp * dp, d.volume);
    err[k][1] = rel(d.particle_inertia(2, 2), d.inertia(2, 2));
    err[k][2] = rel(p.particles * dp * dp, p.volume);
    err[k][3] = rel(p.particle_inertia(2, 2), p.inertia(2, 2));
    EXPECT_LT(err[k][0], dp / R) << dp;
    EXPECT_LT(err[k][1], 2 * dp / R) << dp;
    EXPECT_LT(err[k][2], dp / 0.07) << dp;  // the quadrilateral is about 0.14 m across
    EXPECT_LT(err[k][3], 2 * dp / 0.07) << dp;
    EXPECT_LT((d.particle_com - d.com).norm(), 0.25 * dp) << dp;
    EXPECT_LT((p.particle_com - p.com).norm(), 0.25 * dp) << dp;
    std::printf("[gencase bodies, dp %g] disc: area %.2f %%, inertia %.2f %%; polygon: area %.2f %%, "
                "centre off %.3f dp, inertia %.2f %%\n",
                dp, 100 * err[k][0], 100 * err[k][1], 100 * err[k][2],
                (p.particle_com - p.com).norm() / dp, 100 * err[k][3]);
    ++k;
  }
  for (int q = 0; q < 4; ++q) EXPECT_LT(err[1][q], err[0][q]) << "quantity " << q;
}

TEST(RigidGencase, GivenMassOverridesDensity) {
  const auto g = gen(R"(<box material="granite" mass="50" min="1 1" max="1.2 1.2"/>)", 0.02);
  EXPECT_NEAR(g.bodies[0].mass, 50, 1e-12);
  EXPECT_NEAR(g.bodies[0].inertia(2, 2), 50 * 0.08 / 12, 1e-12);
  EXPECT_EQ(g.bodies[0].name, "granite_0");  // the default name: material_index
}

TEST(RigidGencase, PartlyOverwrittenBodyWarns) {
  // The water fill after the rock takes half of it: the body keeps its shape's mass, with a warning.
  const std::string xml = rock_case(R"(<box material="granite" min="0.1 0.1" max="0.3 0.3"/>
    <box material="water" min="0 0" max="0.2 0.4"/>)", 0.02);
  const auto g = generate_particles(read_case_text(xml, "r.xml"));
  ASSERT_EQ(g.bodies.size(), 1u);
  EXPECT_EQ(g.bodies[0].particles, 50u);
  bool warned = false;
  for (const auto& w : g.warnings) warned |= w.find("rigid body 'granite_0'") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(RigidGencase, CaseFileKeepsTheBodyTable) {
  const CaseDef cd = read_case_text(rock_case(R"(<polygon material="granite" name="slab" points="1.4 0.6  1.7 0.65  1.68 0.8" vel="0.5 0" omega="-2"/>)", 0.02), "r.xml");
  const auto g = generate_particles(cd);
  test::ScratchDir dir;
  write_case(dir.str(), cd, g);
  const LoadedCase lc = read_case(dir.str());
  ASSERT_EQ(lc.parts.bodies.size(), 1u);
  const RigidBodyDef &a = g.bodies[0], &b = lc.parts.bodies[0];
  EXPECT_EQ(b.name, "slab");
  EXPECT_EQ(b.particles, a.particles);
  EXPECT_EQ(b.mass, a.mass);
  EXPECT_EQ(b.com, a.com);
  EXPECT_EQ(b.inertia, a.inertia);
  EXPECT_EQ(b.particle_inertia, a.particle_inertia);
  EXPECT_EQ(b.vel, a.vel);
  EXPECT_EQ(b.omega, a.omega);
  EXPECT_EQ(lc.parts.body, g.body);
}

// The bodies module declares that it runs after the continuum modules (its rates() sums the
// reactions they write); the run orders the modules by that stage, not by their place in a list.
TEST(RigidGencase, BodiesModuleDeclaresItRunsAfterTheContinuum) {
  const Registry& reg = Registry::instance();
  ASSERT_NE(reg.module("rigid/bodies"), nullptr);
  EXPECT_EQ(reg.stage("rigid/bodies"), ModuleStage::Bodies);
  for (const std::string& name : reg.module_names()) {
    if (name != "rigid/bodies") {
      EXPECT_EQ(reg.stage(name), ModuleStage::Continuum) << name;
    }
  }
  EXPECT_LT(reg.stage("soil/drucker-prager"), reg.stage("rigid/bodies"));
}
