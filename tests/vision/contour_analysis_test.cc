// Contour analysis: the metric description of an outline (area in m^2 from W points, centroid
// back-projected, Hu moments) and every named rejection rule on hand-made candidates.
#include "vision/contour_analysis.h"

#include <gtest/gtest.h>

#include "synthetic_scene.h"

namespace kittwin::vision {
namespace {

const CameraIntrinsics kK{640, 480, 580.0, 580.0, 319.5, 239.5};

std::vector<cv::Point> Square(int x, int y, int side) {
  std::vector<cv::Point> c;
  for (int i = 0; i < side; ++i) c.emplace_back(x + i, y);
  for (int i = 0; i < side; ++i) c.emplace_back(x + side, y + i);
  for (int i = 0; i < side; ++i) c.emplace_back(x + side - i, y + side);
  for (int i = 0; i < side; ++i) c.emplace_back(x, y + side - i);
  return c;
}

Candidate Good(int x = 300, int y = 220, int side = 40) {
  Candidate c;
  c.region = Square(x + 2, y + 2, side - 4);
  c.outline = Square(x, y, side);
  c.h_in = 0.03;
  c.h_out = 0.0;
  c.n_in = c.n_out = 100;
  c.kept_in = c.kept_out = 1.0;
  c.refined = true;
  return c;
}

TEST(ContourAnalysisTest, MetricAreaAndCentroidFromTheOuterPlane) {
  const Pose X = testing::LookDown(0.1, 0.2, 0.9);
  const ContourAnalysis a;
  const Detection d = a.Describe(Square(300, 220, 58), kK, X, ViewKind::kObjects, 0.03);
  // 58 px at 0.87 m: 58 * 0.87 / 580 = 87 mm side; plus the half-pixel strip.
  const double side = 58 * 0.87 / 580;
  EXPECT_NEAR(d.area_m2, side * side + 0.5 * 0.87 / 580 * 4 * side, 2e-6);
  EXPECT_NEAR(d.centroid_W.z(), 0.03, 1e-9);
  const double cx = (329 - 319.5) * 0.87 / 580, cy = (249 - 239.5) * 0.87 / 580;
  EXPECT_NEAR(d.centroid_W.x(), 0.1 + cx, 1e-4);
  EXPECT_NEAR(d.centroid_W.y(), 0.2 - cy, 1e-4);
  EXPECT_FALSE(d.has_axis);  // a square
  EXPECT_NEAR(d.hu[0], 1.0 / 6.0, 0.01);  // Hu 1 of a square
}

TEST(ContourAnalysisTest, EachRuleHasItsName) {
  const Pose X = testing::LookDown(0, 0, 0.9);
  std::vector<Candidate> c;
  c.push_back(Good());                        // accepted
  c.push_back(Good(0, 100));                  // border
  c.back().touches_border = true;
  c.push_back(Good(100, 100));                // no_data
  c.back().n_out = 2;
  c.push_back(Good(100, 300));                // filtered (the gripper)
  c.back().kept_out = 0.1;
  c.push_back(Good(400, 100));                // wrong_step (sunk)
  c.back().h_in = -0.02;
  c.push_back(Good(400, 300));                // occluded (the arm over its rim)
  c.back().occluded = 0.2;
  c.push_back(Good(450, 300));                // not_closed
  c.back().refined = false;
  c.back().outline.clear();
  c.push_back(Good(200, 100, 8));             // too_small
  c.push_back(Good(150, 150, 150));           // too_large
  Candidate thin = Good(500, 400);
  thin.outline = {{500, 400}, {560, 400}, {560, 403}, {500, 403}};
  c.push_back(thin);                          // thin
  c.push_back(Good(305, 225, 30));            // duplicate (inside the first)
  const auto r = ContourAnalysis().Analyse(c, kK, X, ViewKind::kObjects, 5);
  ASSERT_EQ(r.detections.size(), 1u);
  EXPECT_EQ(r.detections[0].id, 5);
  std::vector<std::string> rules;
  for (const auto& e : r.rejected) rules.push_back(e.rule);
  EXPECT_EQ(rules, (std::vector<std::string>{"border", "no_data", "filtered", "wrong_step",
                                             "occluded", "not_closed", "too_small", "too_large",
                                             "thin", "duplicate"}));
}

TEST(ContourAnalysisTest, HolesWantASunkRegion) {
  const Pose X = testing::LookDown(0, 0, 0.9);
  Candidate c = Good();
  EXPECT_TRUE(ContourAnalysis().Analyse({c}, kK, X, ViewKind::kHoles).detections.empty());
  c.h_in = 0.01;
  c.h_out = 0.03;
  const auto r = ContourAnalysis().Analyse({c}, kK, X, ViewKind::kHoles);
  ASSERT_EQ(r.detections.size(), 1u);
  EXPECT_NEAR(r.detections[0].plane_z_W, 0.03, 1e-12);  // the plate's top face
}

TEST(ContourAnalysisTest, PolygonAreaAndHu) {
  const std::vector<Eigen::Vector3d> sq{{0, 0, 0}, {0.01, 0, 0}, {0.01, 0.01, 0}, {0, 0.01, 0}};
  EXPECT_NEAR(PolygonArea(sq), 1e-4, 1e-12);
  std::vector<Eigen::Vector3d> big;
  for (const auto& p : sq) big.push_back(p * 3 + Eigen::Vector3d(1, 2, 0));
  const auto a = HuMoments(sq), b = HuMoments(big);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(a[i], b[i], 1e-6);  // scale and translation invariant
}

}  // namespace
}  // namespace kittwin::vision
