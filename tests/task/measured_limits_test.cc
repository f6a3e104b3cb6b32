#include "task/measured_limits.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kittwin::task {
namespace {

TEST(MeasuredLimits, SettledIsAMoveTwoLooksCannotTellFromNone) {
  // A close look 0.60 m over a part's top with fx 583 px: a pixel covers 1.03 mm there.
  const double pixel = 0.60 / 583;
  EXPECT_NEAR(SettledShift(pixel), std::sqrt(2.0) * pixel, 1e-15);
  EXPECT_NEAR(SettledShift(pixel), 0.00146, 0.00001);
  // A camera twice as fine (or twice as near) settles at half the move: no part enters it.
  EXPECT_NEAR(SettledShift(pixel / 2), SettledShift(pixel) / 2, 1e-15);
  EXPECT_EQ(SettledShift(-1.0), 0.0);
}

TEST(MeasuredLimits, DriftIsTheRatioOfTheLastTwoMoves) {
  EXPECT_NEAR(DriftFraction({0.002, 0.0}, {0.004, 0.0}), 0.5, 1e-12);
  EXPECT_NEAR(DriftFraction({0.0, 0.001}, {0.004, 0.0}), 0.25, 1e-12);  // lengths, not directions
  EXPECT_EQ(DriftFraction({0.005, 0.0}, {0.002, 0.0}), 1.0);             // growing: at most all of it
  EXPECT_EQ(DriftFraction({0.002, 0.0}, Eigen::Vector2d::Zero()), 0.0);  // no earlier move
}

}  // namespace
}  // namespace kittwin::task
