// Several soil materials in one case (verification): a column of two layers starts from the
// weight of the layers above and keeps it, each layer at its own K0; and a soil split into two
// materials with the same parameters moves as the one material does, to round-off (a pair of
// particles of two materials couples them as one material's pair would).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "../unit/test_helpers.hpp"
#include "io/snapshot.hpp"

using namespace talus;

namespace {

// A column 0.1 m high, 0.02 m wide between free-slip walls on a no-slip floor: `lower` up to
// y = 0.05 m, `upper` above (each the attributes of a <soil> after its name).
std::string column(double dp, const std::string& lower, const std::string& upper, double tmax) {
  char xml[2048];
  std::snprintf(xml, sizeof xml, R"(<?xml version="1.0"?>
<talus version="1" name="layers" dim="2">
  <constants dp="%g" hdp="1.5"/>
  <materials>
    <soil name="lower" %s/>
    <soil name="upper" %s/>
    <wall name="side" slip="freeslip"/>
    <wall name="floor" slip="noslip"/>
  </materials>
  <geometry>
    <box material="side" min="0 0" max="0.02 0.12" fill="shell" layers="3" open="top"/>
    <box material="floor" min="-0.01 -0.01" max="0.03 0"/>
    <box material="lower" min="0 0" max="0.02 0.05"/>
    <box material="upper" min="0 0.05" max="0.02 0.1"/>
  </geometry>
  <execution tmax="%g" tout="%g"/>
</talus>
)", dp, lower.c_str(), upper.c_str(), tmax, tmax);
  return xml;
}

SnapshotData last_snapshot(const std::string& dir) { return read_snapshot(list_snapshots(dir).back()); }

}  // namespace

TEST(LayeredSoil, TwoLayerColumnKeepsTheWeightOfTheLayersAbove) {
  // Elastic layers (c = 1 GPa) of 1600 kg/m^3 over 2200 kg/m^3, K0 0.5 and 0.3: sigma_yy =
  // -g (1600 min(d, 0.05) + 2200 max(d - 0.05, 0)) at depth d, sigma_xx = K0 sigma_yy per layer.
  const double dp = 0.002, tol = 0.01;
  test::ScratchDir dir;
  test::gencase_and_run(column(dp, R"(rho="2200" E="1e6" nu="0.25" c="1e9" phi="30" k0="0.3")",
                               R"(rho="1600" E="1e6" nu="0.25" c="1e9" phi="30" k0="0.5")", 0.1),
                        dir.str());
  const SnapshotData s = last_snapshot(dir.str());
  const GroupData& g = s.groups.at("soil");
  const auto& pos = g.fields.at("pos").v;
  const auto& disp = g.fields.at("disp").v;
  const auto& stress = g.fields.at("stress").v;
  double num = 0, den = 0;
  std::map<int, std::vector<double>> ratio;  // 0 lower, 1 upper, away from the interface
  for (std::size_t i = 0; i < g.n; ++i) {
    const double y0 = pos[3 * i + 1] - disp[3 * i + 1], d = 0.1 - y0;
    const double exact = -9.81 * (1600 * std::min(d, 0.05) + 2200 * std::max(d - 0.05, 0.0));
    const double syy = stress[6 * i + 1];
    num += (syy - exact) * (syy - exact);
    den += exact * exact;
    if (std::abs(y0 - 0.05) > 0.01 && d > 0.01) ratio[y0 > 0.05].push_back(stress[6 * i] / syy);
  }
  const double l2 = std::sqrt(num / den);
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double k_lo = median(ratio[0]), k_up = median(ratio[1]);
  std::printf("[layers] dp %g m at 0.1 s: L2(sigma_yy) %.3f %%, sigma_xx/sigma_yy %.4f (lower, K0 0.3), "
              "%.4f (upper, K0 0.5)\n", dp, 100 * l2, k_lo, k_up);
  EXPECT_LE(l2, tol);
  EXPECT_NEAR(k_lo, 0.3, 0.01);
  EXPECT_NEAR(k_up, 0.5, 0.01);
}

TEST(LayeredSoil, IdenticalMaterialsMoveAsOne) {
  // A column of frictional soil collapses sideways (its right wall is absent): once as one
  // material (the single-material loop), once as two identical ones split at mid-height (the
  // loop that mixes two materials' coefficients per pair). Only the geostatic start's
  // arithmetic differs (the weight summed layer by layer), so the runs agree to round-off.
  auto collapse = [](bool two) {
    const char* soil = R"(rho="2000" E="1e6" nu="0.3" c="0" phi="25" cone="plane-strain-flow" hourglass="0.05")";
    char xml[2048];
    std::snprintf(xml, sizeof xml, R"(<?xml version="1.0"?>
<talus version="1" name="collapse" dim="2">
  <constants dp="0.004" hdp="1.5"/>
  <materials>
    <soil name="a" %s/>%s
    <wall name="wall" slip="noslip"/>
  </materials>
  <geometry>
    <box material="wall" min="0 0" max="0.3 0.12" fill="shell" layers="3" open="top,right"/>
    <box material="a" min="0 0" max="0.06 %s"/>
    %s
  </geometry>
  <execution tmax="0.06" tout="0.06"/>
</talus>
)", soil, two ? (std::string("\n    <soil name=\"b\" ") + soil + "/>").c_str() : "", two ? "0.05" : "0.1",
                  two ? R"(<box material="b" min="0 0.05" max="0.06 0.1"/>)" : "");
    return std::string(xml);
  };
  test::ScratchDir one, two;
  test::gencase_and_run(collapse(false), one.str());
  test::gencase_and_run(collapse(true), two.str());
  const SnapshotData a = last_snapshot(one.str()), b = last_snapshot(two.str());
  const GroupData& ga = a.groups.at("soil");
  const GroupData& gb = b.groups.at("soil");
  ASSERT_EQ(ga.n, gb.n);
  ASSERT_EQ(a.step, b.step);
  // Match particles by id (the sort by cell may order them alike, but need not).
  std::map<double, std::size_t> by_id;
  for (std::size_t i = 0; i < gb.n; ++i) by_id[gb.fields.at("id").v[i]] = i;
  double dx = 0, ds = 0, smax = 0, moved = 0;
  for (std::size_t i = 0; i < ga.n; ++i) {
    const std::size_t j = by_id.at(ga.fields.at("id").v[i]);
    for (int c = 0; c < 2; ++c) {
      dx = std::max(dx, std::abs(ga.fields.at("pos").v[3 * i + c] - gb.fields.at("pos").v[3 * j + c]));
      moved = std::max(moved, std::abs(ga.fields.at("disp").v[3 * i + c]));
    }
    for (int c = 0; c < 6; ++c) {
      ds = std::max(ds, std::abs(ga.fields.at("stress").v[6 * i + c] - gb.fields.at("stress").v[6 * j + c]));
      smax = std::max(smax, std::abs(ga.fields.at("stress").v[6 * i + c]));
    }
  }
  std::printf("[identical layers] %zu particles, %ld steps, moved up to %.3g mm: max |dx| %.3g m, "
              "max |dsigma| %.3g Pa of %.3g Pa\n", ga.n, a.step, 1000 * moved, dx, ds, smax);
  EXPECT_GT(moved, 0.002);  // it did collapse
  EXPECT_LT(dx, 1e-9);
  EXPECT_LT(ds, 1e-7 * smax);
}
