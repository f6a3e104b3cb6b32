// The checks before motion: forward kinematics, sampling at 125 Hz with time scaling, joint
// limits, workspace box and speed caps.
#include <gtest/gtest.h>

#include "real/motion_guard.h"

namespace kittwin::real {
namespace {

robot::JointVector Home() {
  robot::JointVector q;
  q << 0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
  return q;
}

TEST(MotionGuardTest, ForwardKinematicsOfTheZeroPose) {
  // All joints 0: the arm lies along -x: x = a2 + a3, y = -(d4 + d6), z = d1 - d5.
  const Pose X = Ur10Flange(robot::JointVector::Zero());
  EXPECT_NEAR(X.translation().x(), -0.612 - 0.5723, 1e-9);
  EXPECT_NEAR(X.translation().y(), -(0.163941 + 0.0922), 1e-9);
  EXPECT_NEAR(X.translation().z(), 0.1273 - 0.1157, 1e-9);
}

TEST(MotionGuardTest, SamplesEveryPeriodAndEndsExactlyOnTheLastKnot) {
  robot::JointTrajectory t;
  t.t_s = {0.0, 0.1};
  robot::JointVector q1 = Home();
  q1[0] += 0.1;
  t.q = {Home(), q1};
  const auto s = SampleTrajectory(t, 0.008, 1.0);
  ASSERT_EQ(s.size(), 14u);  // ceil(0.1 / 0.008) = 13 steps
  EXPECT_EQ(s.front(), Home());
  EXPECT_EQ(s.back(), q1);
  EXPECT_NEAR(s[5][0], 0.1 * 5 * 0.008 / 0.1, 1e-12);
  const auto slow = SampleTrajectory(t, 0.008, 2.0);
  EXPECT_EQ(slow.size(), 26u);
  EXPECT_NEAR(slow[10][0], s[5][0], 1e-12);
}

TEST(MotionGuardTest, HermiteUsesKnotVelocities) {
  robot::JointTrajectory t;
  t.t_s = {0.0, 1.0};
  t.q = {robot::JointVector::Zero(), robot::JointVector::Constant(1.0)};
  t.qd = {robot::JointVector::Zero(), robot::JointVector::Zero()};
  const auto s = SampleTrajectory(t, 0.25, 1.0);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_NEAR(s[2][0], 0.5, 1e-12);
  EXPECT_NEAR(s[1][0], 3 * 0.0625 - 2 * 0.015625, 1e-12);  // smooth start, slower than linear
}

TEST(MotionGuardTest, NamesTheFirstViolation) {
  MotionLimits limits;
  limits.max_joint_speed_rad_s = 1.0;
  std::vector<robot::JointVector> ok = {Home(), Home()};
  EXPECT_FALSE(CheckSetpoints(ok, 0.008, limits));

  auto far = ok;
  far[1][2] = 3.5;
  auto why = CheckSetpoints(far, 0.008, limits);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("setpoint 1: elbow joint"), std::string::npos) << *why;

  auto fast = ok;
  fast[1][4] += 0.01;  // 1.25 rad/s
  why = CheckSetpoints(fast, 0.008, limits);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("wrist 2 joint speed"), std::string::npos) << *why;

  limits.workspace_max_m.z() = 0.05;
  why = CheckSetpoints(ok, 0.008, limits);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("setpoint 0: flange z"), std::string::npos) << *why;
}

TEST(MotionGuardTest, FlangeSpeedCap) {
  MotionLimits limits;
  limits.max_joint_speed_rad_s = 3.0;
  limits.max_tcp_speed_m_s = 0.1;
  auto q = Home();
  q[0] += 0.02;  // about 1.2 m from the axis: ~3 m/s
  auto why = CheckSetpoints({Home(), q}, 0.008, limits);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("flange speed"), std::string::npos) << *why;
}

}  // namespace
}  // namespace kittwin::real
