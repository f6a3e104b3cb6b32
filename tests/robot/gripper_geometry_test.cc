#include "robot/gripper_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

TEST(GripperGeometryTest, PadsFaceEachOtherAcrossTheClosingAxis) {
  // Finger A on +x, fingers B and C on -x, one each side of y = 0 (the palm's 36 mm offsets).
  for (GripperMode mode : {GripperMode::kBasic, GripperMode::kPinch}) {
    for (int p : {0, 60, 120}) {  // (closed further, with no part, the fingers cross the axis)
      const FingerPads pads = FingerPadsOf(Gripper(), p, mode);
      std::printf("mode %d p %3d: A x [%.4f %.4f] y [%.4f %.4f] z [%.4f %.4f]; B x [%.4f %.4f] y [%.4f %.4f]; C y [%.4f %.4f]\n",
                  int(mode), p, pads.a.lo.x(), pads.a.hi.x(), pads.a.lo.y(), pads.a.hi.y(),
                  pads.a.lo.z(), pads.a.hi.z(), pads.b.lo.x(), pads.b.hi.x(), pads.b.lo.y(),
                  pads.b.hi.y(), pads.c.lo.y(), pads.c.hi.y());
      EXPECT_GT(pads.a.centre().x(), 0.0);
      EXPECT_LT(pads.b.centre().x(), 0.0);
      EXPECT_LT(pads.c.centre().x(), 0.0);
      EXPECT_LT(pads.b.centre().y() * pads.c.centre().y(), 0.0);
      EXPECT_NEAR(pads.a.centre().y(), 0.0, 1e-9);
    }
  }
}

TEST(GripperGeometryTest, PinchModeMovesOnlyFingersBAndC) {
  const FingerPads basic = FingerPadsOf(Gripper(), 0, GripperMode::kBasic);
  const FingerPads pinch = FingerPadsOf(Gripper(), 0, GripperMode::kPinch);
  const double basic_span = std::abs(basic.b.centre().y() - basic.c.centre().y());
  const double pinch_span = std::abs(pinch.b.centre().y() - pinch.c.centre().y());
  EXPECT_NEAR(basic_span, 0.072, 0.002);  // the palm's finger bases, 2 x 36 mm apart
  EXPECT_GT(std::abs(pinch_span - basic_span), 0.005);  // the scissor axis turned them
  EXPECT_TRUE(pinch.a.lo.isApprox(basic.a.lo) && pinch.a.hi.isApprox(basic.a.hi));
  EXPECT_NEAR(basic.a.hi.z() - basic.a.lo.z(), 0.031, 0.002);  // the distal link's 31 mm box
}

TEST(GripperGeometryTest, PadsOfAModelWithoutTheToolLinkAreAnInputError) {
  EXPECT_THROW(FingerPadsOf(Gripper(), 0, GripperMode::kBasic, "no_such_link"), InputError);
}

}  // namespace
}  // namespace kittwin::robot
