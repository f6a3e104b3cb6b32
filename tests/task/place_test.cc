// How the closed loop judges a placed part: seated when its top is sunk by the pocket's depth
// (within seated_margin_m), else in when its offset and turn are within tolerance.
#include "task/place.h"

#include <gtest/gtest.h>

namespace kittwin::task {
namespace {

struct Case {
  Blob hole, seen;
  PlaceParams p;
  Case() {
    hole.centroid_W = {0.5, -0.4};
    hole.top_z_W = 0.100;  // the plate's top
    hole.step_m = -0.010;  // a pocket 10 mm deep
    seen.centroid_W = hole.centroid_W;
  }
};

TEST(JudgePlace, APartSunkByThePocketDepthIsSeatedWhereverItsOutlineReads) {
  Case c;
  c.seen.centroid_W += Eigen::Vector2d(0.003, 0.0);  // reads 3 mm off (inside its own rim)
  c.seen.top_z_W = 0.100 + 0.012 - 0.0095;           // a 12 mm part, sunk 9.5 mm
  const PlaceVerdict v = JudgePlace(c.seen, c.hole, 0.012, 0.2, c.p, 0.00225);
  EXPECT_NEAR(v.sunk_m, 0.0095, 1e-12);
  EXPECT_TRUE(v.seated);
  EXPECT_FALSE(v.within_tolerance);
  EXPECT_TRUE(v.in());
  c.p.seated_check = false;
  EXPECT_FALSE(JudgePlace(c.seen, c.hole, 0.012, 0.2, c.p, 0.00225).in());
}

TEST(JudgePlace, APartOnTheRimIsCorrectedUnlessWithinTolerance) {
  Case c;
  c.seen.top_z_W = 0.100 + 0.012 - 0.004;  // tipped: sunk by only part of the depth
  c.seen.centroid_W += Eigen::Vector2d(0.0, 0.001);
  PlaceVerdict v = JudgePlace(c.seen, c.hole, 0.012, 0.01, c.p, 0.00225);
  EXPECT_FALSE(v.seated);
  EXPECT_NEAR(v.offset_W.y(), -0.001, 1e-12);
  EXPECT_TRUE(v.within_tolerance);  // 1 mm < 1.2 mm, 0.01 rad < 0.03 rad
  EXPECT_FALSE(JudgePlace(c.seen, c.hole, 0.012, -0.05, c.p, 0.00225).in());  // turned too far
  c.seen.centroid_W += Eigen::Vector2d(0.0, 0.001);
  EXPECT_FALSE(JudgePlace(c.seen, c.hole, 0.012, 0.0, c.p, 0.00225).in());  // 2 mm off
}

TEST(JudgePlace, DerivedTolerancesComeFromTheBoxClearanceAndTheHolesSize) {
  Case c;
  c.hole.outline_W = {{0.47, -0.43}, {0.53, -0.43}, {0.53, -0.37}, {0.47, -0.37}};  // 60 mm
  c.p.place_tolerance_m = -1;
  c.p.place_angle_tolerance_rad = -1;
  c.seen.top_z_W = 0.100 + 0.012;  // on the rim: not seated
  c.seen.centroid_W += Eigen::Vector2d(0.0, 0.0011);
  EXPECT_TRUE(JudgePlace(c.seen, c.hole, 0.012, 0.0, c.p, 0.00225).within_tolerance);  // < 1.125
  EXPECT_FALSE(JudgePlace(c.seen, c.hole, 0.012, 0.0, c.p, 0.0020).within_tolerance);  // > 1.0
  // The corners are 42.4 mm out: 0.025 rad moves them 1.06 mm, 0.03 rad 1.27 mm.
  EXPECT_TRUE(JudgePlace(c.seen, c.hole, 0.012, 0.025, c.p, 0.00225).within_tolerance);
  EXPECT_FALSE(JudgePlace(c.seen, c.hole, 0.012, -0.03, c.p, 0.00225).within_tolerance);
}

}  // namespace
}  // namespace kittwin::task
