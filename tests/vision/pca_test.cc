// PCA: the principal axis of a rotated rectangle is its long side, in (-pi/2, pi/2]; a circle
// and a square have no axis (angle 0), so a round part does not make the arm spin.
#include "vision/pca.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace kittwin::vision {
namespace {

std::vector<Eigen::Vector2d> Rect(double a, double b, double yaw, Eigen::Vector2d c) {
  std::vector<Eigen::Vector2d> r;
  const Eigen::Rotation2Dd R(yaw);
  for (const auto& p : {Eigen::Vector2d(-a, -b), Eigen::Vector2d(a, -b), Eigen::Vector2d(a, b),
                        Eigen::Vector2d(-a, b)}) {
    r.push_back(c + R * p);
  }
  return r;
}

TEST(PcaTest, RectangleAxis) {
  for (double yaw : {-3.0, -1.2, -0.3, 0.0, 0.4, 1.5, 2.9}) {
    const Axis a = Pca().Compute(Rect(0.05, 0.02, yaw, {0.3, -0.1}));
    ASSERT_TRUE(a.has_axis);
    double e = std::remainder(a.angle_rad - yaw, M_PI);
    EXPECT_NEAR(e, 0, 1e-9) << yaw;
    EXPECT_GT(a.angle_rad, -M_PI / 2 - 1e-12);
    EXPECT_LE(a.angle_rad, M_PI / 2 + 1e-12);
    EXPECT_NEAR(a.centre.x(), 0.3, 1e-12);
    EXPECT_NEAR(a.ratio, 0.16, 1e-9);  // (b/a)^2
  }
}

TEST(PcaTest, RoundAndSquareHaveNoAxis) {
  std::vector<Eigen::Vector2d> circle;
  for (int i = 0; i < 64; ++i) circle.emplace_back(0.04 * std::cos(i * M_PI / 32), 0.04 * std::sin(i * M_PI / 32));
  const Axis a = Pca().Compute(circle);
  EXPECT_FALSE(a.has_axis);
  EXPECT_EQ(a.angle_rad, 0.0);
  EXPECT_FALSE(Pca().Compute(Rect(0.03, 0.03, 0.4, {0, 0})).has_axis);
  EXPECT_FALSE(Pca().Compute({{0, 0}, {1, 0}}).has_axis);
}

TEST(PcaTest, OrientationOfTheOutlineDoesNotMatter) {
  auto r = Rect(0.05, 0.02, 0.7, {0, 0});
  const Axis a = Pca().Compute(r);
  std::reverse(r.begin(), r.end());
  const Axis b = Pca().Compute(r);
  EXPECT_NEAR(a.angle_rad, b.angle_rad, 1e-12);
}

}  // namespace
}  // namespace kittwin::vision
