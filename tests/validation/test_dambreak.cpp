// Dam break (validation): the surge front of xml_cases/dambreak2d.xml against Martin & Moyce
// 1952 (reference/martin_moyce_1952_dambreak.csv), at dp = 0.02 m in CI and at the case's own
// dp = 0.01 m in the long label (TALUS_DAMBREAK_DP).
// Z = (front + dp/2) / a, T = t sqrt(2 g / a), a = 1 m: the front probe gives the centre of the
// leading particle; its volume reaches dp/2 further (Z = 1 at T = 0 exactly).
//
// The gate is the raw error at equal T, against the peer on the same points. DualSPHysics 5.4
// (CPU), run beside Talus on this machine kind on its own CaseDambreakVal2D (dp 0.01, to T = 3),
// leads the experiment by +18.2 / +15.1 / +13.1 % at T = 1.219 / 1.997 / 2.547 (mean 15.5 %):
// both codes release the column at once and the experiment's gate took a finite time, so
// part of the lead belongs to the method and the experiment, not to either code. Asserted:
//   1. at those three points every equal-T error <= 18 % and their mean <= 15 %: no worse
//      than the peer (Talus gave +16.8 / +12.5 / +10.2 % at dp 0.02, +17.5 / +13.7 / +11.4 %
//      at dp 0.01), so that a regression of the solver fails.
// Extra checks, with a release-time correction (labelled as such in the output):
//   2. with one release delay dT in [0, 0.5] fitted to 0.8 <= T <= 3, every |error| <= 3 %,
//      and the fitted delay is a plausible gate opening: dT <= 0.35 (t <= 19 ms at the
//      experiment's scale, a = 2.25 in);
//   3. the mean front speed dZ/dT over 1.219 <= T <= 2.547 is within 8 % of the experiment's;
//   4. with the release correction T + 0.175 that Lethe's Martin & Moyce example applies to its
//      simulation (given, not fitted here), every |error| <= 8 % for 1 <= T <= 3.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../unit/test_helpers.hpp"

using namespace talus;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::pair<double, double>> martin_moyce() {
  const std::string path =
      std::string(TALUS_SOURCE_DIR) + "/reference/martin_moyce_1952_dambreak.csv";
  std::ifstream in(path);
  if (!in) ADD_FAILURE() << "reference data not found: " << path;
  std::vector<std::pair<double, double>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
    std::stringstream ls(line);
    double T, Z;
    char comma;
    if (ls >> T >> comma >> Z) out.emplace_back(T, Z);
  }
  return out;
}

double interp(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] >= xq) return y[i - 1] + (y[i] - y[i - 1]) * (xq - x[i - 1]) / (x[i] - x[i - 1]);
  return y.back();
}

double interp_ref(const std::vector<std::pair<double, double>>& ref, double Tq) {
  std::vector<double> x, y;
  for (auto [t, z] : ref) {
    x.push_back(t);
    y.push_back(z);
  }
  return interp(x, y, Tq);
}

}  // namespace

TEST(DamBreak, SurgeFrontMatchesMartinMoyce) {
  // dp 0.02 in CI; the long label runs the case's own dp 0.01 (TALUS_DAMBREAK_DP=0.01).
  const char* dp_env = std::getenv("TALUS_DAMBREAK_DP");
  const std::string dp_text = dp_env && *dp_env ? dp_env : "0.02";
  const double dp = std::stod(dp_text), a = 1.0, g = 9.81;
  std::string xml = read_file(std::string(TALUS_SOURCE_DIR) + "/xml_cases/dambreak2d.xml");
  const auto at = xml.find("dp=\"0.01\"");
  ASSERT_NE(at, std::string::npos) << "dambreak2d.xml no longer sets dp=\"0.01\"";
  xml.replace(at, 9, "dp=\"" + dp_text + "\"");
  const auto ref = martin_moyce();
  ASSERT_GE(ref.size(), 10u);

  test::ScratchDir dir;
  const auto t0 = std::chrono::steady_clock::now();
  const RunSummary s = test::gencase_and_run(xml, dir.str(), 3.1 / std::sqrt(2 * g / a));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto c = test::read_csv(dir.str() + "/probes.csv");
  ASSERT_TRUE(c.count("front"));
  std::vector<double> T, Z;
  for (std::size_t i = 0; i < c.at("time").size(); ++i) {
    T.push_back(c.at("time")[i] * std::sqrt(2 * g / a));
    Z.push_back((c.at("front")[i] + dp / 2) / a);
  }
  // 1. The raw error at equal T, at the experiment's points 1 <= T <= 3 (those of the peer's
  // comparison), against the peer's +18.2 / +15.1 / +13.1 %.
  std::vector<std::pair<double, double>> fit;  // the points 0.8 <= T <= 3
  double worst = 0, sum = 0;
  int npts = 0;
  for (auto [Te, Ze] : ref) {
    if (Te >= 0.8 && Te <= 3.0) fit.emplace_back(Te, Ze);
    if (Te < 1.0 || Te > 3.0) continue;
    const double err = (interp(T, Z, Te) - Ze) / Ze;
    worst = std::max(worst, std::abs(err));
    sum += std::abs(err);
    ++npts;
    std::printf("raw: T = %.3f: Z_exp = %.3f, Z_sph = %.3f, error at equal T %+.1f %%\n", Te, Ze,
                interp(T, Z, Te), 100 * err);
    EXPECT_LE(std::abs(err), 0.18) << "raw error at T = " << Te << " worse than DualSPHysics' 18 %";
  }
  ASSERT_EQ(npts, 3);
  const double mean_raw = sum / npts;
  EXPECT_LE(mean_raw, 0.15) << "mean raw error worse than DualSPHysics' 15 %";
  ASSERT_EQ(fit.size(), 4u);

  // 2. Release-time correction, fitted: one delay, by a scan of dT (least squares of the
  // relative errors).
  double best_dT = 0, best_rms = 1e300;
  for (double dT = 0; dT <= 0.5 + 1e-12; dT += 0.0025) {
    double ss = 0;
    for (auto [Te, Ze] : fit) ss += std::pow((interp(T, Z, Te - dT) - Ze) / Ze, 2);
    if (ss < best_rms) {
      best_rms = ss;
      best_dT = dT;
    }
  }
  double worst_shifted = 0;
  for (auto [Te, Ze] : fit) {
    const double err = (interp(T, Z, Te - best_dT) - Ze) / Ze;
    worst_shifted = std::max(worst_shifted, std::abs(err));
    std::printf("fitted release: T = %.3f: Z_exp = %.3f, Z_sph(T - %.4f) = %.3f, error %+.1f %%\n",
                Te, Ze, best_dT, interp(T, Z, Te - best_dT), 100 * err);
    EXPECT_LE(std::abs(err), 0.03) << "T = " << Te << " with release delay " << best_dT;
  }
  EXPECT_LE(best_dT, 0.35);

  // 3. Mean front speed between the experiment's points T = 1.219 and 2.547.
  const double Ta = 1.219, Tb = 2.547;
  const double v_exp = (interp_ref(ref, Tb) - interp_ref(ref, Ta)) / (Tb - Ta);
  const double v_sph = (interp(T, Z, Tb) - interp(T, Z, Ta)) / (Tb - Ta);
  std::printf("front speed dZ/dT over %.3f <= T <= %.3f: experiment %.3f, Talus %.3f (%+.1f %%)\n",
              Ta, Tb, v_exp, v_sph, 100 * (v_sph - v_exp) / v_exp);
  EXPECT_NEAR(v_sph, v_exp, 0.08 * v_exp);

  // 4. Release-time correction, given, not fitted: Lethe's dam-break example (chaos-polymtl/
  // lethe, examples/multiphysics/dam-break/dam-break-2d.py, time_correction = 0.175) adds 0.175
  // to the simulated T of its own Martin & Moyce comparison. With it, 8 % at equal T for
  // 1 <= T <= 3.
  const double dT_lethe = 0.175;
  double worst_lethe = 0;
  for (auto [Te, Ze] : ref) {
    if (Te < 1.0 || Te > 3.0) continue;
    const double err = (interp(T, Z, Te - dT_lethe) - Ze) / Ze;
    worst_lethe = std::max(worst_lethe, std::abs(err));
    std::printf("Lethe's release: T = %.3f: Z_exp = %.3f, Z_sph(T - %.3f) = %.3f, error %+.1f %%\n",
                Te, Ze, dT_lethe, interp(T, Z, Te - dT_lethe), 100 * err);
    EXPECT_LE(std::abs(err), 0.08) << "T = " << Te << " with Lethe's release correction";
  }

  std::printf("dp = %.3f m: raw equal-T error up to %.1f %%, mean %.1f %% (DualSPHysics 5.4, dp "
              "0.01: 18.2 %%, mean 15.5 %%); release delay dT = %.4f (t = %.4f s), worst error "
              "after it %.1f %%; with Lethe's 0.175 %.1f %%; %ld steps, %zu particles, %.1f s wall, "
              "%.3g M particle-steps/s\n",
              dp, 100 * worst, 100 * mean_raw, best_dT, best_dT / std::sqrt(2 * g / a),
              100 * worst_shifted, 100 * worst_lethe, s.steps, s.particles, wall,
              s.particle_steps_per_s * 1e-6);
  EXPECT_EQ(s.removed, 0);
}
