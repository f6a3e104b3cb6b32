#include "task/hand_fit.h"

#include <gtest/gtest.h>

#include "robot/urdf_loader.h"

namespace kittwin::task {
namespace {

// A hand described by its pads alone (frame T, metres): finger A's pad at +x, B and C at -x,
// `bc_y` either side of the closing axis, each `pad_w` wide (along y) and `pad_l` long (z).
robot::FingerPads Pads(double a_face_x, double bc_face_x, double bc_y, double pad_w, double pad_l) {
  robot::FingerPads p;
  p.a.lo = {a_face_x, -pad_w / 2, 0.0};
  p.a.hi = {a_face_x + 0.018, pad_w / 2, pad_l};
  p.b.lo = {bc_face_x - 0.018, bc_y - pad_w / 2, 0.0};
  p.b.hi = {bc_face_x, bc_y + pad_w / 2, pad_l};
  p.c.lo = {bc_face_x - 0.018, -bc_y - pad_w / 2, 0.0};
  p.c.hi = {bc_face_x, -bc_y + pad_w / 2, pad_l};
  return p;
}

TEST(HandFit, LayoutReadsTheSpanOfBAndCAndThePinchOpening) {
  const PadLayout l = PadLayoutOf(Pads(0.06, -0.06, 0.036, 0.03, 0.03),
                                  Pads(0.05, -0.05, 0.017, 0.03, 0.03));
  EXPECT_NEAR(l.bc_centre_span_m, 0.072, 1e-12);  // basic mode's B and C, not pinch mode's
  EXPECT_NEAR(l.pinch_opening_m, 0.10, 1e-12);    // pinch mode's faces, not basic mode's
}

TEST(HandFit, APartReachingAcrossBothPadsCentresIsHeldInBasicMode) {
  const PadLayout l{0.072, 0.10};
  // 53 mm across, 90 mm along (a rounded rectangle): B and C each bear on it with most of a pad.
  EXPECT_FALSE(PinchFor(l, 0.053, 0.090));
  // 30 mm across but 100 mm long (a thin bar): the same, however thin it is.
  EXPECT_FALSE(PinchFor(l, 0.030, 0.100));
}

TEST(HandFit, APartShorterThanTheSpanOfBAndCIsPinched) {
  const PadLayout l{0.072, 0.10};
  EXPECT_TRUE(PinchFor(l, 0.042, 0.042));  // a 42 mm sprocket: only B's and C's inner edges
  EXPECT_TRUE(PinchFor(l, 0.053, 0.053));  // a 53 mm disc: still short of the pads' centres
  EXPECT_TRUE(PinchFor(l, 0.030, 0.030));  // a 30 mm square
}

TEST(HandFit, ShortButTooWideForThePinchOpeningStaysBasic) {
  const PadLayout l{0.072, 0.05};
  EXPECT_FALSE(PinchFor(l, 0.060, 0.065));
  EXPECT_TRUE(PinchFor(l, 0.045, 0.065));
}

TEST(HandFit, TheRuleFollowsTheHandNotAPartSet) {
  // A hand with B and C 40 mm apart holds a 53 mm disc in basic mode; one 120 mm apart pinches
  // a 100 mm disc.
  EXPECT_FALSE(PinchFor(PadLayout{0.040, 0.10}, 0.053, 0.053));
  EXPECT_TRUE(PinchFor(PadLayout{0.120, 0.15}, 0.100, 0.100));
}

TEST(HandFit, TheRobotiqHandPinchesTheSmallPartsAndNotTheLongOnes) {
  const robot::RobotModel g = robot::LoadUrdf("assets/robots/robotiq_3f.urdf");
  const PadLayout l = PadLayoutOf(robot::FingerPadsOf(g, 0, robot::GripperMode::kBasic),
                                  robot::FingerPadsOf(g, 0, robot::GripperMode::kPinch));
  std::printf("B and C %.1f mm apart, pinch opening %.1f mm\n", l.bc_centre_span_m * 1e3,
              l.pinch_opening_m * 1e3);
  EXPECT_NEAR(l.bc_centre_span_m, 0.072, 0.002);  // the palm's finger bases 2 x 36 mm apart
  EXPECT_GT(l.pinch_opening_m, 0.06);
  EXPECT_TRUE(PinchFor(l, 0.042, 0.043));
  EXPECT_FALSE(PinchFor(l, 0.053, 0.090));
  EXPECT_FALSE(PinchFor(l, 0.030, 0.100));
}

TEST(HandFit, HalfOfFingerAsPadHoldsARaisedGrasp) {
  EXPECT_NEAR(RaisedGraspHold(Pads(0.06, -0.06, 0.036, 0.03, 0.031)), 0.0155, 1e-12);
}

}  // namespace
}  // namespace kittwin::task
