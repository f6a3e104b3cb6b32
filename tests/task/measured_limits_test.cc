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

TEST(MeasuredLimits, APlacedPartMayBeLeftHalfTheClearanceOffAndTurnedLessTheLargerItIs) {
  EXPECT_NEAR(PlaceShiftTolerance(0.00225), 0.001125, 1e-15);  // the paper's 4-5 mm gap
  EXPECT_EQ(PlaceShiftTolerance(-0.001), 0.0);
  // A 60 mm square's corners are 42.4 mm out: a turn of 1.125 / 42.4 rad moves them 1.125 mm.
  const std::vector<Eigen::Vector2d> big{{-0.03, -0.03}, {0.03, -0.03}, {0.03, 0.03}, {-0.03, 0.03}};
  const double t_big = PlaceTurnTolerance(0.001125, big, Eigen::Vector2d::Zero());
  EXPECT_NEAR(t_big, std::atan2(0.001125, 0.03 * std::sqrt(2.0)), 1e-12);
  std::vector<Eigen::Vector2d> small = big;
  for (Eigen::Vector2d& q : small) q /= 3.0;  // a 20 mm square turns three times as far
  EXPECT_NEAR(PlaceTurnTolerance(0.001125, small, Eigen::Vector2d::Zero()),
              std::atan2(0.001125, 0.01 * std::sqrt(2.0)), 1e-12);
  EXPECT_GT(PlaceTurnTolerance(0.001125, small, Eigen::Vector2d::Zero()), 2.9 * t_big);
  EXPECT_TRUE(std::isinf(PlaceTurnTolerance(0.001, {}, Eigen::Vector2d::Zero())));
}

}  // namespace
}  // namespace kittwin::task
