// Prescribed rigid-body motion (src/rigid/prescribed_motion.hpp): each segment's closed form,
// the chaining of segments, the hold before and after, and the release.
#include <gtest/gtest.h>

#include <cmath>

#include "rigid/prescribed_motion.hpp"

namespace talus::rigid {
namespace {

MotionSegment rect(double duration, Eigen::Vector3d v) {
  MotionSegment s;
  s.kind = MotionSegment::Kind::Rect;
  s.duration = duration;
  s.vel = v;
  return s;
}

MotionSegment rot(double duration, double omega_z, Eigen::Vector3d c) {
  MotionSegment s;
  s.kind = MotionSegment::Kind::Rot;
  s.duration = duration;
  s.omega = Eigen::Vector3d(0, 0, omega_z);
  s.center = c;
  s.has_center = true;
  return s;
}

TEST(PrescribedMotion, HeldBeforeItsStart) {
  BodyMotion m;
  m.start = 0.5;
  m.segments = {rect(1.0, {0.2, -0.1, 0})};
  const auto k = prescribed_state<2>(m, Vec<2>(1, 2), 0.3, 0.4);
  EXPECT_TRUE(k.driven);
  EXPECT_EQ(k.x, Vec<2>(1, 2));
  EXPECT_EQ(k.orientation, 0.3);
  EXPECT_EQ(k.v, Vec<2>::Zero());
}

TEST(PrescribedMotion, RectMovesTheCentreAtItsVelocity) {
  BodyMotion m;
  m.start = 0.5;
  m.segments = {rect(1.0, {0.2, -0.1, 0})};
  const auto k = prescribed_state<2>(m, Vec<2>(1, 2), 0.3, 1.0);
  EXPECT_NEAR(k.x.x(), 1.1, 1e-15);
  EXPECT_NEAR(k.x.y(), 1.95, 1e-15);
  EXPECT_EQ(k.v, Vec<2>(0.2, -0.1));
  EXPECT_EQ(k.a, Vec<2>::Zero());
  EXPECT_EQ(k.orientation, 0.3);
  EXPECT_EQ(k.omega, 0.0);
}

TEST(PrescribedMotion, RotTurnsAboutItsCentreWithCentripetalAcceleration) {
  // A quarter turn in 1 s about (0, 0) of a body at (1, 0).
  BodyMotion m;
  const double w = std::acos(-1.0) / 2;
  m.segments = {rot(1.0, w, {0, 0, 0})};
  const auto k = prescribed_state<2>(m, Vec<2>(1, 0), 0.0, 0.5);
  const double a = w * 0.5;
  EXPECT_NEAR(k.x.x(), std::cos(a), 1e-14);
  EXPECT_NEAR(k.x.y(), std::sin(a), 1e-14);
  EXPECT_NEAR(k.orientation, a, 1e-15);
  EXPECT_NEAR(k.v.x(), -w * std::sin(a), 1e-14);
  EXPECT_NEAR(k.v.y(), w * std::cos(a), 1e-14);
  EXPECT_NEAR(k.a.x(), -w * w * std::cos(a), 1e-14);  // -Omega^2 (x - c)
  EXPECT_NEAR(k.a.y(), -w * w * std::sin(a), 1e-14);
  EXPECT_EQ(k.omega, w);
}

TEST(PrescribedMotion, SegmentsChainAndTheBodyIsHeldAfterwards) {
  BodyMotion m;
  m.segments = {rect(1.0, {1, 0, 0}), rot(1.0, std::acos(-1.0), {1, 1, 0})};
  // After the rect: (1, 0); a half turn about (1, 1) takes it to (1, 2).
  const auto end = prescribed_state<2>(m, Vec<2>(0, 0), 0.0, 2.0);
  EXPECT_NEAR(end.x.x(), 1, 1e-14);
  EXPECT_NEAR(end.x.y(), 2, 1e-14);
  const auto after = prescribed_state<2>(m, Vec<2>(0, 0), 0.0, 5.0);
  EXPECT_TRUE(after.driven);
  EXPECT_NEAR(after.x.y(), 2, 1e-14);
  EXPECT_NEAR(after.orientation, std::acos(-1.0), 1e-14);
  EXPECT_EQ(after.v, Vec<2>::Zero());
  EXPECT_EQ(after.omega, 0.0);
}

TEST(PrescribedMotion, ReleasedAfterItsLastSegmentWithTheVelocityItEndedWith) {
  BodyMotion m;
  m.release = true;
  m.segments = {rect(1.0, {0, -0.5, 0})};
  const auto k = prescribed_state<2>(m, Vec<2>(0, 1), 0.0, 3.0);
  EXPECT_FALSE(k.driven);
  EXPECT_NEAR(k.x.y(), 0.5, 1e-15);
  EXPECT_EQ(k.v, Vec<2>(0, -0.5));
}

TEST(PrescribedMotion, TableIntegratesItsLinearVelocityExactly) {
  // vx: 0 -> 2 over [0, 1], then 2 -> 0 over [1, 3]; omega 0 -> 1 over [0, 1], then constant.
  MotionSegment s;
  s.kind = MotionSegment::Kind::Table;
  s.times = {0, 1, 3};
  s.table_vel = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0, 0, 0)};
  s.table_omega = {0, 1, 1};
  s.duration = 3;
  BodyMotion m;
  m.segments = {s};
  const auto k1 = prescribed_state<2>(m, Vec<2>(0, 0), 0.0, 0.5);
  EXPECT_NEAR(k1.x.x(), 0.25, 1e-15);  // integral of 2t over [0, 0.5]
  EXPECT_NEAR(k1.v.x(), 1.0, 1e-15);
  EXPECT_NEAR(k1.a.x(), 2.0, 1e-15);
  EXPECT_NEAR(k1.orientation, 0.125, 1e-15);
  EXPECT_NEAR(k1.alpha, 1.0, 1e-15);
  const auto k2 = prescribed_state<2>(m, Vec<2>(0, 0), 0.0, 2.0);
  // 1 (first interval) + integral of 2 - (t - 1) over [1, 2] = 1 + 1.5.
  EXPECT_NEAR(k2.x.x(), 2.5, 1e-14);
  EXPECT_NEAR(k2.v.x(), 1.0, 1e-15);
  EXPECT_NEAR(k2.a.x(), -1.0, 1e-15);
  EXPECT_NEAR(k2.orientation, 0.5 + 1.0, 1e-14);
  const auto k3 = prescribed_state<2>(m, Vec<2>(0, 0), 0.0, 3.0);
  EXPECT_NEAR(k3.x.x(), 3.0, 1e-14);
}

TEST(PrescribedMotion, Rot3DTurnsTheOrientationAboutItsAxis) {
  MotionSegment s;
  s.kind = MotionSegment::Kind::Rot;
  s.duration = 1;
  s.omega = Eigen::Vector3d(0, 0, std::acos(-1.0));  // half a turn per second about z
  BodyMotion m;
  m.segments = {s};  // about the body's own centre
  const auto k = prescribed_state<3>(m, Vec<3>(1, 2, 3), Eigen::Quaterniond::Identity(), 0.5);
  EXPECT_NEAR((k.x - Vec<3>(1, 2, 3)).norm(), 0, 1e-15);
  const Eigen::Matrix3d R = rotation_matrix(k.orientation);
  EXPECT_NEAR((R * Vec<3>(1, 0, 0) - Vec<3>(0, 1, 0)).norm(), 0, 1e-14);
  EXPECT_EQ(k.v, Vec<3>::Zero());
}

}  // namespace
}  // namespace talus::rigid
