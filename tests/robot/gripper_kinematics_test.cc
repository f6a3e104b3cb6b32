#include "robot/gripper_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kittwin::robot {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(GripperKinematicsTest, TablePointsOfTheDataSheet) {
  // p = 0: everything at 0, clamped into the ranges.
  FingerAngles f = FingerAnglesAt(0);
  EXPECT_NEAR(f.proximal, 0.0495, 1e-12);
  EXPECT_NEAR(f.middle, 0.0, 1e-12);
  EXPECT_NEAR(f.distal, -0.0523, 1e-12);
  // p = 100: proximal (70/148) deg * p, distal -(70/140) deg * p.
  f = FingerAnglesAt(100);
  EXPECT_NEAR(f.proximal, 100 * 70.0 / 148.0 * kDeg, 1e-12);
  EXPECT_NEAR(f.middle, 0.0, 1e-12);
  EXPECT_NEAR(f.distal, -50 * kDeg, 1e-12);
  // p = 140: end of the first phase.
  f = FingerAnglesAt(140);
  EXPECT_NEAR(f.proximal, 140 * 70.0 / 148.0 * kDeg, 1e-12);
  EXPECT_NEAR(f.distal, -1.2217, 1e-12);  // -70 deg, clamped into the range
  // p = 190: proximal at 70, middle 0.9 deg per count past 140, distal -55.
  f = FingerAnglesAt(190);
  EXPECT_NEAR(f.proximal, 70 * kDeg, 1e-12);
  EXPECT_NEAR(f.middle, 45 * kDeg, 1e-12);
  EXPECT_NEAR(f.distal, -55 * kDeg, 1e-12);
  // p = 240 and above: middle at 90 deg.
  f = FingerAnglesAt(240);
  EXPECT_NEAR(f.middle, 90 * kDeg, 1e-12);
  f = FingerAnglesAt(255);
  EXPECT_NEAR(f.proximal, 70 * kDeg, 1e-12);
  EXPECT_NEAR(f.middle, 90 * kDeg, 1e-12);
  EXPECT_NEAR(f.distal, -55 * kDeg, 1e-12);
  // Out-of-range commands clamp.
  EXPECT_NEAR(FingerAnglesAt(400).middle, 90 * kDeg, 1e-12);
  EXPECT_NEAR(FingerAnglesAt(-5).proximal, 0.0495, 1e-12);
}

TEST(GripperKinematicsTest, AnglesStayInRanges) {
  const GripperRanges r;
  for (int p = 0; p <= 255; ++p) {
    const FingerAngles f = FingerAnglesAt(p);
    EXPECT_GE(f.proximal, r.proximal_lo);
    EXPECT_LE(f.proximal, r.proximal_hi);
    EXPECT_GE(f.middle, r.middle_lo);
    EXPECT_LE(f.middle, r.middle_hi);
    EXPECT_GE(f.distal, r.distal_lo);
    EXPECT_LE(f.distal, r.distal_hi);
  }
}

TEST(GripperKinematicsTest, Modes) {
  EXPECT_EQ(ScissorAngle(GripperMode::kBasic), 0.0);
  EXPECT_NEAR(ScissorAngle(GripperMode::kPinch), 0.1919, 1e-12);
  EXPECT_NEAR(ScissorAngle(GripperMode::kWide), -0.1784, 1e-12);
  EXPECT_NEAR(ScissorAngle(GripperMode::kScissor, 0), -0.1784, 1e-12);
  EXPECT_NEAR(ScissorAngle(GripperMode::kScissor, 255), 0.192, 1e-12);
  // Pinch: the command range scaled by 177/255, so 255 in pinch closes like 177 in basic.
  EXPECT_NEAR(EffectivePosition(255, GripperMode::kPinch), 177.0, 1e-12);
  const GripperJoints pinch = GripperJointsAt(255, GripperMode::kPinch);
  const FingerAngles basic177 = FingerAnglesAt(177);
  EXPECT_NEAR(pinch.a.middle, basic177.middle, 1e-12);
  EXPECT_NEAR(pinch.scissor_b, 0.1919, 1e-12);
  EXPECT_NEAR(pinch.scissor_c, 0.1919, 1e-12);
  EXPECT_EQ(GripperJointsAt(10, GripperMode::kWide).scissor_b, -0.1784);
  EXPECT_EQ(GripperJointsAt(10, GripperMode::kBasic).Named().size(), 11u);
}

TEST(GripperKinematicsTest, ToolPoint) {
  const Pose X_FT = ToolPointInFlange();
  EXPECT_NEAR(X_FT.translation().z(), 0.1575, 1e-12);
  EXPECT_TRUE(X_FT.linear().isIdentity(1e-15));
}

}  // namespace
}  // namespace kittwin::robot
