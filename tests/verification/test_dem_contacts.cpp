// DEM contacts between rocks and with walls, through whole runs.
// The rocks are the study's (E 50 GPa, nu 0.25); every contact is stiff, so every run below
// goes through the sub-stepping. Each case needs a continuum to run: a small closed tank of
// water far from the rocks, which takes no part.
//   - normal impact on a wall: rebound ratio within 2 % of e, for e = 0.9 and 0.5;
//   - a rock on a wall under gravity tilted by theta (a flat wall: an inclined wall of
//     particles would be a staircase) sticks below atan(mu) and slides above it with an
//     acceleration within 2 % of g (sin theta - mu cos theta);
//   - a rock sliding on a flat wall does not rattle (its height and angle stay within 1e-3 dp
//     and 1e-4 rad) and stops within 2 % of v0^2 / (2 mu g);
//   - a stack of 3 rocks at rest stays at rest for 5 s (drift < 1 % dp);
//   - a two-body collision conserves linear and angular momentum to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "../unit/test_helpers.hpp"
#include "io/snapshot.hpp"

using namespace talus;

namespace {

constexpr double kG = 9.81, kDp = 0.04;

// bodies.csv rows by body: time and the numeric columns after the name.
struct Track {
  std::vector<double> t, x, y, angle, vx, vy, omega;
};
std::vector<Track> tracks(const std::string& out) {
  std::ifstream in(out + "/bodies.csv");
  std::string line;
  std::getline(in, line);
  std::vector<Track> tr;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<std::string> f;
    for (std::string v; std::getline(ls, v, ',');) f.push_back(v);
    const std::size_t b = std::stoul(f[1]);
    if (tr.size() <= b) tr.resize(b + 1);
    Track& T = tr[b];
    T.t.push_back(std::stod(f[0]));
    T.x.push_back(std::stod(f[3]));
    T.y.push_back(std::stod(f[4]));
    T.angle.push_back(std::stod(f[5]));
    T.vx.push_back(std::stod(f[6]));
    T.vy.push_back(std::stod(f[7]));
    T.omega.push_back(std::stod(f[8]));
  }
  return tr;
}

// Kinetic + potential energy of all the rocks at sample k (J/m).
double total_energy(const LoadedCase& lc, const std::vector<Track>& tr, std::size_t k) {
  double e = 0;
  for (std::size_t b = 0; b < tr.size(); ++b) {
    const double M = lc.parts.bodies[b].mass, I = lc.parts.bodies[b].inertia(2, 2);
    const Track& T = tr[b];
    e += 0.5 * M * (T.vx[k] * T.vx[k] + T.vy[k] * T.vy[k]) + 0.5 * I * T.omega[k] * T.omega[k] + M * kG * T.y[k];
  }
  return e;
}

// A floor (wall, 3 layers, top at y = 0) from x = -0.5 to 3, the rocks given, and the idle
// water tank at x = 5.
std::string dem_case(const std::string& gravity, const std::string& rock_attrs, const std::string& rocks,
                     double tmax, double every) {
  char buf[4096];
  std::snprintf(buf, sizeof buf, R"(<?xml version="1.0"?>
<talus version="1" name="dem" dim="2">
  <constants dp="0.04" hdp="1.5" cfl="0.2" gravity="%s"/>
  <materials>
    <fluid name="water" rho0="1000" c0="30" init="rest"/>
    <wall name="floor"/>
    <wall name="tank"/>
    <rock name="granite" rho="2650" E="50e9" nu="0.25" %s/>
  </materials>
  <geometry>
    <box material="floor" min="-0.5 -0.12" max="3 0"/>
    <box material="tank" min="5 0" max="5.24 0.24" fill="shell" layers="3"/>
    <box material="water" min="5 0" max="5.24 0.24"/>
%s  </geometry>
  <domain min="-1 -1" max="6 3"/>
  <execution tmax="%g" tout="%g"/>
  <output bodies_every="%g"/>
</talus>
)",
                gravity.c_str(), rock_attrs.c_str(), rocks.c_str(), tmax, tmax, every);
  return buf;
}

}  // namespace

// A 0.2 m square falling flat at 1 m/s onto the floor, no gravity: after the contact it moves
// up at e m/s. The contact lasts about 0.15 ms (30 sub-steps or more); the run 5 ms.
TEST(DemContacts, NormalImpactReboundsWithTheRestitution) {
  for (double e : {0.9, 0.5}) {
    char rocks[256];
    std::snprintf(rocks, sizeof rocks,
                  "    <box material=\"granite\" min=\"0.36 0.001\" max=\"0.56 0.201\" vel=\"0 -1\"/>\n");
    char attrs[64];
    std::snprintf(attrs, sizeof attrs, "restitution=\"%g\" friction=\"0.65\"", e);
    test::ScratchDir dir;
    test::gencase_and_run(dem_case("0 0", attrs, rocks, 0.005, 1e-5), dir.str());
    const Track T = tracks(dir.str())[0];
    const double ratio = T.vy.back() / -T.vy.front();
    double t_in = -1, t_out = -1;  // first and last sample with the rock decelerating
    for (std::size_t k = 1; k < T.t.size(); ++k)
      if (T.vy[k] != T.vy[k - 1]) {
        if (t_in < 0) t_in = T.t[k - 1];
        t_out = T.t[k];
      }
    std::printf("[impact] e = %.2f: rebound ratio %.5f (%.3f %% off), contact %.3g ms, vx %.2e, omega %.2e\n", e,
                ratio, 100 * (ratio / e - 1), 1e3 * (t_out - t_in), T.vx.back(), T.omega.back());
    EXPECT_NEAR(ratio, e, 0.02 * e);
    EXPECT_LT(std::abs(T.vx.back()), 1e-9);  // a flat, centred impact: no sideways motion or spin
    EXPECT_LT(std::abs(T.omega.back()), 1e-6);
  }
}

namespace {

// A 0.2 m square resting on the floor under gravity tilted by theta (mu = 0.65, the study's
// kinetic friction: atan mu = 33.0 deg), 1 s: its displacement along the floor.
Track on_tilted_floor(double theta_deg) {
  const double th = theta_deg * M_PI / 180;
  char g[64];
  std::snprintf(g, sizeof g, "%.12g %.12g", kG * std::sin(th), -kG * std::cos(th));
  test::ScratchDir dir;
  test::gencase_and_run(dem_case(g, "restitution=\"0.5\" friction=\"0.65\"",
                                 "    <box material=\"granite\" min=\"0.36 0\" max=\"0.56 0.2\"/>\n", 1.0, 0.005),
                        dir.str());
  return tracks(dir.str())[0];
}

}  // namespace

TEST(DemContacts, RockOnTiltedWallSticksBelowAtanMu) {
  const Track T = on_tilted_floor(30);
  double d = 0;
  for (std::size_t k = 0; k < T.t.size(); ++k) d = std::max(d, std::hypot(T.x[k] - T.x[0], T.y[k] - T.y[0]));
  std::printf("[tilted 30 deg, mu 0.65] largest displacement over 1 s %.3e m = %.2e dp\n", d, d / kDp);
  EXPECT_LT(d, 0.01 * kDp);
}

TEST(DemContacts, RockOnTiltedWallSlidesAboveAtanMu) {
  const double th = 40 * M_PI / 180, mu = 0.65;
  const double a_exact = kG * (std::sin(th) - mu * std::cos(th));
  const Track T = on_tilted_floor(40);
  // Least-squares slope of vx over 0.1 - 1 s.
  double st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  for (std::size_t k = 0; k < T.t.size(); ++k)
    if (T.t[k] >= 0.1) st += T.t[k], sv += T.vx[k], stt += T.t[k] * T.t[k], stv += T.t[k] * T.vx[k], ++n;
  const double a = (n * stv - st * sv) / (n * stt - st * st);
  std::printf("[tilted 40 deg, mu 0.65] acceleration %.5f m/s^2, g (sin - mu cos) = %.5f (%.3f %% off); "
              "travel %.4f m\n",
              a, a_exact, 100 * (a / a_exact - 1), T.x.back() - T.x.front());
  EXPECT_NEAR(a, a_exact, 0.02 * a_exact);
}

// A 0.21 m wide rock (not a whole number of wall spacings: the count of wall points under it
// changes as it slides) launched along the floor at 2 m/s with mu = 0.3.
TEST(DemContacts, SlidingOnAFlatWallDoesNotRattleAndStopsAtTheCoulombDistance) {
  const double mu = 0.3, v0 = 2;
  test::ScratchDir dir;
  test::gencase_and_run(dem_case("0 -9.81", "restitution=\"0.5\" friction=\"0.3\"",
                                 "    <box material=\"granite\" min=\"0.2 0\" max=\"0.41 0.2\" vel=\"2 0\"/>\n", 1.0,
                                 0.002),
                        dir.str());
  const Track T = tracks(dir.str())[0];
  double dy = 0, dth = 0;
  for (std::size_t k = 0; k < T.t.size(); ++k) {
    dy = std::max(dy, std::abs(T.y[k] - T.y[0]));
    dth = std::max(dth, std::abs(T.angle[k]));
  }
  const double s = T.x.back() - T.x.front(), s_exact = v0 * v0 / (2 * mu * kG);
  std::printf("[sliding] stops after %.4f m (v0^2 / 2 mu g = %.4f m, %.3f %% off), final vx %.2e; height "
              "varies by %.2e m = %.2e dp, angle by %.2e rad\n",
              s, s_exact, 100 * (s / s_exact - 1), T.vx.back(), dy, dy / kDp, dth);
  EXPECT_NEAR(s, s_exact, 0.02 * s_exact);
  EXPECT_LT(std::abs(T.vx.back()), 1e-3);
  EXPECT_LT(dy, 1e-3 * kDp);
  EXPECT_LT(dth, 1e-4);
}

// Three 0.2 m rocks stacked on the floor, the upper two shifted by 2 cm and -1 cm (a stable
// stack that loads the contacts off-centre), 5 s: every rock moves less than 1 % dp.
TEST(DemContacts, StackOfThreeStaysAtRest) {
  test::ScratchDir dir;
  test::gencase_and_run(dem_case("0 -9.81", "restitution=\"0.5\" friction=\"0.65\"",
                                 R"(    <box material="granite" min="0.4 0" max="0.6 0.2"/>
    <box material="granite" min="0.42 0.2" max="0.62 0.4"/>
    <box material="granite" min="0.41 0.4" max="0.61 0.6"/>
)",
                                 5.0, 0.01),
                        dir.str());
  const auto tr = tracks(dir.str());
  ASSERT_EQ(tr.size(), 3u);
  double worst = 0;
  for (const Track& T : tr)
    for (std::size_t k = 0; k < T.t.size(); ++k)
      worst = std::max(worst, std::hypot(T.x[k] - T.x[0], T.y[k] - T.y[0]) + 0.1 * std::abs(T.angle[k]));
  std::printf("[stack of 3] largest drift over 5 s (centre + 0.1 m x angle) %.3e m = %.2e dp\n", worst,
              worst / kDp);
  EXPECT_LT(worst, 0.01 * kDp);
}

// Two rocks of different size and density collide off-centre with spin, no gravity: friction
// and the off-centre normal force turn them. Linear and angular momentum (about the origin)
// before and after, to round-off.
TEST(DemContacts, TwoBodyCollisionConservesMomentum) {
  test::ScratchDir dir;
  const std::string xml = dem_case("0 0", "restitution=\"0.7\" friction=\"0.5\"",
                                   R"(    <box material="granite" min="0.5 1" max="0.7 1.2" vel="2 0.3" omega="1"/>
    <polygon material="granite" points="1.0 1.08  1.3 1.1  1.25 1.4  1.02 1.35" vel="-1 0" omega="-2"/>
)",
                                   0.3, 0.001);
  test::gencase_and_run(xml, dir.str());
  const LoadedCase lc = read_case(dir.str());
  const auto snaps = list_snapshots(dir.str());
  auto momentum = [&](const SnapshotData& s, double& px, double& py, double& lz, double& scale) {
    px = py = lz = scale = 0;
    const auto& st = s.states.at("bodies");
    for (std::size_t b = 0; b < 2; ++b) {
      const double M = lc.parts.bodies[b].mass, I = lc.parts.bodies[b].inertia(2, 2);
      const double* X = &st.at("x").v[3 * b];
      const double* V = &st.at("v").v[3 * b];
      const double w = st.at("omega").v[b];
      px += M * V[0];
      py += M * V[1];
      lz += M * (X[0] * V[1] - X[1] * V[0]) + I * w;
      scale += M * std::hypot(V[0], V[1]);
    }
  };
  double p0x, p0y, l0, s0, p1x, p1y, l1, s1;
  momentum(read_snapshot(snaps.front()), p0x, p0y, l0, s0);
  momentum(read_snapshot(snaps.back()), p1x, p1y, l1, s1);
  const auto tr = tracks(dir.str());
  const bool hit = std::abs(tr[0].vx.back() - 2) > 0.1;
  const double dp_rel = std::hypot(p1x - p0x, p1y - p0y) / s0, dl_rel = std::abs(l1 - l0) / (s0 * 1.0);
  std::printf("[collision] velocities after: (%.4f, %.4f) and (%.4f, %.4f) m/s, spins %.4f and %.4f rad/s; "
              "|dP| / sum M|V| = %.2e, |dL| / (sum M|V| 1 m) = %.2e\n",
              tr[0].vx.back(), tr[0].vy.back(), tr[1].vx.back(), tr[1].vy.back(), tr[0].omega.back(),
              tr[1].omega.back(), dp_rel, dl_rel);
  EXPECT_TRUE(hit) << "the rocks must have collided";
  EXPECT_LT(dp_rel, 1e-12);
  EXPECT_LT(dl_rel, 1e-12);
}

// No energy from nowhere, no ejected rock: a spinning disc and a square thrown at 6 m/s into
// the corner of an open box 2.88 m wide (E 50 GPa, e = 0.9, mu 0.65), 2 s. The rocks' total
// mechanical energy (kinetic + potential) never rises more than 0.1 % above its start
// (contacts and friction only take energy away), and both stay inside the box.
TEST(DemContacts, RocksThrownIntoACornerNeverGainEnergy) {
  test::ScratchDir dir;
  std::string xml = dem_case("0 -9.81", "restitution=\"0.9\" friction=\"0.65\"",
                             R"(    <box material="floor" min="-0.5 0" max="-0.38 1.2"/>
    <box material="floor" min="2.5 0" max="2.62 1.2"/>
    <circle material="granite" center="0.5 0.6" radius="0.1" vel="-6 -2" omega="15"/>
    <box material="granite" min="0.9 0.3" max="1.1 0.5" vel="-6 3" omega="-4"/>
)",
                             2.0, 0.001);
  test::gencase_and_run(xml, dir.str());
  const LoadedCase lc = read_case(dir.str());
  const auto tr = tracks(dir.str());
  ASSERT_EQ(tr.size(), 2u);
  ASSERT_EQ(tr[0].t.size(), tr[1].t.size());
  // The two rocks may also hit each other: the energy that must not grow is their sum.
  auto energy = [&](std::size_t k) { return total_energy(lc, tr, k); };
  const double e0 = energy(0);
  double emax = e0;
  for (std::size_t k = 0; k < tr[0].t.size(); ++k) emax = std::max(emax, energy(k));
  std::printf("[corner] energy %.2f J/m at start, at most %.2f (%+.4f %%), %.2f at the end\n", e0, emax,
              100 * (emax / e0 - 1), energy(tr[0].t.size() - 1));
  EXPECT_LT(emax, e0 * 1.001);
  for (std::size_t b = 0; b < 2; ++b) {
    const Track& T = tr[b];
    const double xmin = *std::min_element(T.x.begin(), T.x.end()), xmax = *std::max_element(T.x.begin(), T.x.end());
    const double ymin = *std::min_element(T.y.begin(), T.y.end());
    std::printf("[corner] rock %zu: centre x in [%.3f, %.3f], lowest y %.3f m\n", b, xmin, xmax, ymin);
    EXPECT_GT(xmin, -0.38);  // inside the walls' faces
    EXPECT_LT(xmax, 2.5);
    EXPECT_GT(ymin, 0.0);    // above the floor's face
  }
}

// A hard case: a disc dropped at 10 m/s onto a pile of three stiff
// rocks (E 50 GPa) on the floor, 0.6 s (the impact at 0.04 s, the rebounds, the pile at rest).
// The run must end (no NaN, no rock out of the domain),
// the total mechanical energy of the rocks never rise above its start, and no contact go
// deeper than 5 % dp (the deepest mean overlap A / L of any contact over the run, run.log).
TEST(DemContacts, RockDroppedAt10MetresPerSecondOntoAPile) {
  test::ScratchDir dir;
  const std::string xml = dem_case("0 -9.81", "restitution=\"0.5\" friction=\"0.65\"",
                                   R"(    <box material="floor" min="-0.5 0" max="-0.38 1.2"/>
    <box material="floor" min="2.5 0" max="2.62 1.2"/>
    <box material="granite" min="0.8 0" max="1.0 0.2"/>
    <box material="granite" min="1.0 0" max="1.2 0.2"/>
    <box material="granite" min="0.9 0.2" max="1.1 0.4"/>
    <circle material="granite" center="1.02 0.62" radius="0.1" vel="0 -10" omega="3"/>
)",
                                   0.6, 0.001);
  test::gencase_and_run(xml, dir.str());
  const LoadedCase lc = read_case(dir.str());
  const auto tr = tracks(dir.str());
  ASSERT_EQ(tr.size(), 4u);
  auto energy = [&](std::size_t k) { return total_energy(lc, tr, k); };
  double emax = energy(0);
  for (std::size_t k = 0; k < tr[0].t.size(); ++k) emax = std::max(emax, energy(k));
  std::ifstream log(dir.str() + "/run.log");
  std::string line;
  double depth = -1;
  while (std::getline(log, line))
    if (line.rfind("DEM contacts: deepest mean overlap ", 0) == 0) depth = std::stod(line.substr(35));
  std::printf("[dropped at 10 m/s] energy %.1f J/m at start, at most %+.4f %% above, %.1f at the end; deepest "
              "contact %.3e m = %.2f %% dp\n",
              energy(0), 100 * (emax / energy(0) - 1), energy(tr[0].t.size() - 1), depth, 100 * depth / kDp);
  EXPECT_LT(emax, energy(0) * 1.001);
  EXPECT_GT(depth, 0);
  EXPECT_LT(depth, 0.05 * kDp);
}
