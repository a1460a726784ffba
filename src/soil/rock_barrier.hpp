// The barrier that keeps soil particles out of rigid bodies (rocks). Pure law, no state.
//
// Why: the soil-solid pair term carries the stress extrapolated into the solid (Adami et al.
// 2012 on sigma). When the soil at a rock's surface goes into tension, which cohesive soil
// does in a slide, that term pulls the soil particle towards the rock particles. Nothing in
// the SPH terms pushes back, so the particle creeps into the rock. The 45 deg study slope
// with huge rocks (dp 0.1 m, 5 s) ended with 38 soil particles inside rocks, the deepest
// 1.6 dp below the surface (tools/talus_tools/hard_case_checks.py). Fixed walls showed no such leak.
//
// The law: each rock particle is a disc (2D) or sphere (3D) of radius r0 = 0.75 dp that a soil
// particle centre may not enter. Inside it the soil particle gets a spring acceleration
// omega^2 (r0 - r) along the line of centres, plus a critical dashpot 2 omega v_n while the two
// approach. The rock particle gets the opposite force, like every soil-solid pair term.
// - r0 = 0.75 dp. The discs of neighbouring surface particles (dp apart) overlap. The gap
//   between two of them closes at sqrt(0.75^2 - 0.5^2) dp = 0.56 dp outside the outer
//   particles' centres, 0.06 dp outside the rock's surface. On the lattice a soil particle sits
//   dp from the nearest rock particle, so a rock at rest in soil feels nothing.
// - omega = c_p / h. The soil's time step is cfl h / c_p, so omega dt = cfl (0.2): far inside
//   the symplectic scheme's stability limit omega dt < 2. A particle arriving at 1 m/s stops
//   within v / omega, about 1.5 mm at c_p = 100 m/s, h = 0.15 m.
#pragma once

namespace talus::soil {

struct RockBarrier {
  double r0 = 0;     // exclusion radius around a rock particle centre (m)
  double omega = 0;  // natural frequency of the spring (1/s)
};

// The barrier for lattice spacing dp, smoothing length h and P-wave speed c_p.
inline RockBarrier rock_barrier(double dp, double h, double c_p) { return {0.75 * dp, c_p / h}; }

// The acceleration (m/s^2) of the soil particle along the unit vector from the rock particle
// to it, at centre distance r with normal relative velocity vn (positive when separating).
// Zero beyond r0; never negative (the barrier only pushes).
inline double barrier_acceleration(const RockBarrier& b, double r, double vn) {
  if (r >= b.r0) return 0.0;
  double a = b.omega * b.omega * (b.r0 - r);
  if (vn < 0) a -= 2.0 * b.omega * vn;
  return a;
}

}  // namespace talus::soil
