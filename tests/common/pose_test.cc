#include "common/pose.h"

#include <gtest/gtest.h>

namespace kittwin {
namespace {

TEST(PoseTest, RpyRoundTrip) {
  const Pose X = PoseFromXyzRpy(0.1, -0.2, 0.3, 0.4, -0.5, 2.6);
  const Eigen::Vector3d rpy = RpyFromRotation(X.linear());
  EXPECT_NEAR(rpy.x(), 0.4, 1e-12);
  EXPECT_NEAR(rpy.y(), -0.5, 1e-12);
  EXPECT_NEAR(rpy.z(), 2.6, 1e-12);
}

TEST(PoseTest, RowMajorRoundTripAndLayout) {
  const Pose X = PoseFromXyzRpy(1, 2, 3, 0, 0, M_PI / 2);
  const auto m = ToRowMajor(X);
  EXPECT_DOUBLE_EQ(m[3], 1.0);  // translation in the last column
  EXPECT_DOUBLE_EQ(m[7], 2.0);
  EXPECT_DOUBLE_EQ(m[11], 3.0);
  EXPECT_DOUBLE_EQ(m[15], 1.0);
  EXPECT_TRUE(FromRowMajor(m).isApprox(X, 1e-15));
}

TEST(PoseTest, AngleBetween) {
  EXPECT_NEAR(AngleBetween(PoseFromXyzRpy(0, 0, 0, 0, 0, 0.3).linear(),
                           PoseFromXyzRpy(0, 0, 0, 0, 0, -0.2).linear()),
              0.5, 1e-12);
}

TEST(PoseTest, YawIsTheAngleOfTheXAxisAboutZ) {
  EXPECT_NEAR(Yaw(PoseFromXyzRpy(1, 2, 3, 0, 0, 0.7)), 0.7, 1e-15);
  EXPECT_NEAR(Yaw(PoseFromXyzRpy(0, 0, 0, 0, 0, -3.0).linear()), -3.0, 1e-15);
  // A flange pointing down (turned half a turn about x) keeps the yaw of its x axis.
  EXPECT_NEAR(Yaw(PoseFromXyzRpy(0, 0, 0, M_PI, 0, 1.2)), 1.2, 1e-15);
}

}  // namespace
}  // namespace kittwin
