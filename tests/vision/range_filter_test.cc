// Range filter: the gripper (nearer than 55 cm), the floor (more than 15 cm beyond the first
// object) and no-data pixels are dropped; the first object's range is found.
#include "vision/range_filter.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "common/error.h"

namespace kittwin::vision {
namespace {

CameraIntrinsics K() { return {64, 48, 60.0, 60.0, 31.5, 23.5}; }

TEST(RangeFilterTest, DropsNearFarAndNoData) {
  cv::Mat1w d(48, 64, uint16_t{850});      // table at 0.85 m
  d(cv::Rect(20, 20, 10, 10)) = 800;        // an object at 0.80 m
  d(cv::Rect(0, 0, 64, 5)) = 300;           // the gripper at 0.30 m
  d(cv::Rect(0, 40, 64, 8)) = 1500;         // the floor at 1.5 m
  d(cv::Rect(50, 20, 3, 3)) = 0;            // no data
  const RangeFilter f;
  const auto r = f.Apply(d, K());
  EXPECT_NEAR(r.first_range_m, 0.80, 0.01);  // its pixels are off the axis
  EXPECT_EQ(r.keep(25, 25), 255);   // object
  EXPECT_EQ(r.keep(30, 10), 255);   // table
  EXPECT_EQ(r.keep(2, 10), 0);      // gripper
  EXPECT_EQ(r.keep(45, 10), 0);     // floor
  EXPECT_EQ(r.keep(21, 51), 0);     // no data
  EXPECT_EQ(r.kept, cv::countNonZero(r.keep));
  EXPECT_NEAR(r.near_mm, 550, 1e-9);
  EXPECT_NEAR(r.far_mm, r.first_range_m * 1000 + 150, 1e-9);
}

TEST(RangeFilterTest, RangeIsAlongTheRay) {
  // A plane at z = 0.9 m: corner pixels are farther along their rays than the centre.
  cv::Mat1w d(48, 64, uint16_t{900});
  RangeFilter::Params p;
  p.beyond_first_m = 0.01;
  const auto r = RangeFilter(p).Apply(d, K());
  EXPECT_NEAR(r.first_range_m, 0.9, 0.002);
  EXPECT_EQ(r.keep(24, 32), 255);
  EXPECT_EQ(r.keep(0, 0), 0);  // range 0.9 * sqrt(1 + 0.52^2 + 0.39^2) ~ 1.08 m
}

TEST(RangeFilterTest, NothingBeyondTheNearCut) {
  cv::Mat1w d(48, 64, uint16_t{400});
  const auto r = RangeFilter().Apply(d, K());
  EXPECT_EQ(r.kept, 0);
  EXPECT_EQ(r.first_range_m, 0);
}

TEST(RangeFilterTest, ParamsAreDeclared) {
  ParamSet s("t: vision");
  s.Set("near_cut_m", "0.4");
  s.Set("beyond_first_m", "0.2");
  const auto p = RangeFilter::Params::Read(s);
  EXPECT_DOUBLE_EQ(p.near_cut_m, 0.4);
  EXPECT_DOUBLE_EQ(p.beyond_first_m, 0.2);
  s.Set("beyond_first_m", "-1");
  EXPECT_THROW(RangeFilter::Params::Read(s), InputError);
}

}  // namespace
}  // namespace kittwin::vision
