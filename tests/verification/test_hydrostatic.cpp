// Hydrostatic tank at rest (verification): after settling, the pressure at depth d is rho0 g d
// within 2 % (docs/validation.md, "Hydrostatic tank"), in 2D (with both integrators) and, at coarse dp, in 3D.
// Probes are Shepard-interpolated point probes (core/interpolation.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../unit/test_helpers.hpp"

using namespace talus;

namespace {

// Mean of the last `frac` of a probe column: averages the residual acoustic ripple.
double tail_mean(const std::vector<double>& v, double frac) {
  const std::size_t n0 = static_cast<std::size_t>(v.size() * (1 - frac));
  double s = 0;
  for (std::size_t i = n0; i < v.size(); ++i) s += v[i];
  return s / static_cast<double>(v.size() - n0);
}

// `integrator` and `cfl`: <execution integrator> and <constants cfl>.
std::string tank2d(const std::string& init, double visco, const char* integrator = "symplectic",
                   double cfl = 0.2) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(<?xml version="1.0"?>
<talus version="1" name="hydrostatic2d" dim="2">
  <constants dp="0.02" hdp="1.5" cfl="%g"/>
  <materials>
    <fluid name="water" rho0="1000" coefsound="20" visco="%g" init="%s"/>
    <wall name="tank"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0" max="1 1.2" fill="shell" layers="3" open="top"/>
    <box material="water" min="0 0" max="1 1"/>
  </geometry>
  <execution tmax="1.5" tout="0.5" integrator="%s"/>
  <probes every="0.005">
    <point name="d25" pos="0.5 0.75" vars="p"/>
    <point name="d50" pos="0.5 0.5" vars="p"/>
    <point name="d75" pos="0.5 0.25" vars="p"/>
    <point name="d90" pos="0.5 0.1" vars="p"/>
  </probes>
</talus>
)", cfl, visco, init.c_str(), integrator);
  return buf;
}

// Largest |p - mean| over the first or the last `frac` of the samples.
double ripple(const std::vector<double>& v, double frac, bool last) {
  const std::size_t n = static_cast<std::size_t>(v.size() * frac);
  const std::size_t b = last ? v.size() - n : 0;
  double m = 0;
  for (std::size_t i = b; i < b + n; ++i) m += v[i];
  m /= static_cast<double>(n);
  double r = 0;
  for (std::size_t i = b; i < b + n; ++i) r = std::max(r, std::abs(v[i] - m));
  return r;
}

// `instant`: the last sample itself must be within tol (a state that starts hydrostatic);
// otherwise the mean of the last `tail` of the run (a state still ringing acoustically), and the
// ringing must have decayed.
void check_pressures(const std::string& dir, const std::vector<std::pair<const char*, double>>& probes,
                     double tail, double tol, bool instant, const char* label) {
  const auto c = test::read_csv(dir + "/probes.csv");
  const double rho_g = 1000 * 9.81;
  for (auto [name, depth] : probes) {
    ASSERT_TRUE(c.count(name)) << name;
    const auto& v = c.at(name);
    const double p = tail_mean(v, tail), exact = rho_g * depth;
    std::printf("[%s] depth %.2f m: mean p over the last %.0f %% = %.1f Pa (last %.1f Pa), "
                "rho g d = %.1f Pa, error %+.2f %%, ripple %.1f Pa\n",
                label, depth, 100 * tail, p, v.back(), exact, 100 * (p - exact) / exact,
                ripple(v, tail, true));
    EXPECT_NEAR(p, exact, tol * exact) << name;
    if (instant)
      EXPECT_NEAR(v.back(), exact, tol * exact) << name << " (last sample)";
    else
      EXPECT_LT(ripple(v, tail, true), 0.5 * ripple(v, tail, false)) << name << " did not settle";
  }
}

const std::vector<std::pair<const char*, double>> kProbes2D{
    {"d25.p", 0.25}, {"d50.p", 0.5}, {"d75.p", 0.75}, {"d90.p", 0.9}};

}  // namespace

// Initialised hydrostatically: the state must stay hydrostatic (walls carry the right pressure,
// no drift) for 1.5 s, about 25 acoustic periods.
TEST(Hydrostatic, StaysHydrostatic2D) {
  test::ScratchDir dir;
  test::gencase_and_run(tank2d("hydrostatic", 0.01), dir.str());
  check_pressures(dir.str(), kProbes2D, 0.2, 0.02, true, "2D hydrostatic start");
}

// Started at uniform density rho0: the column is compressed by its weight and rings
// acoustically (period 4 H / c0 = 0.064 s) while the artificial viscosity damps it. After 1.5 s
// the mean pressure is hydrostatic within 2 % and the ringing has at least halved.
TEST(Hydrostatic, SettlesFromRest2D) {
  test::ScratchDir dir;
  test::gencase_and_run(tank2d("rest", 0.1), dir.str());
  check_pressures(dir.str(), kProbes2D, 0.2, 0.02, false, "2D from rest");
}

// The same two with integrator="dkd" at the dam break's CFL 0.8 (xml_cases/dambreak2d.xml): the
// leapfrog neither drifts from the hydrostatic state nor keeps the acoustic ringing alive.
TEST(Hydrostatic, StaysHydrostatic2DDkd) {
  test::ScratchDir dir;
  test::gencase_and_run(tank2d("hydrostatic", 0.01, "dkd", 0.8), dir.str());
  check_pressures(dir.str(), kProbes2D, 0.2, 0.02, true, "2D hydrostatic start, dkd");
}

TEST(Hydrostatic, SettlesFromRest2DDkd) {
  test::ScratchDir dir;
  test::gencase_and_run(tank2d("rest", 0.1, "dkd", 0.8), dir.str());
  check_pressures(dir.str(), kProbes2D, 0.2, 0.02, false, "2D from rest, dkd");
}

// 3D runs through the same code path (dimension is a template parameter): a coarse tank.
TEST(Hydrostatic, StaysHydrostatic3D) {
  test::ScratchDir dir;
  test::gencase_and_run(R"(<?xml version="1.0"?>
<talus version="1" name="hydrostatic3d" dim="3">
  <constants dp="0.05" hdp="1.5" cfl="0.2"/>
  <materials>
    <fluid name="water" rho0="1000" coefsound="20" visco="0.05"/>
    <wall name="tank"/>
  </materials>
  <geometry>
    <box material="tank" min="0 0 0" max="0.4 0.4 0.8" fill="shell" layers="3" open="top"/>
    <box material="water" min="0 0 0" max="0.4 0.4 0.6"/>
  </geometry>
  <execution tmax="0.4" tout="0.2"/>
  <probes every="0.005">
    <point name="d15" pos="0.2 0.2 0.45" vars="p"/>
    <point name="d30" pos="0.2 0.2 0.3" vars="p"/>
    <point name="d45" pos="0.2 0.2 0.15" vars="p"/>
  </probes>
</talus>
)", dir.str());
  check_pressures(dir.str(), {{"d15.p", 0.15}, {"d30.p", 0.3}, {"d45.p", 0.45}}, 0.3, 0.02, true,
                  "3D hydrostatic start");
}
