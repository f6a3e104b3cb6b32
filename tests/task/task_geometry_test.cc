#include "task/task_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kittwin::task {
namespace {

TEST(TaskGeometry, DownRotationPointsTheFlangeDown) {
  const Eigen::Matrix3d R = DownRotation(0.7);
  EXPECT_TRUE((R * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(std::cos(0.7), std::sin(0.7), 0)));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(TaskGeometry, CameraAndToolLandWhereAsked) {
  Pose X_FC = Pose::Identity();
  X_FC.translation() = Eigen::Vector3d(0, 0.095, 0.035);
  const Eigen::Vector3d p(0.6, 0.2, 0.7);
  const Pose X_WF = FlangeForCamera(p, 1.1, X_FC);
  EXPECT_TRUE((X_WF * X_FC).translation().isApprox(p));
  EXPECT_TRUE(((X_WF * X_FC).linear() * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
  Pose X_FT = Pose::Identity();
  X_FT.translation() = Eigen::Vector3d(0, 0, 0.1575);
  const Pose X_WF2 = FlangeForTool(p, -0.3, X_FT);
  EXPECT_TRUE((X_WF2 * X_FT).translation().isApprox(p));
  EXPECT_NEAR(X_WF2.translation().z(), 0.7 + 0.1575, 1e-12);
}

TEST(TaskGeometry, GraspClosesAcrossThePrincipalAxis) {
  for (double axis : {0.0, 0.5, -1.2, 1.5}) {
    const double yaw = GraspYaw(axis, "x", 0.0);
    const Eigen::Vector2d closing(std::cos(yaw), std::sin(yaw));  // flange x
    EXPECT_NEAR(closing.dot(Eigen::Vector2d(std::cos(axis), std::sin(axis))), 0.0, 1e-12);
    EXPECT_LE(std::abs(yaw), M_PI / 2 + 1e-12);  // the representative nearest 0
    const double yaw_y = GraspYaw(axis, "y", 0.0);
    const Eigen::Vector3d fy = DownRotation(yaw_y) * Eigen::Vector3d::UnitY();
    EXPECT_NEAR(fy.head<2>().dot(Eigen::Vector2d(std::cos(axis), std::sin(axis))), 0.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(GraspYaw(std::nullopt, "x", 0.4), 0.4);
  EXPECT_NEAR(GraspYaw(0.0, "x", 3.0), 3 * M_PI / 2 - M_PI, 1e-12);  // pi/2 (mod pi) nearest 3.0
}

TEST(TaskGeometry, WrapNear) {
  EXPECT_NEAR(WrapNear(0.1, 6.0, 2 * M_PI), 0.1 + 2 * M_PI, 1e-12);
  EXPECT_NEAR(WrapNear(M_PI / 2, 3.0, M_PI), M_PI / 2, 1e-12);
  EXPECT_NEAR(WrapNear(-1.0, 2.5, M_PI), -1.0 + M_PI, 1e-12);
}

TEST(TaskGeometry, CarriedOffsetIsThePapersAxisSwapForAQuarterTurn) {
  // Turned by -90 degrees between grasping and placing: an x shift corrects along y, a y shift
  // along x (Rz(-90) (dx, dy) = (dy, -dx)).
  const Eigen::Vector2d c = CarriedOffset({0.003, 0.001}, 0.2, 0.2 - M_PI / 2);
  EXPECT_NEAR(c.x(), 0.001, 1e-12);
  EXPECT_NEAR(c.y(), -0.003, 1e-12);
  EXPECT_TRUE(CarriedOffset({0.002, 0.0}, 1.0, 1.0).isApprox(Eigen::Vector2d(0.002, 0.0)));
}

TEST(TaskGeometry, WidthAcrossTheAxis) {
  const std::vector<Eigen::Vector2d> rect = {{0, 0}, {0.09, 0}, {0.09, 0.05}, {0, 0.05}};
  EXPECT_NEAR(WidthAcross(rect, 0.0), 0.05, 1e-12);        // axis along x: the 5 cm side
  EXPECT_NEAR(WidthAcross(rect, M_PI / 2), 0.09, 1e-12);   // axis along y
  EXPECT_NEAR(WidthAcross(rect, M_PI), 0.05, 1e-12);       // an axis has no direction
  EXPECT_NEAR(WidthAcross(rect, M_PI / 4), (0.09 + 0.05) / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(WidthAcross({}, 0.3), 0.0);
}

}  // namespace
}  // namespace kittwin::task
