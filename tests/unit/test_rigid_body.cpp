// Rigid bodies (src/rigid): exact mass properties against hand values, lattice particle sums
// converging to them.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "rigid/mass_properties.hpp"

using namespace talus;
using namespace talus::rigid;

namespace {

constexpr double kPi = 3.14159265358979323846;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
template <class M>
double rel(const M& a, const M& b) { return (a - b).norm() / b.norm(); }

// Lattice of spacing dp with particles at (i + 1/2) dp, as the case generator places them,
// keeping those with inside(p); each particle has mass rho dp^D.
template <int D, class Inside>
void lattice(double dp, double rho, const Vec<D>& lo, const Vec<D>& hi, Inside inside,
             std::vector<Vec<D>>& pos, std::vector<double>& mass) {
  pos.clear();
  mass.clear();
  const double m = rho * std::pow(dp, D);
  int imin[3] = {0, 0, 0}, imax[3] = {0, 0, 0};
  for (int a = 0; a < D; ++a) {
    imin[a] = static_cast<int>(std::floor(lo[a] / dp)) - 1;
    imax[a] = static_cast<int>(std::ceil(hi[a] / dp)) + 1;
  }
  for (int k = imin[2]; k <= imax[2]; ++k)
    for (int j = imin[1]; j <= imax[1]; ++j)
      for (int i = imin[0]; i <= imax[0]; ++i) {
        Vec<D> p;
        p[0] = (i + 0.5) * dp;
        p[1] = (j + 0.5) * dp;
        if constexpr (D == 3) p[2] = (k + 0.5) * dp;
        if (inside(p)) {
          pos.push_back(p);
          mass.push_back(m);
        }
      }
}

}  // namespace

// ---- Exact mass properties ------------------------------------------------------------------

TEST(RigidMass, Rectangle2D) {
  const auto p = box_mass_properties<2>(Vec<2>(1, 2), Vec<2>(4, 3), MassSpec::density(2000));
  EXPECT_DOUBLE_EQ(p.volume, 3.0);
  EXPECT_DOUBLE_EQ(p.mass, 6000.0);
  EXPECT_DOUBLE_EQ(p.com.x(), 2.5);
  EXPECT_DOUBLE_EQ(p.com.y(), 2.5);
  EXPECT_DOUBLE_EQ(p.inertia, 6000.0 * (9 + 1) / 12.0);  // M (a^2 + b^2) / 12 = 5000
  const auto q = box_mass_properties<2>(Vec<2>(1, 2), Vec<2>(4, 3), MassSpec::total_mass(30));
  EXPECT_DOUBLE_EQ(q.mass, 30.0);
  EXPECT_DOUBLE_EQ(q.inertia, 30.0 * 10 / 12.0);
}

TEST(RigidMass, Disc2D) {
  const double R = 0.5, rho = 2650;
  const auto p = ball_mass_properties<2>(Vec<2>(1, -1), R, MassSpec::density(rho));
  EXPECT_DOUBLE_EQ(p.volume, kPi * R * R);
  EXPECT_DOUBLE_EQ(p.mass, rho * kPi * R * R);
  EXPECT_EQ(p.com, Vec<2>(1, -1));
  EXPECT_DOUBLE_EQ(p.inertia, 0.5 * p.mass * R * R);
}

TEST(RigidMass, TriangleBothOrientationsAndFarFromOrigin) {
  // Right triangle with legs 3 (x) and 6 (y): A = 9, centroid (1, 2), and about the centroid
  // I = M (s1^2 + s2^2 + s3^2) / 36 = M (9 + 36 + 45) / 36 = 2.5 M.
  for (const Vec<2>& off : {Vec<2>(0, 0), Vec<2>(1e4, -3e4)}) {
    std::vector<Vec<2>> ccw{off + Vec<2>(0, 0), off + Vec<2>(3, 0), off + Vec<2>(0, 6)};
    std::vector<Vec<2>> cw(ccw.rbegin(), ccw.rend());
    for (const auto& v : {ccw, cw}) {
      const auto p = polygon_mass_properties(v, MassSpec::density(2));
      EXPECT_NEAR(p.volume, 9.0, 1e-12 * 9);
      EXPECT_NEAR(p.mass, 18.0, 1e-12 * 18);
      EXPECT_LT((p.com - (off + Vec<2>(1, 2))).norm(), 1e-15 * (1 + off.norm()) * 10);
      EXPECT_NEAR(p.inertia, 2.5 * 18.0, 1e-10 * 45);
    }
  }
}

TEST(RigidMass, LShapeBothOrientations) {
  // [0,2]x[0,1] united with [0,1]x[1,3]: A = 4, centroid (0.75, 1.25); each rectangle has
  // J = A (a^2 + b^2) / 12 = 10/12 about its own centre and lies 0.625 m^2 (squared) away, so
  // J = 2 (10/12 + 2 * 0.625) = 25/6 m^4 and I = rho J = M 25/24.
  std::vector<Vec<2>> ccw{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  std::vector<Vec<2>> cw(ccw.rbegin(), ccw.rend());
  for (const auto& v : {ccw, cw}) {
    const auto p = polygon_mass_properties(v, MassSpec::density(1000));
    EXPECT_NEAR(p.volume, 4.0, 1e-14);
    EXPECT_NEAR(p.mass, 4000.0, 1e-11);
    EXPECT_NEAR(p.com.x(), 0.75, 1e-15);
    EXPECT_NEAR(p.com.y(), 1.25, 1e-15);
    EXPECT_NEAR(p.inertia, 1000.0 * 25.0 / 6.0, 1e-11);
    const auto q = polygon_mass_properties(v, MassSpec::total_mass(12));
    EXPECT_NEAR(q.inertia, 12.0 * 25.0 / 24.0, 1e-13);
  }
}

TEST(RigidMass, Sphere3D) {
  const double R = 0.3, rho = 2700;
  const auto p = ball_mass_properties<3>(Vec<3>(1, 2, 3), R, MassSpec::density(rho));
  const double M = rho * 4.0 / 3.0 * kPi * R * R * R;
  EXPECT_DOUBLE_EQ(p.mass, M);
  EXPECT_EQ(p.com, Vec<3>(1, 2, 3));
  EXPECT_LT((p.inertia - 0.4 * M * R * R * Eigen::Matrix3d::Identity()).norm(), 1e-15 * M);
}

TEST(RigidMass, Box3D) {
  // Sides 1, 2, 3: I = M/12 diag(4 + 9, 9 + 1, 1 + 4).
  const auto p = box_mass_properties<3>(Vec<3>(0, 0, 0), Vec<3>(1, 2, 3), MassSpec::density(500));
  EXPECT_DOUBLE_EQ(p.volume, 6.0);
  EXPECT_DOUBLE_EQ(p.mass, 3000.0);
  EXPECT_EQ(p.com, Vec<3>(0.5, 1, 1.5));
  const Eigen::Matrix3d I = (3000.0 / 12.0 * Vec<3>(13, 10, 5)).asDiagonal();
  EXPECT_LT((p.inertia - I).norm(), 1e-12);
}

TEST(RigidMass, BadInputThrows) {
  EXPECT_THROW(box_mass_properties<2>(Vec<2>(0, 0), Vec<2>(1, 0), MassSpec::density(1)), InputError);
  EXPECT_THROW(ball_mass_properties<3>(Vec<3>::Zero(), 0.0, MassSpec::density(1)), InputError);
  EXPECT_THROW(ball_mass_properties<2>(Vec<2>::Zero(), 1.0, MassSpec::density(-1)), InputError);
  EXPECT_THROW(polygon_mass_properties({{0, 0}, {1, 0}}, MassSpec::density(1)), InputError);
  EXPECT_THROW(polygon_mass_properties({{0, 0}, {1, 1}, {2, 2}}, MassSpec::density(1)), InputError);
}

// ---- Particle sums on the generator's lattice -----------------------------------------------

TEST(RigidMassParticles, LatticeAlignedShapesAreExactWithTheCellTerm) {
  // Shapes whose edges lie on the lattice's cell faces are unions of dp^D cells: with the cell
  // term the sums are exact (to round-off); as point masses they miss exactly M dp^2 / 6
  // (2D polar moment; 3D each diagonal entry), a second-order error.
  std::vector<Vec<2>> pos;
  std::vector<double> m;
  const double dp = 0.05, rho = 2000;
  lattice<2>(dp, rho, Vec<2>(0, 0), Vec<2>(1, 0.5),
             [](const Vec<2>& p) { return p.x() < 1 && p.y() < 0.5 && p.x() > 0 && p.y() > 0; }, pos, m);
  const auto exact = box_mass_properties<2>(Vec<2>(0, 0), Vec<2>(1, 0.5), MassSpec::density(rho));
  const auto cells = particle_mass_properties<2>(pos.data(), m.data(), pos.size(), dp);
  const auto points = particle_mass_properties<2>(pos.data(), m.data(), pos.size());
  EXPECT_EQ(pos.size(), 200u);
  EXPECT_LT(rel(cells.mass, exact.mass), 1e-14);
  EXPECT_LT((cells.com - exact.com).norm(), 1e-14);
  EXPECT_LT(rel(cells.inertia, exact.inertia), 1e-13);
  EXPECT_NEAR(cells.volume, exact.volume, 1e-14);
  EXPECT_LT(rel(exact.inertia - points.inertia, exact.mass * dp * dp / 6), 1e-10);

  // L-shape: [0,2]x[0,1] united with [0,1]x[1,3], dp = 0.1.
  std::vector<Vec<2>> L{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  lattice<2>(0.1, rho, Vec<2>(0, 0), Vec<2>(2, 3),
             [](const Vec<2>& p) {
               return p.x() > 0 && p.y() > 0 && ((p.x() < 2 && p.y() < 1) || (p.x() < 1 && p.y() < 3));
             },
             pos, m);
  const auto eL = polygon_mass_properties(L, MassSpec::density(rho));
  const auto pL = particle_mass_properties<2>(pos.data(), m.data(), pos.size(), 0.1);
  EXPECT_LT(rel(pL.mass, eL.mass), 1e-14);
  EXPECT_LT((pL.com - eL.com).norm(), 1e-14);
  EXPECT_LT(rel(pL.inertia, eL.inertia), 1e-13);

  // 3D box 0.4 x 0.6 x 0.8 at dp = 0.05.
  std::vector<Vec<3>> p3;
  const Vec<3> lo(0, 0, 0), hi(0.4, 0.6, 0.8);
  lattice<3>(0.05, rho, lo, hi,
             [&](const Vec<3>& p) { return (p.array() > lo.array()).all() && (p.array() < hi.array()).all(); },
             p3, m);
  const auto e3 = box_mass_properties<3>(lo, hi, MassSpec::density(rho));
  const auto c3 = particle_mass_properties<3>(p3.data(), m.data(), p3.size(), 0.05);
  const auto q3 = particle_mass_properties<3>(p3.data(), m.data(), p3.size());
  EXPECT_EQ(p3.size(), 8u * 12u * 16u);
  EXPECT_LT(rel(c3.mass, e3.mass), 1e-14);
  EXPECT_LT((c3.com - e3.com).norm(), 1e-14);
  EXPECT_LT(rel(c3.inertia, e3.inertia), 1e-13);
  const Eigen::Matrix3d bias = e3.mass * 0.05 * 0.05 / 6 * Eigen::Matrix3d::Identity();
  EXPECT_LT(rel(Eigen::Matrix3d(e3.inertia - q3.inertia), bias), 1e-10);
}

namespace {

// Least-squares slope of log(err) against log(dp): the observed order of a refinement series.
double observed_order(const std::vector<double>& dp, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(dp.size());
  for (std::size_t i = 0; i < dp.size(); ++i) {
    const double x = std::log(dp[i]), y = std::log(err[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Errors of the lattice sums of a ball (disc or sphere) of radius R, at spacing dp, over 16
// centres spread over one lattice cell (a fixed sequence): the largest and the root mean
// square relative errors of mass, inertia and centre.
struct BallErrors {
  double max_m = 0, max_i = 0, max_c = 0, rms_m = 0, rms_i = 0, rms_c = 0;
};
template <int D>
BallErrors ball_lattice_errors(double R, double dp) {
  const double rho = 2650;
  std::vector<Vec<D>> pos;
  std::vector<double> m;
  BallErrors e;
  const int nc = 16;
  for (int k = 0; k < nc; ++k) {
    Vec<D> c;
    for (int a = 0; a < D; ++a) c[a] = dp * std::fmod(0.5 + (k + 1) * (a == 0 ? 0.6180339887 : a == 1 ? 0.7548776662 : 0.5698402910), 1.0);
    const auto ex = ball_mass_properties<D>(c, R, MassSpec::density(rho));
    lattice<D>(dp, rho, c - Vec<D>::Constant(R), c + Vec<D>::Constant(R),
               [&](const Vec<D>& p) { return (p - c).norm() <= R; }, pos, m);
    const auto p = particle_mass_properties<D>(pos.data(), m.data(), pos.size(), dp);
    const double em = rel(p.mass, ex.mass), ec = (p.com - ex.com).norm() / R;
    double ei;
    if constexpr (D == 2) ei = rel(p.inertia, ex.inertia);
    else ei = rel(Eigen::Matrix3d(p.inertia), Eigen::Matrix3d(ex.inertia));
    e.max_m = std::max(e.max_m, em), e.max_i = std::max(e.max_i, ei), e.max_c = std::max(e.max_c, ec);
    e.rms_m += em * em / nc, e.rms_i += ei * ei / nc, e.rms_c += ec * ec / nc;
  }
  e.rms_m = std::sqrt(e.rms_m), e.rms_i = std::sqrt(e.rms_i), e.rms_c = std::sqrt(e.rms_c);
  return e;
}

}  // namespace

TEST(RigidMassParticles, DiscAndSphereConverge) {
  // Curved shapes keep the staircase error of their boundary, irregular in dp for one centre
  // (lattice-point counting, the Gauss circle problem), so each dp is sampled at 16 centres
  // within a cell. For a random centre the count error of a ball grows like the square root
  // of its surface in cells, so the RMS relative errors should fall like dp^1.5 (2D) and
  // dp^2 (3D). Asserted: every sample's relative error within 0.6 (dp/R)^1.5 (M, centre) and
  // 1.2 (dp/R)^1.5 (I; the largest seen is 0.87 of that, disc at dp = R/160), and the
  // least-squares order of the RMS series above 1.35 (2D) and 1.7 (3D). Measured orders: disc
  // 1.50 (M), 1.54 (I), 1.54 (centre) over dp = R/10 .. R/160 (RMS |dI|/I 1.4e-2 .. 1.9e-4);
  // sphere 1.99, 1.91, 1.93 over R/8 .. R/32 (RMS |dI|/I 8.8e-3 .. 6.3e-4).
  std::vector<double> dps, m2, i2, c2;
  for (int n : {10, 20, 40, 80, 160}) {
    const double dp = 1.0 / n, bound = std::pow(dp, 1.5);
    const BallErrors e = ball_lattice_errors<2>(1.0, dp);
    std::printf("disc   dp/R = 1/%-4d max |dM|/M %.2e |dI|/I %.2e |dc|/R %.2e   rms %.2e %.2e %.2e\n", n,
                e.max_m, e.max_i, e.max_c, e.rms_m, e.rms_i, e.rms_c);
    EXPECT_LT(e.max_m, 0.6 * bound) << n;
    EXPECT_LT(e.max_i, 1.2 * bound) << n;
    EXPECT_LT(e.max_c, 0.6 * bound) << n;
    dps.push_back(dp), m2.push_back(e.rms_m), i2.push_back(e.rms_i), c2.push_back(e.rms_c);
  }
  const double om2 = observed_order(dps, m2), oi2 = observed_order(dps, i2), oc2 = observed_order(dps, c2);
  std::printf("disc   observed order (rms): M %.2f  I %.2f  c %.2f\n", om2, oi2, oc2);
  EXPECT_GT(om2, 1.35);
  EXPECT_GT(oi2, 1.35);
  EXPECT_GT(oc2, 1.35);
  dps.clear(), m2.clear(), i2.clear(), c2.clear();
  for (int n : {8, 16, 32}) {
    const double dp = 1.0 / n, bound = std::pow(dp, 1.5);
    const BallErrors e = ball_lattice_errors<3>(1.0, dp);
    std::printf("sphere dp/R = 1/%-4d max |dM|/M %.2e |dI|/I %.2e |dc|/R %.2e   rms %.2e %.2e %.2e\n", n,
                e.max_m, e.max_i, e.max_c, e.rms_m, e.rms_i, e.rms_c);
    EXPECT_LT(e.max_m, 0.6 * bound) << n;
    EXPECT_LT(e.max_i, 1.2 * bound) << n;
    EXPECT_LT(e.max_c, 0.6 * bound) << n;
    dps.push_back(dp), m2.push_back(e.rms_m), i2.push_back(e.rms_i), c2.push_back(e.rms_c);
  }
  const double om3 = observed_order(dps, m2), oi3 = observed_order(dps, i2), oc3 = observed_order(dps, c2);
  std::printf("sphere observed order (rms): M %.2f  I %.2f  c %.2f\n", om3, oi3, oc3);
  EXPECT_GT(om3, 1.7);
  EXPECT_GT(oi3, 1.7);
  EXPECT_GT(oc3, 1.7);
}

