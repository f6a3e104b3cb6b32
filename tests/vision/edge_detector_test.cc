// Edge detector: a depth step gives a closed Canny edge at the step, a noisy flat plane gives
// none, edges at filtered-out points are dropped, and no-data pixels are filled from the far side
// (not from flying pixels). The 5x5 median (vision/median5.h) equals cv::medianBlur and its
// comparator network is exact on every 0-1 input.
#include "vision/edge_detector.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/rng.h"
#include "vision/median5.h"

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
    for (int u = 0; u < 80; ++u)
      d(v, u) = static_cast<uint16_t>(std::lround(900 + u * 0.8 + rng.Normal(0, 1.7)));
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

// The 0-1 principle: a comparator network selects the median of every input iff it does for
// every input of zeros and ones. All 2^25 of them, 64 at a time (bit j of a word = input j):
// column sorts then the network, with AND as min and OR as max.
TEST(EdgeDetectorTest, MedianNetworkIsExact) {
  using V = uint64_t;
  auto MN = [](V a, V b) { return a & b; };
  auto MX = [](V a, V b) { return a | b; };
  // Bit k of the input index j (j < 64) in every lane: the patterns of the low 6 bits.
  V low[6];
  for (int k = 0; k < 6; ++k) {
    low[k] = 0;
    for (int j = 0; j < 64; ++j)
      if ((j >> k) & 1) low[k] |= V{1} << j;
  }
  uint64_t wrong = 0;
  for (uint32_t w = 0; w < (1u << 19); ++w) {
    V in[25];
    for (int k = 0; k < 25; ++k) in[k] = k < 6 ? low[k] : (((w >> (k - 6)) & 1) ? ~V{0} : V{0});
    V s[5][5];  // s[r][c]: rank r of column c; column c = inputs 5c .. 5c+4
    for (int c = 0; c < 5; ++c) {
      V a[5] = {in[5 * c], in[5 * c + 1], in[5 * c + 2], in[5 * c + 3], in[5 * c + 4]};
      constexpr int kSort5[9][2] = {{0, 1}, {3, 4}, {2, 4}, {2, 3}, {0, 3},
                                    {0, 2}, {1, 4}, {1, 3}, {1, 2}};
      for (const auto& ab : kSort5) {
        const V lo = MN(a[ab[0]], a[ab[1]]);
        a[ab[1]] = MX(a[ab[0]], a[ab[1]]);
        a[ab[0]] = lo;
      }
      for (int r = 0; r < 5; ++r) s[r][c] = a[r];
    }
    const V s0_0 = s[0][0], s0_1 = s[0][1], s0_2 = s[0][2], s0_3 = s[0][3], s0_4 = s[0][4];
    const V s1_0 = s[1][0], s1_1 = s[1][1], s1_2 = s[1][2], s1_3 = s[1][3], s1_4 = s[1][4];
    const V s2_0 = s[2][0], s2_1 = s[2][1], s2_2 = s[2][2], s2_3 = s[2][3], s2_4 = s[2][4];
    const V s3_0 = s[3][0], s3_1 = s[3][1], s3_2 = s[3][2], s3_3 = s[3][3], s3_4 = s[3][4];
    const V s4_0 = s[4][0], s4_1 = s[4][1], s4_2 = s[4][2], s4_3 = s[4][3], s4_4 = s[4][4];
#include "vision/median5_network.inc"
    V expected = 0;
    for (int j = 0; j < 64; ++j)
      if (std::popcount((w << 6) | static_cast<uint32_t>(j)) >= 13) expected |= V{1} << j;
    wrong += std::popcount(median25 ^ expected);
  }
  EXPECT_EQ(wrong, 0u);
}

TEST(EdgeDetectorTest, Median5EqualsOpenCv) {
  Rng rng(5);
  for (const cv::Size size :
       {cv::Size(1, 1), cv::Size(2, 3), cv::Size(5, 5), cv::Size(7, 2), cv::Size(31, 9),
        cv::Size(33, 17), cv::Size(64, 40), cv::Size(97, 61), cv::Size(640, 480)}) {
    for (int range : {3, 300, 65536}) {
      cv::Mat1w src(size);
      for (int y = 0; y < src.rows; ++y)
        for (int x = 0; x < src.cols; ++x)
          src(y, x) = static_cast<uint16_t>(std::min<int64_t>(65535, rng.UniformInt(0, range - 1)));
      cv::Mat expected;
      cv::medianBlur(src, expected, 5);
      cv::Mat1w got;
      MedianBlur5(src, got);
      ASSERT_EQ(cv::norm(got, expected, cv::NORM_INF), 0) << size << " range " << range;
      // The same after a reuse of dst and with one OpenCV thread.
      const int threads = cv::getNumThreads();
      cv::setNumThreads(1);
      MedianBlur5(src, got);
      cv::setNumThreads(threads);
      ASSERT_EQ(cv::norm(got, expected, cv::NORM_INF), 0) << size << " range " << range;
    }
  }
}

TEST(EdgeDetectorTest, SobelOfDepthEqualsOpenCv) {
  Rng rng(7);
  for (const cv::Size size :
       {cv::Size(2, 2), cv::Size(3, 5), cv::Size(17, 9), cv::Size(640, 480)}) {
    for (int range : {50, 3000, 65536}) {
      cv::Mat1w d(size);
      for (int y = 0; y < d.rows; ++y)
        for (int x = 0; x < d.cols; ++x)
          d(y, x) = static_cast<uint16_t>(std::min<int64_t>(65535, rng.UniformInt(0, range - 1)));
      cv::Mat d16, ex, ey;
      d.convertTo(d16, CV_16S);
      cv::Sobel(d16, ex, CV_16S, 1, 0, 3);
      cv::Sobel(d16, ey, CV_16S, 0, 1, 3);
      cv::Mat1s gx, gy;
      Sobel3OfDepth(d, gx, gy);
      ASSERT_EQ(cv::norm(gx, ex, cv::NORM_INF), 0) << size << " range " << range;
      ASSERT_EQ(cv::norm(gy, ey, cv::NORM_INF), 0) << size << " range " << range;
    }
  }
}

}  // namespace
}  // namespace kittwin::vision
