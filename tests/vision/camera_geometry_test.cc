// Back-projection: a pixel's point at depth z projects back to the pixel; the horizontal-plane
// intersection and the per-pixel height model agree with it.
#include "vision/camera_geometry.h"

#include <gtest/gtest.h>

#include "common/pose.h"

namespace kittwin::vision {
namespace {

TEST(CameraGeometryTest, ConsistentBackProjection) {
  const CameraIntrinsics K{640, 480, 575.0, 577.0, 319.5, 239.5};
  const Pose X = PoseFromXyzRpy(0.2, -0.1, 0.9, M_PI + 0.2, 0.1, 0.5);
  const HeightModel hm(K, X);
  for (double u : {0.0, 100.5, 319.5, 639.0})
    for (double v : {0.0, 239.5, 479.0}) {
      const Eigen::Vector3d p = BackProject(K, X, u, v, 0.8);
      const Eigen::Vector3d c = X.inverse() * p;
      EXPECT_NEAR(K.fx * c.x() / c.z() + K.cx, u, 1e-9);
      EXPECT_NEAR(K.fy * c.y() / c.z() + K.cy, v, 1e-9);
      EXPECT_NEAR(hm.Height(u, v, 0.8), p.z(), 1e-12);
      const auto q = IntersectHorizontalPlane(K, X, u, v, p.z());
      ASSERT_TRUE(q.has_value());
      EXPECT_NEAR((*q - p).norm(), 0, 1e-9);
    }
  // A plane behind the camera is not hit.
  EXPECT_FALSE(IntersectHorizontalPlane(K, X, 319.5, 239.5, 2.0).has_value());
}

}  // namespace
}  // namespace kittwin::vision
