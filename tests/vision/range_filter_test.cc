// Range filter: the gripper (nearer than 55 cm), the floor (more than 15 cm beyond the first
// object) and no-data pixels are dropped; the first object's range is found (the same bin as a
// histogram of whole-mm ranges gives, on random frames); the kept mask is cv::inRange's.
#include "vision/range_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "common/error.h"
#include "common/rng.h"

namespace kittwin::vision {
namespace {

CameraIntrinsics K() { return {64, 48, 60.0, 60.0, 31.5, 23.5}; }

TEST(RangeFilterTest, DropsNearFarAndNoData) {
  cv::Mat1w d(48, 64, uint16_t{850});  // table at 0.85 m
  d(cv::Rect(20, 20, 10, 10)) = 800;   // an object at 0.80 m
  d(cv::Rect(0, 0, 64, 5)) = 300;      // the gripper at 0.30 m
  d(cv::Rect(0, 40, 64, 8)) = 1500;    // the floor at 1.5 m
  d(cv::Rect(50, 20, 3, 3)) = 0;       // no data
  const RangeFilter f;
  const auto r = f.Apply(d, K());
  EXPECT_NEAR(r.first_range_m, 0.80, 0.01);  // its pixels are off the axis
  EXPECT_EQ(r.keep(25, 25), 255);            // object
  EXPECT_EQ(r.keep(30, 10), 255);            // table
  EXPECT_EQ(r.keep(2, 10), 0);               // gripper
  EXPECT_EQ(r.keep(45, 10), 0);              // floor
  EXPECT_EQ(r.keep(21, 51), 0);              // no data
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

// The first object's bin against its definition: a histogram of the ranges beyond the near cut
// in whole mm, the first bin where the count from the nearest reaches first_object_pixels.
TEST(RangeFilterTest, FirstObjectIsTheHistogramBin) {
  Rng rng(3);
  const CameraIntrinsics k{64, 48, 60.0, 60.0, 31.5, 23.5};
  for (int trial = 0; trial < 60; ++trial) {
    cv::Mat1w d(48, 64);
    const int lo = static_cast<int>(rng.UniformInt(0, 900)),
              span = static_cast<int>(rng.UniformInt(1, 800));
    for (int v = 0; v < d.rows; ++v)
      for (int u = 0; u < d.cols; ++u)
        d(v, u) = rng.Uniform(0, 1) < 0.1 ? 0 : static_cast<uint16_t>(lo + rng.UniformInt(0, span));
    RangeFilter::Params p;
    p.first_object_pixels = static_cast<int>(rng.UniformInt(1, 3000));
    const auto r = RangeFilter(p).Apply(d, k);
    // The definition, on the same float ranges.
    std::vector<int> hist(20000, 0);
    const float near_f = static_cast<float>(p.near_cut_m * 1000.0);
    for (int v = 0; v < d.rows; ++v) {
      for (int u = 0; u < d.cols; ++u) {
        const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
        const float range =
            static_cast<float>(d(v, u)) * static_cast<float>(std::sqrt(1.0 + x * x + y * y));
        if (range > 0 && range >= near_f) ++hist[std::min(19999, static_cast<int>(range))];
      }
    }
    int acc = 0, bin = -1;
    for (int i = 0; i < 20000 && bin < 0; ++i)
      if ((acc += hist[i]) >= p.first_object_pixels) bin = i;
    EXPECT_EQ(r.first_range_m, bin < 0 ? 0.0 : bin / 1000.0) << "trial " << trial;
  }
}

// RangeFilter::InRange equals cv::inRange on the float ranges, also for ranges a few float steps
// around both bounds (bounds that a float does not hold exactly).
TEST(RangeFilterTest, BetweenEqualsInRange) {
  const CameraIntrinsics k{64, 48, 60.0, 60.0, 31.5, 23.5};
  cv::Mat1w d(48, 64);
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u) d(v, u) = static_cast<uint16_t>((u * 37 + v * 101) % 1400);
  // The float ranges the filter compares (as RangeMm computes them).
  cv::Mat1f range(d.size());
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) {
      const double x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy;
      range(v, u) =
          static_cast<float>(d(v, u)) * static_cast<float>(std::sqrt(1.0 + x * x + y * y));
    }
  }
  std::vector<double> bounds = {0.0, 1e-3, 550.0, 1023.3, 0.1 + 0.2 + 700};
  for (int i = 0; i < 40; ++i) bounds.push_back(range(i, i + 3));  // values of the image itself
  for (double lo : bounds) {
    for (double hi : bounds) {
      cv::Mat1b expected;
      cv::inRange(range, std::max(lo, 1e-3), hi, expected);
      const cv::Mat1b got = RangeFilter::InRange(d, k, lo, hi);
      ASSERT_EQ(cv::countNonZero(got != expected), 0) << lo << " " << hi;
    }
  }
  // Ranges within a few float steps of a bound that a float does not hold.
  const double b = 1023.3;
  cv::Mat1f near_b(1, 9);
  float x = static_cast<float>(b);
  for (int j = 0; j < 4; ++j) x = std::nextafter(x, -std::numeric_limits<float>::infinity());
  for (int j = 0; j < 9; ++j, x = std::nextafter(x, std::numeric_limits<float>::infinity()))
    near_b(0, j) = x;
  for (const auto& [lo, hi] : {std::pair{b, 2000.0}, std::pair{1.0, b}}) {
    cv::Mat1b expected;
    cv::inRange(near_b, lo, hi, expected);
    for (int j = 0; j < 9; ++j) {
      const bool in =
          near_b(0, j) >= static_cast<float>(lo) && near_b(0, j) <= static_cast<float>(hi);
      EXPECT_EQ(expected(0, j) != 0, in) << "OpenCV compares with float bounds";
    }
  }
}

}  // namespace
}  // namespace kittwin::vision
