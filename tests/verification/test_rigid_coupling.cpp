// Rigid rocks in soil, through whole runs (gencase + run):
//   - free flight, 2D and 3D: the ballistic path and a constant spin, exact to round-off
//     (1e-12 relative), and the body particles where the body puts them;
//   - closed systems without gravity or walls: a rock in a fluid keeps the total linear and
//     angular momentum to round-off (every pair force is central there); a rock in soil keeps the
//     linear momentum to round-off; its angular momentum is printed, not asserted: the soil's
//     stress pair force (sigma_i + sigma_j) . grad W is not central, so SPH soil alone does not
//     conserve it (docs/validation.md, "Rigid rocks"); with the corrected gradient
//     (gradient_correction="bonet-lok", artificial stress off) it keeps both to round-off;
//   - a rock resting on a soil bed settles and does not drift (< 1 % dp over 1 s after settling);
//   - a rock buried in geostatic soil stays in place (< 1 % dp over 1 s);
//   - a rock dropped onto a soil bed penetrates, stops (|V| < 1 cm/s at the end), and no soil
//     particle centre is ever inside the rock.
// The soil is the study's (Table 7: rho 1800, E 15 MPa, nu 0.25, c 11 kPa, phi 19.8) unless the
// test says otherwise; the tolerances are those docs/validation.md lists ("Rigid rocks").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../unit/test_helpers.hpp"
#include "io/snapshot.hpp"

using namespace talus;

namespace {

constexpr double kG = 9.81;

// All snapshots of a run, in time order.
std::vector<SnapshotData> snapshots(const std::string& out) {
  std::vector<SnapshotData> s;
  for (const auto& f : list_snapshots(out)) s.push_back(read_snapshot(f));
  return s;
}

// Body b's field `name` (ncomp values) in a snapshot's /bodies state.
std::vector<double> body_field(const SnapshotData& s, const char* name, std::size_t b) {
  const FieldData& f = s.states.at("bodies").at(name);
  return std::vector<double>(f.v.begin() + b * f.ncomp, f.v.begin() + (b + 1) * f.ncomp);
}

using test::bodies_csv;

std::string case_2d(const std::string& name, const std::string& constants,
                    const std::string& materials, const std::string& geometry, const std::string& tail) {
  return "<?xml version=\"1.0\"?>\n<talus version=\"1\" name=\"" + name + "\" dim=\"2\">\n  <constants " +
         constants + "/>\n  <materials>\n" + materials + "  </materials>\n  <geometry>\n" + geometry +
         "  </geometry>\n" + tail + "</talus>\n";
}

const char* kStudySoil =
    R"(    <soil name="soil" rho="1800" E="15e6" nu="0.25" c="11000" phi="19.8" k0="jaky")";

}  // namespace

// A rock thrown with a spin, far from a small soil patch (which the run needs): x = x0 + V0 t +
// g t^2/2, theta = omega t at every snapshot, exact to round-off because the drift-kick-drift
// update is exact for a constant force (a first-order update x += dt V^{n+1}, as DualSPHysics',
// is off by g t dt / 2: 5.9e-4 m here, with dt = 0.15 ms).
TEST(RigidCoupling, FreeFlight2DIsExact) {
  const std::string xml = case_2d(
      "flight", R"(dp="0.05" hdp="1.5" cfl="0.2")",
      std::string(kStudySoil) + "/>\n    <wall name=\"floor\"/>\n    <rock name=\"granite\" rho=\"2650\"/>\n",
      R"(    <box material="floor" min="-0.2 -0.2" max="0.6 0"/>
    <box material="soil" min="0 0" max="0.4 0.2"/>
    <polygon material="granite" name="r1" points="2 1  2.4 1.05  2.3 1.4  2.05 1.3" vel="1.5 4" omega="-7"/>
)",
      R"(  <domain min="-1 -1" max="8 4"/>
  <execution tmax="0.8" tout="0.1"/>
)");
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str());
  const auto snaps = snapshots(dir.str());
  ASSERT_EQ(snaps.size(), 9u);
  const auto x0 = body_field(snaps[0], "x", 0);
  double worst = 0, worst_part = 0;
  for (const auto& s : snaps) {
    const double t = s.time;
    const auto x = body_field(s, "x", 0), v = body_field(s, "v", 0);
    const double th = body_field(s, "orientation", 0)[0], w = body_field(s, "omega", 0)[0];
    const double ex = x0[0] + 1.5 * t, ey = x0[1] + 4 * t - 0.5 * kG * t * t;
    worst = std::max({worst, std::abs(x[0] - ex) / 3, std::abs(x[1] - ey) / 3,
                      std::abs(v[0] - 1.5) / 4, std::abs(v[1] - (4 - kG * t)) / 4,
                      std::abs(th + 7 * t) / 7, std::abs(w + 7) / 7});
    // Every rock particle at X + R(theta) r0, r0 its offset at t = 0.
    const auto& r0 = snaps[0].groups.at("rock").fields.at("pos").v;
    const auto& rp = s.groups.at("rock").fields.at("pos").v;
    const auto& id0 = snaps[0].groups.at("rock").fields.at("id").v;
    const auto& id = s.groups.at("rock").fields.at("id").v;
    ASSERT_EQ(rp.size(), r0.size());
    for (std::size_t k = 0; k < id.size(); ++k) {
      const std::size_t k0 = std::find(id0.begin(), id0.end(), id[k]) - id0.begin();
      ASSERT_LT(k0, id0.size());
      const double ox = r0[3 * k0] - x0[0], oy = r0[3 * k0 + 1] - x0[1];
      const double px = x[0] + std::cos(th) * ox - std::sin(th) * oy;
      const double py = x[1] + std::sin(th) * ox + std::cos(th) * oy;
      worst_part = std::max({worst_part, std::abs(rp[3 * k] - px), std::abs(rp[3 * k + 1] - py)});
    }
  }
  std::printf("[free flight 2D] largest relative error %.2e, particle position error %.2e m\n", worst,
              worst_part);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_part, 1e-12);
}

// 3D: a 0.2 x 0.3 x 0.4 box spinning about its longest principal axis while it flies: the spin
// stays constant and the orientation turns by omega t about that axis, to round-off.
TEST(RigidCoupling, FreeFlight3DConstantSpinIsExact) {
  const std::string xml = R"(<?xml version="1.0"?>
<talus version="1" name="flight3" dim="3">
  <constants dp="0.05" hdp="1.5" cfl="0.2"/>
  <materials>
    <soil name="soil" rho="1800" E="15e6" nu="0.25" c="11000" phi="19.8" k0="jaky"/>
    <wall name="floor"/>
    <rock name="granite" rho="2650"/>
  </materials>
  <geometry>
    <box material="floor" min="-0.15 -0.15 -0.15" max="0.35 0.35 0"/>
    <box material="soil" min="0 0 0" max="0.2 0.2 0.1"/>
    <box material="granite" min="1 1 1" max="1.2 1.3 1.4" vel="1 -0.5 3" omega="0 0 5"/>
  </geometry>
  <domain min="-1 -1 -1" max="4 4 3"/>
  <execution tmax="0.5" tout="0.1"/>
</talus>
)";
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str());
  const auto snaps = snapshots(dir.str());
  ASSERT_EQ(snaps.size(), 6u);
  double worst = 0;
  for (const auto& s : snaps) {
    const double t = s.time;
    const auto x = body_field(s, "x", 0), w = body_field(s, "omega", 0);
    const auto q = body_field(s, "orientation", 0);
    const double e[3] = {1.1 + t, 1.15 - 0.5 * t, 1.2 + 3 * t - 0.5 * kG * t * t};
    for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(x[a] - e[a]) / 3);
    worst = std::max({worst, std::abs(w[0]) / 5, std::abs(w[1]) / 5, std::abs(w[2] - 5) / 5});
    // q = rotation by 5 t about z: (cos(5t/2), 0, 0, sin(5t/2)), up to sign.
    const double sgn = q[0] * std::cos(2.5 * t) + q[3] * std::sin(2.5 * t) >= 0 ? 1 : -1;
    worst = std::max({worst, std::abs(sgn * q[0] - std::cos(2.5 * t)), std::abs(q[1]), std::abs(q[2]),
                      std::abs(sgn * q[3] - std::sin(2.5 * t))});
  }
  std::printf("[free flight 3D] largest relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

namespace {

struct Momentum {
  double px = 0, py = 0, lz = 0, scale = 0;  // scale: sum m |v| (for the relative error)
};

// Total linear and angular momentum (about the origin) of the continuum and the bodies.
Momentum momentum(const SnapshotData& s, const std::string& group, const std::string& out) {
  Momentum m;
  const auto& g = s.groups.at(group);
  const auto &x = g.fields.at("pos").v, &v = g.fields.at("vel").v, &ms = g.fields.at("mass").v;
  for (std::size_t i = 0; i < g.n; ++i) {
    m.px += ms[i] * v[3 * i];
    m.py += ms[i] * v[3 * i + 1];
    m.lz += ms[i] * (x[3 * i] * v[3 * i + 1] - x[3 * i + 1] * v[3 * i]);
    m.scale += ms[i] * std::hypot(v[3 * i], v[3 * i + 1]);
  }
  const LoadedCase lc = read_case(out);
  for (std::size_t b = 0; b < lc.parts.bodies.size(); ++b) {
    const double M = lc.parts.bodies[b].mass, I = lc.parts.bodies[b].inertia(2, 2);
    const auto X = body_field(s, "x", b), V = body_field(s, "v", b);
    const double w = body_field(s, "omega", b)[0];
    m.px += M * V[0];
    m.py += M * V[1];
    m.lz += M * (X[0] * V[1] - X[1] * V[0]) + I * w;
    m.scale += M * std::hypot(V[0], V[1]);
  }
  return m;
}

// A 1 m block of `continuum` at rest around a spinning, moving quadrilateral rock, no gravity,
// no walls: the rock stirs the block.
std::string closed_case(const std::string& continuum) {
  return case_2d("closed", R"(dp="0.05" hdp="1.5" cfl="0.2" gravity="0 0")",
                 "    " + continuum + "\n    <rock name=\"granite\" rho=\"2650\"/>\n",
                 R"(    <box material="body" min="0 0" max="1 1"/>
    <polygon material="granite" points="0.3 0.35  0.65 0.3  0.6 0.7  0.35 0.6" vel="0.5 0.2" omega="2"/>
)",
                 R"(  <domain min="-1 -1" max="2 2"/>
  <execution tmax="0.3" tout="0.05"/>
)");
}

// Largest change of P and L over the run, relative to the momentum scale (the largest sum m|v|
// and that times the block size, 1 m).
std::pair<double, double> momentum_drift(const std::string& continuum, const std::string& group) {
  test::ScratchDir dir;
  test::gencase_and_run(closed_case(continuum), dir.str());
  const auto snaps = snapshots(dir.str());
  const Momentum m0 = momentum(snaps.front(), group, dir.str());
  double scale = 0, dp = 0, dl = 0;
  for (const auto& s : snaps) scale = std::max(scale, momentum(s, group, dir.str()).scale);
  for (const auto& s : snaps) {
    const Momentum m = momentum(s, group, dir.str());
    dp = std::max({dp, std::abs(m.px - m0.px) / scale, std::abs(m.py - m0.py) / scale});
    dl = std::max(dl, std::abs(m.lz - m0.lz) / (scale * 1.0));
  }
  return {dp, dl};
}

}  // namespace

TEST(RigidCoupling, RockInFluidConservesLinearAndAngularMomentum) {
  const auto [dp, dl] =
      momentum_drift(R"(<fluid name="body" rho0="1000" c0="10"/>)", "fluid");
  std::printf("[rock in fluid, closed] |dP| / sum m|v| = %.2e, |dL| / (sum m|v| 1 m) = %.2e\n", dp, dl);
  EXPECT_LT(dp, 1e-13);
  EXPECT_LT(dl, 1e-13);
}

TEST(RigidCoupling, RockInSoilConservesLinearMomentum) {
  const auto [dp, dl] = momentum_drift(
      R"(<soil name="body" rho="1800" E="1e6" nu="0.3" c="2000" phi="30" k0="none"/>)", "soil");
  std::printf("[rock in soil, closed] |dP| / sum m|v| = %.2e; angular momentum (not asserted, "
              "non-central stress pair forces) |dL| / (sum m|v| 1 m) = %.2e\n", dp, dl);
  EXPECT_LT(dp, 1e-13);
}

// With the corrected gradient (gradient_correction="bonet-lok") the soil's stress pair forces
// conserve angular momentum too, and the closed system keeps both to round-off. Artificial
// stress is off here: its pair term f^n (R_i + R_j) grad W is weighted by f^n and is not made
// conservative by the correction (docs/case-format.md, gradient_correction).
TEST(RigidCoupling, RockInSoilWithCorrectedGradientConservesAngularMomentum) {
  const auto [dp0, dl0] = momentum_drift(
      R"(<soil name="body" rho="1800" E="1e6" nu="0.3" c="2000" phi="30" k0="none" art_stress="0"/>)",
      "soil");
  const auto [dp, dl] = momentum_drift(
      R"(<soil name="body" rho="1800" E="1e6" nu="0.3" c="2000" phi="30" k0="none" art_stress="0" gradient_correction="bonet-lok"/>)",
      "soil");
  std::printf("[rock in soil, closed, no artificial stress] uncorrected |dL| / (sum m|v| 1 m) = %.2e; "
              "Bonet-Lok: |dP| / sum m|v| = %.2e, |dL| / (sum m|v| 1 m) = %.2e\n", dl0, dp, dl);
  EXPECT_LT(dp, 1e-13);
  EXPECT_LT(dl, 1e-13);
}

namespace {

// Largest distance of body 0's centre from where it was at t_from, over [t_from, end], from
// bodies.csv (12 digits).
double drift_after(const std::string& out, double t_from) {
  const auto rows = bodies_csv(out);
  const std::vector<double>* ref = nullptr;
  double d = 0;
  for (const auto& r : rows) {
    if (r[1] != 0 || r[0] < t_from - 1e-9) continue;
    if (!ref) ref = &r;
    d = std::max(d, std::hypot(r[2] - (*ref)[2], r[3] - (*ref)[3]));
  }
  return d;
}

// The study's soil (with `soil_extra` attributes) `top` m deep in a 1.2 m wide open tank at
// dp 0.04, and a granite (rho 2650) box rock from rock_min to rock_max; bodies.csv every 0.01 s.
std::string rock_in_tank_case(const std::string& name, const std::string& soil_extra, double top,
                              const std::string& rock_min, const std::string& rock_max, double tmax) {
  return case_2d(name, R"(dp="0.04" hdp="1.5" cfl="0.2")",
                 std::string(kStudySoil) + soil_extra +
                     "/>\n    <wall name=\"tank\"/>\n    <rock name=\"granite\" rho=\"2650\"/>\n",
                 "    <box material=\"tank\" min=\"0 0\" max=\"1.2 0.8\" fill=\"shell\" layers=\"3\" open=\"top\"/>\n"
                 "    <box material=\"soil\" min=\"0 0\" max=\"1.2 " + std::to_string(top) + "\"/>\n"
                 "    <box material=\"granite\" min=\"" + rock_min + "\" max=\"" + rock_max + "\"/>\n",
                 "  <execution tmax=\"" + std::to_string(tmax) + "\" tout=\"0.5\"/>\n  <output bodies_every=\"0.01\"/>\n");
}

}  // namespace

// A 0.2 m rock (rho 2650) set on a 0.4 m soil bed, off centre: it settles under the Bui-Fukagawa
// damping of the first second, then moves less than 1 % dp over the next second, undamped.
TEST(RigidCoupling, RockOnSoilBedSettlesAndDoesNotDrift) {
  const double dp = 0.04;
  const std::string xml = rock_in_tank_case("bed", " damping=\"0.05\" damping_until=\"1\"", 0.4,
                                            "0.36 0.4", "0.56 0.6", 2);
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str());
  const auto rows = bodies_csv(dir.str());
  const double settle = rows.back()[3] - rows.front()[3];
  const double d = drift_after(dir.str(), 1.0);
  std::printf("[rock on bed] settlement %.3e m; drift over 1-2 s %.3e m = %.4f %% dp\n", settle, d,
              100 * d / dp);
  EXPECT_LT(settle, 0);  // it does load the bed
  EXPECT_LT(d, 0.01 * dp);
}

// A 0.2 m rock (rho 2650, heavier than the soil) 0.2 m deep in a geostatic (K0) soil layer,
// no damping: it moves less than 1 % dp over 1 s.
TEST(RigidCoupling, BuriedRockStaysInPlace) {
  const double dp = 0.04;
  const std::string xml = rock_in_tank_case("buried", "", 0.6, "0.36 0.2", "0.56 0.4", 1);
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str());
  const double d = drift_after(dir.str(), 0.0);
  std::printf("[buried rock] largest displacement over 1 s %.3e m = %.4f %% dp\n", d, 100 * d / dp);
  EXPECT_LT(d, 0.01 * dp);
}

// A 0.2 m rock (rho 2650) hits a loose cohesionless bed (c = 0, phi = 30, E = 5 MPa) at 3 m/s:
// it penetrates (its base ends below the bed surface by more than half a dp), stops (|V| < 1
// cm/s at the end), and at no snapshot is a soil particle centre inside the rock.
TEST(RigidCoupling, DroppedRockPenetratesAndStops) {
  const double dp = 0.025, half = 0.1, surface = 0.4;
  const std::string xml = case_2d(
      "drop", R"(dp="0.025" hdp="1.5" cfl="0.2")",
      R"(    <soil name="soil" rho="1800" E="5e6" nu="0.3" c="0" phi="30" k0="jaky"/>
    <wall name="tank"/>
    <rock name="granite" rho="2650"/>
)",
      R"(    <box material="tank" min="0 0" max="1.2 1.0" fill="shell" layers="3" open="top"/>
    <box material="soil" min="0 0" max="1.2 0.4"/>
    <box material="granite" min="0.45 0.425" max="0.65 0.625" vel="0 -3"/>
)",
      R"(  <execution tmax="1" tout="0.01"/>
)");
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str());
  const auto snaps = snapshots(dir.str());
  std::size_t inside = 0;
  double deepest = 0;  // how far the rock's lowest corner went below the bed surface
  for (const auto& s : snaps) {
    const auto X = body_field(s, "x", 0);
    const double th = body_field(s, "orientation", 0)[0], c = std::cos(th), sn = std::sin(th);
    double low = 1e9;
    for (int cx : {-1, 1})
      for (int cy : {-1, 1}) low = std::min(low, X[1] + sn * cx * half + c * cy * half);
    deepest = std::max(deepest, surface - low);
    const auto& x = s.groups.at("soil").fields.at("pos").v;
    for (std::size_t i = 0; i < x.size() / 3; ++i) {
      const double dx = x[3 * i] - X[0], dy = x[3 * i + 1] - X[1];
      const double bx = c * dx + sn * dy, by = -sn * dx + c * dy;  // body frame
      if (std::abs(bx) < half && std::abs(by) < half) ++inside;
    }
  }
  const auto v = body_field(snaps.back(), "v", 0);
  const double speed = std::hypot(v[0], v[1]);
  std::printf("[dropped rock] deepest corner %.4f m below the surface (%.2f dp), final |V| %.2e m/s, "
              "soil particles inside the rock over %zu snapshots: %zu\n",
              deepest, deepest / dp, speed, snaps.size(), inside);
  EXPECT_GT(deepest, 0.5 * dp);
  EXPECT_LT(speed, 0.01);
  EXPECT_EQ(inside, 0u);
}

// xml_cases/TEMPLATE.xml (every element and attribute of the format, a wooden block in the
// collapsing water column among them) generates and runs; bodies.csv has the block's rows from
// t = 0 to the end, and the block moves with the water (it is carried down as the column falls).
TEST(RigidCoupling, TemplateCaseRunsWithItsBlock) {
  std::ifstream in(std::string(TALUS_SOURCE_DIR) + "/xml_cases/TEMPLATE.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  test::ScratchDir dir;
  test::gencase_and_run(ss.str(), dir.str(), 0.1);
  const auto rows = bodies_csv(dir.str());
  ASSERT_GE(rows.size(), 10u);  // bodies_every = 0.01 s
  EXPECT_EQ(rows.front()[0], 0.0);
  EXPECT_NEAR(rows.back()[0], 0.1, 1e-12);
  const double dy = rows.back()[3] - rows.front()[3];
  std::printf("[TEMPLATE] block centre moved %.4f m vertically over %.2f s\n", dy, rows.back()[0]);
  EXPECT_LT(dy, 0);
}

// Archimedes: a 0.1 m square block of density 600 released at rest with half its height in a
// still water tank (hydrostatic start) bobs and settles at a draft of 0.6 x 0.1 m, where its
// weight equals the weight of the water it displaces. Tolerance: a quarter dp on the draft
// (the wall surface of the Adami boundary sits dp/2 outside the block's last particle layer,
// so an error of that order is the resolution's).
TEST(RigidCoupling, FloatingBlockSettlesAtArchimedesDraft) {
  const double dp = 0.02, H = 0.1, rho_b = 600;
  const std::string xml = case_2d(
      "float", R"(dp="0.02" hdp="1.5" cfl="0.2")",
      R"(    <fluid name="water" rho0="1000" coefsound="20" visco="0.1" init="hydrostatic"/>
    <wall name="tank"/>
    <rock name="wood" rho="600"/>
)",
      R"(    <box material="tank" min="0 0" max="0.6 0.5" fill="shell" layers="3" open="top"/>
    <box material="water" min="0 0" max="0.6 0.3"/>
    <box material="wood" min="0.26 0.26" max="0.36 0.36"/>
)",
      R"(  <domain min="-0.1 -0.1" max="0.7 0.8"/>
  <execution tmax="3" tout="0.5"/>
  <output bodies_every="0.01"/>
)");
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str());
  const auto rows = bodies_csv(dir.str());
  double sum = 0;
  int n = 0;
  for (const auto& r : rows)
    if (r[0] >= 2.0) sum += r[3], ++n;
  const double yc = sum / n;
  // The water keeps its area A_w (its particles x dp^2; the block's fill took the water where
  // it overlapped), so the level is L = (A_w + H d) / W with d the draft; the block's base is
  // at yc - H/2 = L - d, hence d = (A_w / W - yc + H/2) / (1 - H/W).
  const LoadedCase lc = read_case(dir.str());
  std::size_t nw = 0;
  for (std::size_t i = 0; i < lc.parts.size(); ++i) nw += lc.def.materials[lc.parts.mat[i]].tag == "fluid";
  const double W = 0.6, Aw = nw * dp * dp;
  const double draft_sph = (Aw / W - yc + H / 2) / (1 - H / W);
  const double expect = rho_b / 1000 * H;
  std::printf("[floating block] mean centre over 2-3 s %.4f m: draft %.4f m (Archimedes %.4f m), "
              "%.2f dp off\n",
              yc, draft_sph, expect, (draft_sph - expect) / dp);
  EXPECT_NEAR(draft_sph, expect, 0.25 * dp);
}
