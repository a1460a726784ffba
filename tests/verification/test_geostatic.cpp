// Geostatic soil column (verification, docs/validation.md): a column 0.1 m high and 0.02 m wide
// between free-slip side walls on a no-slip floor, initialised with a K0 stress. The vertical
// stress must stay sigma_yy = -rho g d: L2 error <= 1 % at 50 particles over the height, and
// smaller at 100. With Drucker-Prager and an elastic K0 that lies outside the plane-strain cone
// (nu = 0.3, phi = 19.8 deg: nu/(1 - nu) = 0.429), the return mapping brings the state onto the
// cone, where sigma_h / sigma_v = (1/sqrt3 - alpha_phi)/(1/sqrt3 + 2 alpha_phi) = 0.584
// (soil-sph-practice notes 2.4); damping lets it settle there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../unit/test_helpers.hpp"
#include "io/snapshot.hpp"

using namespace talus;

namespace {

struct ColumnResult {
  double l2_syy;      // L2 error of sigma_yy against -rho g d over all particles
  double ratio_xx;    // median sigma_xx / sigma_yy deeper than 0.02 m
  double ratio_zz;    // median sigma_zz / sigma_yy
  double max_disp;    // largest displacement (m)
};

ColumnResult run_column(double dp, const std::string& soil_attrs, double tmax) {
  char xml[2048];
  std::snprintf(xml, sizeof xml, R"(<?xml version="1.0"?>
<talus version="1" name="geostatic" dim="2">
  <constants dp="%g" hdp="1.5"/>
  <materials>
    <soil name="soil" rho="2000" %s/>
    <wall name="side" slip="freeslip"/>
    <wall name="floor" slip="noslip"/>
  </materials>
  <geometry>
    <box material="side" min="0 0" max="0.02 0.12" fill="shell" layers="3" open="top"/>
    <box material="floor" min="-0.01 -0.01" max="0.03 0"/>
    <box material="soil" min="0 0" max="0.02 0.1"/>
  </geometry>
  <execution tmax="%g" tout="%g"/>
</talus>
)", dp, soil_attrs.c_str(), tmax, tmax);
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str());
  const SnapshotData s = read_snapshot(list_snapshots(dir.str()).back());
  const GroupData& g = s.groups.at("soil");
  const auto& pos = g.fields.at("pos").v;
  const auto& disp = g.fields.at("disp").v;
  const auto& stress = g.fields.at("stress").v;
  double num = 0, den = 0, max_disp = 0;
  std::vector<double> rx, rz;
  for (std::size_t i = 0; i < g.n; ++i) {
    const double y0 = pos[3 * i + 1] - disp[3 * i + 1];
    const double depth = 0.1 - y0;
    const double exact = -2000 * 9.81 * depth;
    const double syy = stress[6 * i + 1];
    num += (syy - exact) * (syy - exact);
    den += exact * exact;
    max_disp = std::max(max_disp, std::hypot(disp[3 * i], disp[3 * i + 1]));
    if (depth > 0.02) {
      rx.push_back(stress[6 * i] / syy);
      rz.push_back(stress[6 * i + 2] / syy);
    }
  }
  std::nth_element(rx.begin(), rx.begin() + rx.size() / 2, rx.end());
  std::nth_element(rz.begin(), rz.begin() + rz.size() / 2, rz.end());
  return {std::sqrt(num / den), rx[rx.size() / 2], rz[rz.size() / 2], max_disp};
}

void report(const char* label, double dp, const ColumnResult& r) {
  std::printf("[%s] dp = %g m (%d particles over the height): L2(sigma_yy) = %.3f %%, "
              "sigma_xx/sigma_yy = %.4f, sigma_zz/sigma_yy = %.4f, max displacement %.3g mm\n",
              label, dp, static_cast<int>(std::lround(0.1 / dp)), 100 * r.l2_syy, r.ratio_xx,
              r.ratio_zz, 1000 * r.max_disp);
}

}  // namespace

TEST(Geostatic, ElasticColumnKeepsItsStress) {
  // A cohesion of 1 GPa keeps the soil elastic; K0 = nu / (1 - nu), the elastic at-rest state.
  const std::string elastic = R"(E="1e6" nu="0.25" c="1e9" phi="30" k0="0.3333333333")";
  const ColumnResult c50 = run_column(0.002, elastic, 0.1);
  const ColumnResult c100 = run_column(0.001, elastic, 0.1);
  report("elastic", 0.002, c50);
  report("elastic", 0.001, c100);
  EXPECT_LE(c50.l2_syy, 0.01);
  EXPECT_LT(c100.l2_syy, c50.l2_syy);
  EXPECT_NEAR(c50.ratio_xx, 1.0 / 3.0, 0.01);
  EXPECT_NEAR(c50.ratio_zz, 1.0 / 3.0, 0.01);
}

TEST(Geostatic, DruckerPragerColumnWithJakyK0) {
  // Jaky K0 = 1 - sin(19.8 deg) = 0.661 lies inside the plane-strain cone: nothing yields.
  const std::string dp = R"(E="0.84e6" nu="0.3" c="0" phi="19.8" k0="jaky")";
  const ColumnResult c50 = run_column(0.002, dp, 0.1);
  const ColumnResult c100 = run_column(0.001, dp, 0.1);
  report("DP, Jaky K0", 0.002, c50);
  report("DP, Jaky K0", 0.001, c100);
  EXPECT_LE(c50.l2_syy, 0.01);
  EXPECT_LT(c100.l2_syy, c50.l2_syy);
  EXPECT_NEAR(c50.ratio_xx, 1 - std::sin(19.8 * M_PI / 180), 0.01);
}

TEST(Geostatic, DruckerPragerReturnsElasticK0ToTheCone) {
  const std::string dp = R"(E="0.84e6" nu="0.3" c="0" phi="19.8" k0="0.4285714286" damping="0.05" damping_until="1")";
  const ColumnResult c = run_column(0.002, dp, 0.3);
  report("DP, elastic K0 outside the cone, damped", 0.002, c);
  const double a = std::tan(19.8 * M_PI / 180) / std::sqrt(9 + 12 * std::pow(std::tan(19.8 * M_PI / 180), 2));
  const double cone_ratio = (1 / std::sqrt(3.0) - a) / (1 / std::sqrt(3.0) + 2 * a);
  EXPECT_NEAR(c.ratio_xx, cone_ratio, 0.02 * cone_ratio);
  EXPECT_LE(c.l2_syy, 0.01);
}

// Stress diffusion (Feng et al. 2021) with the lithostatic part removed leaves a geostatic
// state alone: without that removal it would diffuse the depth gradient of the stress itself.
TEST(Geostatic, StressDiffusionKeepsTheGeostaticState) {
  const std::string dp =
      R"(E="0.84e6" nu="0.3" c="0" phi="19.8" k0="jaky" stress_diffusion="0.1")";
  const ColumnResult c = run_column(0.002, dp, 0.1);
  report("DP, Jaky K0, stress diffusion 0.1", 0.002, c);
  EXPECT_LE(c.l2_syy, 0.01);
  EXPECT_NEAR(c.ratio_xx, 1 - std::sin(19.8 * M_PI / 180), 0.01);
}
