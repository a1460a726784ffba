// A rigid body with a prescribed motion (<motion>, docs/case-format.md "Prescribed motion") in a
// whole run: it follows its segments exactly whatever the soil does, bodies.csv reports the
// load its drive applies (M A minus its other loads), after a released motion it moves under
// its loads again, and a resumed run goes on exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../unit/test_helpers.hpp"

using namespace talus;


// A 0.2 x 0.1 m plate (centre (0.5, 0.55) m) held for 0.05 s, pushed 8 mm into a cohesive soil
// bed at 0.08 m/s, turned by 0.1 rad about its centre in 0.1 s, then released. bodies.csv
// columns (name skipped): 0 time, 1 body, 2 x, 3 y, 4 angle, 5 vx, 6 vy, 7 omega, 8 fx, 9 fy,
// 10 torque, 11 ux, 12 uy, 13 cfx, 14 cfy, 15 ctorque, 16 dfx, 17 dfy, 18 dtorque.
TEST(PrescribedMotionRun, PlateFollowsItsSegmentsAndReportsItsDrive) {
  const std::string xml = R"(<?xml version="1.0"?>
<talus version="1" name="driven_plate" dim="2">
  <constants dp="0.025" hdp="1.5" cfl="0.3"/>
  <materials>
    <soil name="soil" rho="1800" E="5e6" nu="0.3" c="5000" phi="20" k0="jaky"/>
    <wall name="box"/>
    <rock name="steel" rho="7800" contact="none"/>
  </materials>
  <geometry>
    <box material="box" min="0 0" max="1 0.5" fill="shell" layers="3" open="top"/>
    <box material="soil" min="0 0" max="1 0.5"/>
    <box material="steel" name="plate" min="0.4 0.5" max="0.6 0.6"/>
  </geometry>
  <motion>
    <body name="plate" start="0.05" after="release">
      <rect duration="0.1" vel="0 -0.08"/>
      <rot duration="0.1" omega="1"/>
    </body>
  </motion>
  <domain min="-0.2 -0.2" max="1.2 1.2"/>
  <execution tmax="0.3" tout="0.05"/>
  <output bodies_every="0.002"/>
</talus>
)";
  test::ScratchDir dir;
  test::gencase_and_run(xml, dir.str(), 0, 2);
  const auto rows = test::bodies_csv(dir.str());
  ASSERT_GT(rows.size(), 100u);
  const double M = 7800 * 0.2 * 0.1, g = 9.81;
  double worst_x = 0, worst_drive = 0, peak_push = 0;
  bool released_moved = false;
  for (const auto& r : rows) {
    const double t = r[0];
    double ey = 0.55, eth = 0, evy = 0, ew = 0;
    if (t > 0.05) ey = 0.55 - 0.08 * (std::min(t, 0.15) - 0.05), evy = t <= 0.15 ? -0.08 : 0;
    if (t > 0.15) eth = std::min(t, 0.25) - 0.15, ew = t <= 0.25 ? 1 : 0;
    if (t < 0.249) {
      // Driven: the prescribed state to round-off, and the drive balances the other loads
      // (A = 0 in both segments, alpha = 0): dF = -(F_soil + M g), dT = -T_soil.
      worst_x = std::max({worst_x, std::abs(r[2] - 0.5), std::abs(r[3] - ey), std::abs(r[4] - eth),
                          std::abs(r[6] - evy), std::abs(r[7] - ew)});
      // bodies.csv has 12 significant digits: relative to the largest term of each balance.
      const double sf = std::max({1.0, M * g, std::abs(r[9]), std::abs(r[17])});
      const double st = std::max({1e-3, std::abs(r[10]), std::abs(r[18])});
      worst_drive = std::max({worst_drive, std::abs(r[16] + r[8]) / sf,
                              std::abs(r[17] + r[9] - M * g) / sf, std::abs(r[18] + r[10]) / st});
      if (t > 0.06 && t < 0.15) peak_push = std::max(peak_push, r[9]);
    } else if (t > 0.26) {
      // Released: no drive, and the plate moves under the soil's load and gravity.
      EXPECT_EQ(r[16], 0.0);
      EXPECT_EQ(r[17], 0.0);
      released_moved = released_moved || std::abs(r[6]) > 1e-3 || std::abs(r[7]) > 1e-3;
    }
  }
  std::printf("[driven plate] largest kinematic error %.2e, drive balance error %.2e, soil's "
              "largest push %.0f N/m while pushed in\n", worst_x, worst_drive, peak_push);
  EXPECT_LT(worst_x, 1e-12);
  EXPECT_LT(worst_drive, 1e-10);
  // The soil resists the push: more than the plate's weight (it is held up by it at rest).
  EXPECT_GT(peak_push, M * g);
  EXPECT_TRUE(released_moved);

  // Stopped inside the rot segment (0.2 s, the plate spinning) and resumed: bitwise the
  // uninterrupted run, since the prescribed state is a function of time only.
  test::ScratchDir part;
  test::gencase_and_run(xml, part.str(), 0.2, 2);
  RunOptions opt;
  opt.outdir = part.str();
  opt.quiet = true;
  opt.resume = true;
  opt.threads = 2;
  run_case(opt);
  const auto resumed = test::bodies_csv(part.str());
  ASSERT_FALSE(resumed.empty());
  EXPECT_EQ(resumed.back(), rows.back());
}
