// Loads on walls (<force> probes, Simulation::solid_force): the reaction the continuum exerts on
// the solid particles, action = reaction with the wall terms of the fluid and soil modules. The
// base of the soil-rock coupling (rocks are solid particles that the soil pushes).
//   - a soil column at rest on a floor between free-slip side walls: all walls together carry
//     the column's weight (equilibrium: 0.1 %), the side walls the lateral thrust
//     K0 rho g H^2 / 2 (Jaky K0 start), equal and opposite (5 %: the wall stress is a Shepard
//     extrapolation within 2h of the corner; 1e-6 of the weight for what must cancel). The
//     free-slip side walls are not free of shear: each carries about 1 % of the weight upwards
//     (measured 0.95 %, asserted < 1.5 %), so the floor alone carries 1.9 % more than the
//     weight (asserted within 2.5 %); docs/validation.md, weak points;
//   - a water tank at rest (hydrostatic start): the floor carries the water's weight and each side
//     wall rho g H^2 / 2; tolerance 2 %, as docs/validation.md states for the hydrostatic tank.
// Loads are per metre of depth (2D), means over the last half of the run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../unit/test_helpers.hpp"

using namespace talus;

namespace {

double tail_mean(const std::vector<double>& v) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = v.size() / 2; i < v.size(); ++i)
    if (std::isfinite(v[i])) s += v[i], ++n;
  return n ? s / static_cast<double>(n) : std::nan("");
}

// Column or tank W wide and H high on a floor, with separate left and right walls (solid fills,
// 3 dp thick) so that each wall's load is a probe of its own.
std::string walls_case(const std::string& material, double W, double H, double dp, double tmax,
                       const char* slip) {
  const double t = 3 * dp;
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(<?xml version="1.0"?>
<talus version="1" name="wall_force" dim="2">
  <constants dp="%g" hdp="1.5" cfl="0.2"/>
  <materials>
    %s
    <wall name="floor" slip="noslip"/>
    <wall name="left" slip="%s"/>
    <wall name="right" slip="%s"/>
  </materials>
  <geometry>
    <box material="floor" min="%g %g" max="%g 0"/>
    <box material="left" min="%g 0" max="0 %g"/>
    <box material="right" min="%g 0" max="%g %g"/>
    <box material="body" min="0 0" max="%g %g"/>
  </geometry>
  <execution tmax="%g" tout="%g"/>
  <probes every="%g">
    <force name="floor" material="floor"/>
    <force name="left" material="left"/>
    <force name="right" material="right"/>
  </probes>
</talus>
)", dp, material.c_str(), slip, slip, -t, -t, W + t, -t, 1.2 * H, W, W + t, 1.2 * H, W, H, tmax,
                tmax, tmax / 100);
  return buf;
}

struct Loads {
  double floor_x, floor_y, left_x, left_y, right_x, right_y;
};

Loads run_loads(const std::string& xml) {
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str());
  const auto c = test::read_csv(dir.str() + "/probes.csv");
  for (const char* k : {"floor.fx", "floor.fy", "left.fx", "left.fy", "right.fx", "right.fy"})
    EXPECT_TRUE(c.count(k)) << k;
  EXPECT_TRUE(std::isnan(c.at("floor.fy").front())) << "no load before the first step";
  return {tail_mean(c.at("floor.fx")), tail_mean(c.at("floor.fy")), tail_mean(c.at("left.fx")),
          tail_mean(c.at("left.fy")),  tail_mean(c.at("right.fx")), tail_mean(c.at("right.fy"))};
}

}  // namespace

TEST(WallForce, SoilColumnWeightAndLateralThrust) {
  const double rho = 2000, g = 9.81, W = 0.02, H = 0.1, phi = 19.8 * M_PI / 180;
  const std::string soil =
      R"(<soil name="body" rho="2000" E="8.4e6" nu="0.3" c="0" phi="19.8" psi="0" k0="jaky"/>)";
  const Loads L = run_loads(walls_case(soil, W, H, 0.002, 0.1, "freeslip"));
  const double weight = rho * g * W * H;
  const double thrust = (1 - std::sin(phi)) * rho * g * H * H / 2;
  std::printf("[soil column] floor (%.4f, %.4f) N/m, weight %.4f; left (%.4f, %.4f), right "
              "(%.4f, %.4f) N/m, K0 thrust %.4f N/m\n",
              L.floor_x, L.floor_y, weight, L.left_x, L.left_y, L.right_x, L.right_y, thrust);
  EXPECT_NEAR(L.floor_y + L.left_y + L.right_y, -weight, 0.001 * weight);
  EXPECT_NEAR(L.floor_y, -weight, 0.025 * weight);
  EXPECT_NEAR(L.left_x, -thrust, 0.05 * thrust);
  EXPECT_NEAR(L.right_x, thrust, 0.05 * thrust);
  EXPECT_LT(std::abs(L.left_y), 0.015 * weight);
  EXPECT_LT(std::abs(L.right_y), 0.015 * weight);
  // The column is symmetric: the two thrusts cancel, and so does the floor's shear.
  EXPECT_NEAR(L.left_x + L.right_x, 0, 1e-6 * weight);
  EXPECT_NEAR(L.floor_x, 0, 1e-6 * weight);
}

TEST(WallForce, WaterTankWeightAndHydrostaticThrust) {
  const double rho = 1000, g = 9.81, W = 0.5, H = 0.5;
  const std::string water =
      R"(<fluid name="body" rho0="1000" coefsound="20" visco="0.1" init="hydrostatic"/>)";
  const Loads L = run_loads(walls_case(water, W, H, 0.01, 0.5, "noslip"));
  const double weight = rho * g * W * H, thrust = rho * g * H * H / 2;
  std::printf("[water tank] floor (%.4f, %.4f) N/m, weight %.4f; left (%.4f, %.4f), right "
              "(%.4f, %.4f) N/m, rho g H^2/2 %.4f N/m\n",
              L.floor_x, L.floor_y, weight, L.left_x, L.left_y, L.right_x, L.right_y, thrust);
  EXPECT_NEAR(L.floor_y, -weight, 0.02 * weight);
  EXPECT_NEAR(L.left_x, -thrust, 0.02 * thrust);
  EXPECT_NEAR(L.right_x, thrust, 0.02 * thrust);
}
