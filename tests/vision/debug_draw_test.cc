// Debug pictures: each drawing has the expected size and draws something where it should.
#include "vision/debug_draw.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "synthetic_scene.h"

namespace kittwin::vision {
namespace {

Detection Square(int id, int x, int y) {
  Detection d;
  d.id = id;
  d.contour = {{x, y}, {x + 40, y}, {x + 40, y + 20}, {x, y + 20}};
  d.centroid_px = {x + 20.0, y + 10.0};
  return d;
}

TEST(DebugDrawTest, DepthPictureAndDetections) {
  cv::Mat1w depth(100, 120, uint16_t{900});
  depth(cv::Rect(10, 10, 20, 20)) = 800;
  depth(cv::Rect(0, 0, 5, 5)) = 0;
  cv::Mat pic = DepthPicture(depth);
  ASSERT_EQ(pic.type(), CV_8UC3);
  EXPECT_GT(pic.at<cv::Vec3b>(15, 15)[0], pic.at<cv::Vec3b>(50, 50)[0]);  // near is brighter
  EXPECT_EQ(pic.at<cv::Vec3b>(1, 1)[0], 0);                                // no data is black
  DrawDetections(pic, {Square(1, 30, 40)}, {{ViewKind::kObjects, {{70, 70}, {90, 70}, {90, 90}}, "border", ""}});
  EXPECT_EQ(pic.at<cv::Vec3b>(40, 50), cv::Vec3b(0, 220, 0));
}

TEST(DebugDrawTest, MatchesSideBySide) {
  const cv::Mat a(100, 120, CV_8UC3, cv::Scalar::all(0));
  MatchResult m;
  m.matches.push_back({1, 2, 0.1});
  const cv::Mat two = DrawMatches(a, {Square(1, 10, 10)}, a, {Square(2, 50, 50)}, m, false);
  EXPECT_EQ(two.cols, 240);
  const cv::Mat one = DrawMatches(a, {Square(1, 10, 10)}, a, {Square(2, 50, 50)}, m, true);
  EXPECT_EQ(one.cols, 120);
  EXPECT_GT(cv::countNonZero(one.reshape(1)), 0);
}

TEST(DebugDrawTest, PcaAndIcp) {
  const auto K = testing::DefaultIntrinsics();
  const Pose X = testing::LookDown(0, 0, 0.9);
  Detection d;
  for (const auto& p : testing::Ring{{-0.05, -0.02}, {0.05, -0.02}, {0.05, 0.02}, {-0.05, 0.02}})
    d.contour_W.emplace_back(p.x(), p.y(), 0.0);
  d.contour = {{260, 220}, {380, 220}, {380, 260}, {260, 260}};
  d.has_axis = true;
  cv::Mat pic(K.height, K.width, CV_8UC3, cv::Scalar::all(0));
  DrawPca(pic, {d}, K, X);
  EXPECT_EQ(pic.at<cv::Vec3b>(240, 340), cv::Vec3b(0, 0, 255));  // major axis along +x
  IcpResult r;
  r.source = {{0.01, 0}, {0, 0.01}};
  r.target = {{0.02, 0}, {0, 0.02}};
  const cv::Mat icp = DrawIcp(r);
  EXPECT_EQ(icp.cols, 2 * icp.rows);
}

}  // namespace
}  // namespace kittwin::vision
