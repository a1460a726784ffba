// Rigid bodies (src/rigid): exact mass properties against hand values, lattice particle sums
// converging to them, and the rigid predictor-corrector on motions with known solutions (free
// flight, constant loads, springs, torque-free and principal-axis spin in 3D).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <vector>

#include "core/errors.hpp"
#include "rigid/mass_properties.hpp"
#include "rigid/rigid_motion.hpp"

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

// The angle of the rotation q a^-1 (rad): how far two orientations are apart.
double angle_between(const Eigen::Quaterniond& q, const Eigen::Quaterniond& a) {
  return q.angularDistance(a);
}

// One full step with loads evaluated at t^n and at the half step, as the core's time loop does.
template <int D, class Loads>
void step(RigidBody<D>& b, double dt, Loads loads) {
  RigidBody<D> start;
  rigid_predict(b, start, loads(b), dt);
  rigid_correct(b, start, loads(b), dt);
}

// Deterministic step sizes in [0.5, 1.5] dt0 (a fixed linear congruential sequence).
struct StepSizes {
  double dt0;
  unsigned s = 12345u;
  double next() {
    s = 1664525u * s + 1013904223u;
    return dt0 * (0.5 + (s >> 8) / double(1u << 24));
  }
};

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


// Lattice sums of a disc (D = 2) or sphere (D = 3) of radius 1 at dp = 1/n for each n: every
// sample within 0.6 (dp/R)^1.5 (M, centre) and 1.2 (dp/R)^1.5 (I), and the least-squares order
// of the RMS errors above min_order.
template <int D>
void check_ball_convergence(const char* label, std::initializer_list<int> ns, double min_order) {
  std::vector<double> dps, m2, i2, c2;
  for (int n : ns) {
    const double dp = 1.0 / n, bound = std::pow(dp, 1.5);
    const BallErrors e = ball_lattice_errors<D>(1.0, dp);
    std::printf("%s dp/R = 1/%-4d max |dM|/M %.2e |dI|/I %.2e |dc|/R %.2e   rms %.2e %.2e %.2e\n", label, n,
                e.max_m, e.max_i, e.max_c, e.rms_m, e.rms_i, e.rms_c);
    EXPECT_LT(e.max_m, 0.6 * bound) << n;
    EXPECT_LT(e.max_i, 1.2 * bound) << n;
    EXPECT_LT(e.max_c, 0.6 * bound) << n;
    dps.push_back(dp), m2.push_back(e.rms_m), i2.push_back(e.rms_i), c2.push_back(e.rms_c);
  }
  const double om = observed_order(dps, m2), oi = observed_order(dps, i2), oc = observed_order(dps, c2);
  std::printf("%s observed order (rms): M %.2f  I %.2f  c %.2f\n", label, om, oi, oc);
  EXPECT_GT(om, min_order);
  EXPECT_GT(oi, min_order);
  EXPECT_GT(oc, min_order);
}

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
  check_ball_convergence<2>("disc  ", {10, 20, 40, 80, 160}, 1.35);
  check_ball_convergence<3>("sphere", {8, 16, 32}, 1.7);
}

// ---- Kinematics -----------------------------------------------------------------------------

TEST(RigidKinematics, BodyPointsAndVelocitiesAgreeWithTheMotion) {
  // 3D: a body turning at constant omega (world) has q(t) = exp(t omega) q0; central
  // differences of body_points_to_world must give V + omega x r (error O(h^2)).
  RigidBody<3> b;
  b.x = Vec<3>(1, 2, 3);
  b.v = Vec<3>(0.3, -0.2, 0.1);
  b.omega = Vec<3>(0.7, -1.1, 0.4);
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Vec<3>(1, 2, 2).normalized()));
  std::vector<Vec<3>> off{{0.1, 0.2, -0.3}, {-0.5, 0.0, 0.25}};
  std::vector<Vec<3>> pos(2), vel(2), pp(2), pm(2), back(2);
  body_points_to_world(b, off.data(), 2, pos.data(), vel.data());
  world_points_to_body(b, pos.data(), 2, back.data());
  const double h = 1e-5;
  auto moved = [&](double t) {
    RigidBody<3> c = b;
    c.x += t * b.v;
    c.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(t * b.omega.norm(), b.omega.normalized())) * b.orientation;
    return c;
  };
  body_points_to_world(moved(h), off.data(), 2, pp.data());
  body_points_to_world(moved(-h), off.data(), 2, pm.data());
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((back[i] - off[i]).norm(), 1e-15);
    EXPECT_LT(((pp[i] - pm[i]) / (2 * h) - vel[i]).norm(), 1e-9);
    EXPECT_LT((point_velocity<3>(b, pos[i] - b.x) - vel[i]).norm(), 1e-15);
  }
  // 2D: the same with theta(t) = theta0 + omega t.
  RigidBody<2> d;
  d.x = Vec<2>(1, 2);
  d.v = Vec<2>(0.3, -0.2);
  d.orientation = 0.4;
  d.omega = -1.3;
  std::vector<Vec<2>> o2{{0.1, 0.2}}, x2(1), v2(1), a2(1), b2(1);
  body_points_to_world(d, o2.data(), 1, x2.data(), v2.data());
  RigidBody<2> dp = d, dm = d;
  dp.x += h * d.v;
  dp.orientation += h * d.omega;
  dm.x -= h * d.v;
  dm.orientation -= h * d.omega;
  body_points_to_world(dp, o2.data(), 1, a2.data());
  body_points_to_world(dm, o2.data(), 1, b2.data());
  EXPECT_LT(((a2[0] - b2[0]) / (2 * h) - v2[0]).norm(), 1e-9);
}

TEST(RigidKinematics, SumLoadsOfACouple) {
  // Equal and opposite forces 2 m apart: no net force, torque = 2 m x 5 N about the centre.
  RigidBody<2> b;
  b.x = Vec<2>(3, 4);
  std::vector<Vec<2>> pos{{2, 4}, {4, 4}}, f{{0, -5}, {0, 5}};
  const auto L = sum_loads(b, pos.data(), f.data(), 2);
  EXPECT_LT(L.force.norm(), 1e-15);
  EXPECT_DOUBLE_EQ(L.torque, 10.0);
  RigidBody<3> c;
  std::vector<Vec<3>> p3{{1, 0, 0}}, f3{{0, 2, 0}};
  const auto L3 = sum_loads(c, p3.data(), f3.data(), 1);
  EXPECT_EQ(L3.torque, Vec<3>(0, 0, 2));
}

TEST(RigidKinematics, MakeBodyFindsThePrincipalFrame) {
  // A 1 x 2 x 3 box turned by R0: its world tensor R0 I_b R0^T must come back as principal
  // moments M/12 (5, 10, 13) and an orientation that reproduces the world tensor.
  auto mp = box_mass_properties<3>(Vec<3>(0, 0, 0), Vec<3>(1, 2, 3), MassSpec::density(500));
  const Eigen::Matrix3d Ib = mp.inertia;
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.7, Vec<3>(1, -2, 0.5).normalized()).toRotationMatrix();
  mp.inertia = R0 * Ib * R0.transpose();
  const RigidBody<3> b = make_rigid_body<3>(mp);
  const Eigen::Matrix3d R = rotation_matrix(b.orientation);
  EXPECT_LT((R * b.inertia * R.transpose() - mp.inertia).norm(), 1e-12 * mp.inertia.norm());
  EXPECT_NEAR(b.inertia(0, 0), 3000.0 / 12 * 5, 1e-10);
  EXPECT_NEAR(b.inertia(2, 2), 3000.0 / 12 * 13, 1e-10);
  EXPECT_EQ(b.inertia(0, 1), 0.0);
  // An already diagonal tensor keeps the world axes.
  const auto box = make_rigid_body<3>(box_mass_properties<3>(Vec<3>::Zero(), Vec<3>(1, 2, 3), MassSpec::density(1)));
  EXPECT_EQ(box.orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

// ---- Time integration: exact cases ----------------------------------------------------------

TEST(RigidMotion, FreeFlight2DIsExactForVariableSteps) {
  // Constant gravity, no torque: x = x0 + V0 t + g t^2/2, theta = theta0 + omega t, to
  // round-off, after 5000 steps of random size.
  RigidBody<2> b = make_rigid_body<2>(box_mass_properties<2>(Vec<2>(0, 0), Vec<2>(0.4, 0.2), MassSpec::density(2650)),
                                      Vec<2>(3.0, 4.5), 2.5);
  b.orientation = 0.3;
  const RigidBody<2> b0 = b;
  const Vec<2> g(0, -9.81);
  StepSizes dts{1e-3};
  double t = 0;
  for (int k = 0; k < 5000; ++k) {
    const double dt = dts.next();
    step(b, dt, [&](const RigidBody<2>& s) { return RigidLoads<2>{s.mass * g, 0.0}; });
    t += dt;
  }
  const Vec<2> x = b0.x + b0.v * t + 0.5 * g * t * t;
  EXPECT_LT((b.x - x).norm() / (x - b0.x).norm(), 1e-12);
  EXPECT_LT((b.v - (b0.v + g * t)).norm() / (b0.v + g * t).norm(), 1e-12);
  EXPECT_LT(rel(b.orientation - b0.orientation, b0.omega * t), 1e-12);
  EXPECT_EQ(b.omega, b0.omega);
}

TEST(RigidMotion, ConstantForceAndTorque2DAreExact) {
  RigidBody<2> b = make_rigid_body<2>(ball_mass_properties<2>(Vec<2>(1, 1), 0.3, MassSpec::density(2000)),
                                      Vec<2>(-1.0, 0.5), 0.7);
  const RigidBody<2> b0 = b;
  const RigidLoads<2> L{Vec<2>(120.0, -40.0), -35.0};
  StepSizes dts{2e-3};
  double t = 0;
  for (int k = 0; k < 3000; ++k) {
    const double dt = dts.next();
    step(b, dt, [&](const RigidBody<2>&) { return L; });
    t += dt;
  }
  const Vec<2> x = b0.x + b0.v * t + 0.5 * L.force / b.mass * t * t;
  const double th = b0.omega * t + 0.5 * L.torque / b.inertia * t * t;
  EXPECT_LT((b.x - x).norm() / (x - b0.x).norm(), 1e-12);
  EXPECT_LT(rel(b.orientation, th), 1e-12);
  EXPECT_LT(rel(b.omega, b0.omega + L.torque / b.inertia * t), 1e-12);
}

TEST(RigidMotion, FreeFlight3DAndConstantTorqueOnASphere) {
  // 3D centre under gravity: exact. A sphere (isotropic, so the drift is a single exact
  // rotation) under a constant torque along its spin axis turns by omega0 t + T t^2 / (2 I).
  auto b = make_rigid_body<3>(ball_mass_properties<3>(Vec<3>(0, 0, 1), 0.2, MassSpec::density(2650)),
                              Vec<3>(1, -2, 3), Vec<3>(0.2, 0.4, -0.4));
  const RigidBody<3> b0 = b;
  const Vec<3> g(0, 0, -9.81);
  const Vec<3> axis = b0.omega.normalized(), T = 0.8 * axis;
  StepSizes dts{1e-3};
  double t = 0;
  for (int k = 0; k < 4000; ++k) {
    const double dt = dts.next();
    step(b, dt, [&](const RigidBody<3>& s) { return RigidLoads<3>{s.mass * g, T}; });
    t += dt;
  }
  const double I = b.inertia(0, 0);
  const Vec<3> x = b0.x + b0.v * t + 0.5 * g * t * t;
  EXPECT_LT((b.x - x).norm() / (x - b0.x).norm(), 1e-12);
  const double angle = b0.omega.norm() * t + 0.5 * T.norm() / I * t * t;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
  EXPECT_LT(angle_between(b.orientation, q) / angle, 1e-12);
  EXPECT_LT((b.omega - (b0.omega + T / I * t)).norm() / b.omega.norm(), 1e-12);
}

TEST(RigidMotion, PrincipalAxisSpinStaysExact) {
  // An asymmetric body (the turned 1 x 2 x 3 box) spinning about a principal axis keeps
  // spinning about it at the same rate: q(t) = exp(t omega) q0, omega constant, to round-off.
  // The smallest and largest axes over 20,000 steps; the middle one (unstable: round-off grows
  // like exp(lambda t)) over 2,000.
  auto mp = box_mass_properties<3>(Vec<3>(0, 0, 0), Vec<3>(1, 2, 3), MassSpec::density(500));
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.7, Vec<3>(1, -2, 0.5).normalized()).toRotationMatrix();
  mp.inertia = R0 * mp.inertia * R0.transpose();
  for (int axis = 0; axis < 3; ++axis) {
    RigidBody<3> b = make_rigid_body<3>(mp);
    const Vec<3> e = rotation_matrix(b.orientation).col(axis);  // principal axis, world frame
    b.omega = 3.0 * e;
    const RigidBody<3> b0 = b;
    const int n = axis == 1 ? 2000 : 20000;
    const double dt = 1e-3;
    for (int k = 0; k < n; ++k) step(b, dt, [](const RigidBody<3>&) { return RigidLoads<3>{}; });
    const double t = n * dt;
    const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(3.0 * t, e)) * b0.orientation;
    std::printf("principal spin about axis %d: angle err %.2e rad over %.0f rad, |d omega| %.2e\n", axis,
                angle_between(b.orientation, q), 3.0 * t, (b.omega - b0.omega).norm());
    EXPECT_LT(angle_between(b.orientation, q), 1e-12 * 3.0 * t) << axis;
    EXPECT_LT((b.omega - b0.omega).norm(), 1e-12 * 3.0) << axis;
  }
}

// ---- Time integration: order and long-time behaviour ----------------------------------------

namespace {

// 2D spring F = -k x and torsion spring T = -kappa theta, w^2 = k/M = kappa/I; from x = (1, 0.5),
// theta = 0.4 at rest to time T with n equal steps. Returns the errors against
// x(T) = x0 cos(wT), theta(T) = theta0 cos(wT), and the largest relative energy error.
struct SpringResult {
  double ex, eth, energy;
};
SpringResult springs2d(double T, int n) {
  const double w = 2.0;
  RigidBody<2> b = make_rigid_body<2>(box_mass_properties<2>(Vec<2>(-0.5, -0.25), Vec<2>(0.5, 0.25), MassSpec::density(1000)));
  const double k = w * w * b.mass, kappa = w * w * b.inertia;
  const Vec<2> x0(1, 0.5);
  b.x = x0;
  b.orientation = 0.4;
  auto energy = [&](const RigidBody<2>& s) {
    return kinetic_energy(s) + 0.5 * k * s.x.squaredNorm() + 0.5 * kappa * s.orientation * s.orientation;
  };
  const double e0 = energy(b);
  double emax = 0;
  const double dt = T / n;
  for (int i = 0; i < n; ++i) {
    step(b, dt, [&](const RigidBody<2>& s) { return RigidLoads<2>{-k * s.x, -kappa * s.orientation}; });
    emax = std::max(emax, std::abs(energy(b) - e0) / e0);
  }
  return {(b.x - x0 * std::cos(w * T)).norm(), std::abs(b.orientation - 0.4 * std::cos(w * T)), emax};
}

// 3D compound pendulum about its fixed centre: gravity M g acts at the body point b_off, so
// T = (R b_off) x M g, potential U = -M g . (R b_off). Asymmetric body (1 x 2 x 3 box, turned).
struct PendulumResult {
  Eigen::Quaterniond q;
  Vec<3> omega;
  double energy;  // largest relative energy error
};
PendulumResult pendulum3d(double T, int n) {
  auto mp = box_mass_properties<3>(Vec<3>(0, 0, 0), Vec<3>(0.1, 0.2, 0.3), MassSpec::density(1000));
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.7, Vec<3>(1, -2, 0.5).normalized()).toRotationMatrix();
  mp.inertia = R0 * mp.inertia * R0.transpose();
  RigidBody<3> b = make_rigid_body<3>(mp, Vec<3>::Zero(), Vec<3>(1.0, -2.0, 3.0));
  const Vec<3> off = rotation_matrix(b.orientation).transpose() * Vec<3>(0.03, 0.01, -0.05);  // body frame
  const Vec<3> g(0, 0, -9.81);
  auto loads = [&](const RigidBody<3>& s) {
    return RigidLoads<3>{Vec<3>::Zero(), (rotation_matrix(s.orientation) * off).cross(s.mass * g)};
  };
  auto energy = [&](const RigidBody<3>& s) {
    return kinetic_energy(s) - s.mass * g.dot(rotation_matrix(s.orientation) * off);
  };
  const double e0 = energy(b);
  double emax = 0;
  const double dt = T / n;
  for (int i = 0; i < n; ++i) {
    step(b, dt, loads);
    emax = std::max(emax, std::abs(energy(b) - e0) / std::abs(e0));
  }
  return {b.orientation, b.omega, emax};
}

}  // namespace

TEST(RigidMotion, SpringsAreSecondOrder2D) {
  const double T = 10.0;
  const auto a = springs2d(T, 1000), b = springs2d(T, 2000), c = springs2d(T, 4000);
  std::printf("2D springs  x err %.3e %.3e %.3e  theta err %.3e %.3e %.3e\n", a.ex, b.ex, c.ex, a.eth, b.eth, c.eth);
  EXPECT_NEAR(a.ex / b.ex, 4.0, 0.1);
  EXPECT_NEAR(b.ex / c.ex, 4.0, 0.1);
  EXPECT_NEAR(a.eth / b.eth, 4.0, 0.1);
  EXPECT_NEAR(b.eth / c.eth, 4.0, 0.1);
  EXPECT_LT(a.ex, 1e-3);
}

TEST(RigidMotion, SpringEnergyStaysBounded2D) {
  // 100 steps per period: the energy error oscillates with amplitude (w dt)^2 / 4 (as for the
  // core's integrator) and does not grow over 1000 periods.
  const double period = kPi;  // w = 2
  const auto first = springs2d(10 * period, 1000), all = springs2d(1000 * period, 100000);
  const double wdt = 2.0 * period / 100;
  std::printf("2D spring energy error: first 10 periods %.4e, 1000 periods %.4e, (w dt)^2/4 = %.4e\n",
              first.energy, all.energy, 0.25 * wdt * wdt);
  EXPECT_LT(all.energy, 1.01 * first.energy);
  EXPECT_LT(all.energy, 0.26 * wdt * wdt);
}

TEST(RigidMotion, Pendulum3DIsSecondOrderAndItsEnergyBounded) {
  // Errors against a run with dt/32 (its own error is 1/1024 of the coarsest).
  const double T = 2.0;
  const auto ref = pendulum3d(T, 64000);
  double eq[3], ew[3];
  int k = 0;
  for (int n : {2000, 4000, 8000}) {
    const auto r = pendulum3d(T, n);
    eq[k] = angle_between(r.q, ref.q);
    ew[k] = (r.omega - ref.omega).norm() / ref.omega.norm();
    ++k;
  }
  std::printf("3D pendulum orientation err %.3e %.3e %.3e  omega err %.3e %.3e %.3e\n", eq[0], eq[1], eq[2],
              ew[0], ew[1], ew[2]);
  EXPECT_NEAR(eq[0] / eq[1], 4.0, 0.3);
  EXPECT_NEAR(eq[1] / eq[2], 4.0, 0.3);
  EXPECT_NEAR(ew[0] / ew[1], 4.0, 0.3);
  EXPECT_NEAR(ew[1] / ew[2], 4.0, 0.3);
  // Energy: the largest error over 20 s is no more than 1.2x that over the first 2 s.
  const auto shortrun = pendulum3d(2.0, 2000), longrun = pendulum3d(20.0, 20000);
  std::printf("3D pendulum energy error: 2 s %.3e, 20 s %.3e\n", shortrun.energy, longrun.energy);
  EXPECT_LT(longrun.energy, 1.2 * shortrun.energy);
}

TEST(RigidMotion, TorqueFreeAsymmetricSpin3D) {
  // A 1 x 2 x 3 box (turned) spinning about no principal axis, |omega| = 2.7 rad/s, 100,000
  // steps of 1 ms (about 43 turns). The drift keeps L (world) exactly but for round-off, which
  // the omega -> pi -> omega conversion of each step accumulates (measured 7.5e-12 over the
  // 100,000 steps; asserted below 2e-16 per step). The kinetic energy error is the
  // splitting's bounded O(dt^2) oscillation: measured 5.1e-9, asserted below 1e-8, no larger
  // over 100 s than over the first 10 s (to 1 %), and divided by 4 (+-0.3) on halving dt.
  auto run = [](double dt, int n, double& dL, double& dE) {
    auto mp = box_mass_properties<3>(Vec<3>(0, 0, 0), Vec<3>(1, 2, 3), MassSpec::density(500));
    const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.7, Vec<3>(1, -2, 0.5).normalized()).toRotationMatrix();
    mp.inertia = R0 * mp.inertia * R0.transpose();
    RigidBody<3> b = make_rigid_body<3>(mp, Vec<3>::Zero(), Vec<3>(2.0, 1.0, -1.5));
    const Vec<3> L0 = angular_momentum(b);
    const double E0 = kinetic_energy(b);
    dL = dE = 0;
    for (int i = 0; i < n; ++i) {
      step(b, dt, [](const RigidBody<3>&) { return RigidLoads<3>{}; });
      dL = std::max(dL, (angular_momentum(b) - L0).norm() / L0.norm());
      dE = std::max(dE, std::abs(kinetic_energy(b) - E0) / E0);
    }
  };
  double dL0, dE0, dL1, dE1, dL2, dE2;
  run(1e-3, 10000, dL0, dE0);
  run(1e-3, 100000, dL1, dE1);
  run(5e-4, 200000, dL2, dE2);
  std::printf("3D torque-free: |dL|/|L| %.2e %.2e  |dE|/E %.3e (10 s) %.3e %.3e\n", dL1, dL2, dE0, dE1, dE2);
  EXPECT_LT(dL1, 2e-16 * 100000);
  EXPECT_LT(dL2, 2e-16 * 200000);
  EXPECT_LT(dE1, 1e-8);
  EXPECT_LT(dE1, 1.01 * dE0);
  EXPECT_NEAR(dE1 / dE2, 4.0, 0.3);
}

TEST(RigidMotion, StepsAreTimeReversible3D) {
  // Drift-kick-drift is symmetric: n steps of dt then n of -dt return to the start (pendulum).
  auto mp = box_mass_properties<3>(Vec<3>(0, 0, 0), Vec<3>(0.1, 0.2, 0.3), MassSpec::density(1000));
  RigidBody<3> b = make_rigid_body<3>(mp, Vec<3>(0.1, 0, 0), Vec<3>(1.0, -2.0, 3.0));
  const RigidBody<3> b0 = b;
  const Vec<3> off(0.03, 0.01, -0.05), g(0, 0, -9.81);
  auto loads = [&](const RigidBody<3>& s) {
    return RigidLoads<3>{s.mass * g, (rotation_matrix(s.orientation) * off).cross(s.mass * g)};
  };
  for (int i = 0; i < 1000; ++i) step(b, 1e-3, loads);
  for (int i = 0; i < 1000; ++i) step(b, -1e-3, loads);
  EXPECT_LT((b.x - b0.x).norm(), 1e-12);
  EXPECT_LT(angle_between(b.orientation, b0.orientation), 1e-11);
  EXPECT_LT((b.omega - b0.omega).norm() / b0.omega.norm(), 1e-11);
}
