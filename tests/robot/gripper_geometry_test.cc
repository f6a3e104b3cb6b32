#include "robot/gripper_geometry.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "robot/urdf_loader.h"

namespace kittwin::robot {
namespace {

const RobotModel& Gripper() {
  static const RobotModel m = LoadUrdf("assets/robots/robotiq_3f.urdf");
  return m;
}

TEST(GripperGeometryTest, OpenFingersReachBeyondTheToolPointAndSpreadWiderThanThePalm) {
  const FingerEnvelope open = FingerEnvelopeOf(Gripper(), 0, 0);
  for (int p = 0; p <= 255; p += 15) {
    const FingerEnvelope e = FingerEnvelopeOf(Gripper(), p, p);
    std::printf("p %3d: reach %.4f m, radius %.4f m\n", p, e.reach_m, e.radius_m);
  }
  // The fingers hang below the palm's tool point (0.0875 m out of the palm) and the finger
  // bases sit ~0.046 m off the axis, so the tips spread farther than that.
  EXPECT_GT(open.reach_m, 0.02);
  EXPECT_LT(open.reach_m, 0.15);
  EXPECT_GT(open.radius_m, 0.046);
  EXPECT_LT(open.radius_m, 0.2);
}

TEST(GripperGeometryTest, AClosingMotionCoversEachOfItsPositions) {
  const FingerEnvelope whole = FingerEnvelopeOf(Gripper(), 0, 255);
  for (int p : {0, 60, 110, 180, 255}) {
    const FingerEnvelope one = FingerEnvelopeOf(Gripper(), p, p);
    EXPECT_LE(one.reach_m, whole.reach_m + 1e-12) << p;
    EXPECT_LE(one.radius_m, whole.radius_m + 1e-12) << p;
  }
  // Order of the bounds does not matter.
  const FingerEnvelope back = FingerEnvelopeOf(Gripper(), 255, 0);
  EXPECT_DOUBLE_EQ(back.reach_m, whole.reach_m);
  EXPECT_DOUBLE_EQ(back.radius_m, whole.radius_m);
  // Closing draws the fingers in: a closed hand is narrower than an open one.
  EXPECT_LT(FingerEnvelopeOf(Gripper(), 255, 255).radius_m,
            FingerEnvelopeOf(Gripper(), 0, 0).radius_m);
}

TEST(GripperGeometryTest, UnknownToolLinkIsAnInputError) {
  EXPECT_THROW(FingerEnvelopeOf(Gripper(), 0, 255, GripperMode::kBasic, "no_such_link"), InputError);
}

TEST(GripperGeometryTest, TheOpenHandsGapNarrowsAsTheFingersClose) {
  const double reach = FingerEnvelopeOf(Gripper(), 0, 0).reach_m;
  const double open = FingerOpeningOf(Gripper(), 0, GripperMode::kBasic, reach - 0.04, reach);
  std::printf("open hand: %.1f mm between finger A and fingers B, C over its lowest 40 mm\n",
              open * 1000);
  // Finger A's base sits 45.5 mm from the axis on one side, B and C's on the other; open, the
  // tips lean out, so the gap is wider than the 91 mm between the bases less the phalanges.
  EXPECT_GT(open, 0.06);
  EXPECT_LT(open, 0.25);
  double last = open;
  for (int p : {60, 120, 180}) {
    const double r = FingerEnvelopeOf(Gripper(), p, p).reach_m;
    const double gap = FingerOpeningOf(Gripper(), p, GripperMode::kBasic, r - 0.02, r);
    EXPECT_LT(gap, last) << p;
    last = gap;
  }
  EXPECT_THROW(FingerOpeningOf(Gripper(), 0, GripperMode::kBasic, 1.0, 1.1), InputError);
}

}  // namespace
}  // namespace kittwin::robot
