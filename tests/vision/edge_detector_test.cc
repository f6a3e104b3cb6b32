// Edge detector: a depth step gives a closed Canny edge at the step, a noisy flat plane gives
// none, edges at filtered-out points are dropped, and no-data pixels are filled from the far side
// (not from flying pixels).
#include "vision/edge_detector.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/rng.h"

namespace kittwin::vision {
namespace {

TEST(EdgeDetectorTest, StepGivesEdgeAtTheStep) {
  cv::Mat1w d(60, 80, uint16_t{900});
  d(cv::Rect(30, 20, 20, 20)) = 870;  // a 30 mm high block
  const cv::Mat1b keep(d.size(), uint8_t{255});
  const auto r = EdgeDetector().Apply(d, keep);
  EXPECT_GT(cv::countNonZero(r.raw(cv::Rect(28, 18, 24, 24))), 60);
  EXPECT_EQ(cv::countNonZero(r.raw(cv::Rect(0, 0, 20, 60))), 0);
  EXPECT_EQ(cv::countNonZero(r.raw(cv::Rect(35, 25, 10, 10))), 0);  // flat top
  // The cleaned edges enclose the block: findContours sees a hole.
  std::vector<std::vector<cv::Point>> c;
  std::vector<cv::Vec4i> h;
  cv::findContours(r.kept.clone(), c, h, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  int holes = 0;
  for (const auto& e : h) holes += e[3] >= 0;
  EXPECT_EQ(holes, 1);
}

TEST(EdgeDetectorTest, NoisyPlaneHasNoEdges) {
  cv::Mat1w d(60, 80);
  Rng rng(3);
  for (int v = 0; v < 60; ++v)
    for (int u = 0; u < 80; ++u) d(v, u) = static_cast<uint16_t>(std::lround(900 + u * 0.8 + rng.Normal(0, 1.7)));
  const auto r = EdgeDetector().Apply(d, cv::Mat1b(d.size(), uint8_t{255}));
  EXPECT_LT(cv::countNonZero(r.raw), 5);
}

TEST(EdgeDetectorTest, EdgesAtFilteredPointsAreDropped) {
  cv::Mat1w d(60, 80, uint16_t{900});
  d(cv::Rect(30, 20, 20, 20)) = 870;
  cv::Mat1b keep(d.size(), uint8_t{255});
  keep(cv::Rect(0, 0, 80, 60)) = 0;
  const auto r = EdgeDetector().Apply(d, keep);
  EXPECT_GT(cv::countNonZero(r.cleaned), 0);
  EXPECT_EQ(cv::countNonZero(r.kept), 0);
}

TEST(EdgeDetectorTest, NoDataIsFilledWithTheFarSide) {
  cv::Mat1w d(60, 80, uint16_t{900});
  d(cv::Rect(30, 20, 20, 20)) = 860;
  d(cv::Rect(50, 20, 4, 20)) = 0;  // a shadow strip beside the block
  EdgeDetector::Params p;
  p.median_px = 1;
  const auto r = EdgeDetector(p).Apply(d, cv::Mat1b(d.size(), uint8_t{255}));
  EXPECT_EQ(r.depth_filled(30, 50), 900);
  EXPECT_EQ(r.depth_filled(30, 53), 900);
  EXPECT_EQ(r.depth_filled(30, 49), 860);
}

// The sensor's flying pixels: single points far beyond the table inside a shadow. The fill
// takes the far side from a 3x3 median, so they are not spread over the shadow (the pit they made
// drew its own edge ring and broke the part's outline in close views).
TEST(EdgeDetectorTest, FlyingPixelsInAShadowAreNotSpread) {
  cv::Mat1w d(60, 80, uint16_t{900});
  d(cv::Rect(30, 20, 20, 20)) = 860;
  d(cv::Rect(50, 20, 4, 20)) = 0;
  d(30, 52) = 960;  // 60 mm beyond the table, alone in the shadow
  d(25, 51) = 990;
  d(35, 54) = 950;  // at the shadow's rim
  EdgeDetector::Params p;
  p.median_px = 1;
  const auto r = EdgeDetector(p).Apply(d, cv::Mat1b(d.size(), uint8_t{255}));
  EXPECT_EQ(r.depth_filled(30, 50), 900);
  EXPECT_EQ(r.depth_filled(26, 51), 900);
  EXPECT_EQ(r.depth_filled(34, 53), 900);
  const auto full = EdgeDetector().Apply(d, cv::Mat1b(d.size(), uint8_t{255}));
  std::vector<std::vector<cv::Point>> c;
  std::vector<cv::Vec4i> h;
  cv::findContours(full.kept.clone(), c, h, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  int holes = 0;
  for (const auto& e : h) holes += e[3] >= 0;
  EXPECT_EQ(holes, 1);
}

TEST(EdgeDetectorTest, ParamsAreChecked) {
  ParamSet s("t: vision");
  s.Set("canny_low_mm", "9");
  s.Set("canny_high_mm", "3");
  EXPECT_THROW(EdgeDetector::Params::Read(s), InputError);
  ParamSet t("t: vision");
  t.Set("clean_kernel_px", "4");
  EXPECT_THROW(EdgeDetector::Params::Read(t), InputError);
}

}  // namespace
}  // namespace kittwin::vision
