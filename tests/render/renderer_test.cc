// Renderer against analytic geometry: planes at known distances and poses, a box of known size
// (edges at the projected pixel within 1 px), colour, the mesh cache and bad input.
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "test_scenes.h"

namespace kittwin::render {
namespace {

using testing::Box;
using testing::Carmine;
using testing::LookDown;
using testing::Plane;

Renderer& Shared() {
  static Renderer renderer;  // one context for the whole program, as in the twin
  return renderer;
}

// Analytic depth (camera z) of the plane through p_W with normal n_W at pixel (u, v).
double PlaneDepth(const Pose& X_WC, const CameraIntrinsics& K, const Eigen::Vector3d& p_W,
                  const Eigen::Vector3d& n_W, int u, int v) {
  const Eigen::Vector3d n_C = X_WC.linear().transpose() * n_W;
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  const Eigen::Vector3d r((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
  return n_C.dot(p_C) / n_C.dot(r);
}

TEST(Renderer, FrontoParallelPlaneIsExactEverywhere) {
  const geometry::TriangleMesh plane = Plane(10.0);
  const CameraIntrinsics K = Carmine();
  for (double d : {0.35, 0.6, 1.0, 1.4, 2.0}) {
    const RenderedView view =
        Shared().Render({{&plane, Pose::Identity(), {1, 1, 1}}}, LookDown(d), K);
    double worst = 0;
    for (float z : view.depth_m) worst = std::max(worst, std::abs(z - d));
    EXPECT_LT(worst, 1e-5) << "at " << d << " m";
    EXPECT_EQ(view.backface_pixels, 0);
  }
}

TEST(Renderer, TiltedPlaneMatchesRayIntersectionWithOffCentrePrincipalPoint) {
  const geometry::TriangleMesh plane = Plane(10.0);
  CameraIntrinsics K = Carmine();
  K.cx = 301.7;  // off-centre principal point and unequal focal lengths: exact projection
  K.cy = 251.2;
  K.fy = K.fx * 0.98;
  const Pose X_WP = PoseFromXyzRpy(0.02, -0.03, 0.01, 0.35, -0.25, 0.4);
  const Pose X_WC = LookDown(1.0) * PoseFromXyzRpy(0.01, 0.02, 0, 0.05, -0.08, 0.3);
  const RenderedView view = Shared().Render({{&plane, X_WP, {1, 1, 1}}}, X_WC, K);
  const Eigen::Vector3d p_W = X_WP.translation(), n_W = X_WP.linear().col(2);
  double worst = 0;
  int checked = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const double z = PlaneDepth(X_WC, K, p_W, n_W, u, v);
      ASSERT_GT(view.depth(u, v), 0.0f) << u << "," << v;
      worst = std::max(worst, std::abs(view.depth(u, v) - z));
      ++checked;
    }
  EXPECT_EQ(checked, K.width * K.height);
  EXPECT_LT(worst, 2e-5);  // 0.02 mm; the sensor-model tests ask 0.5 mm of the uint16 output
}

TEST(Renderer, BoxEdgesLandOnTheProjectedPixels) {
  const geometry::TriangleMesh plane = Plane(10.0);
  const Eigen::Vector3d size(0.12, 0.07, 0.05);
  const geometry::TriangleMesh box = Box(size);
  CameraIntrinsics K = Carmine();
  K.cx = 330.4;
  K.cy = 228.9;
  const Pose X_WB = PoseFromXyzRpy(0.013, -0.021, size.z() / 2, 0, 0, 0);
  const double h = 0.8;
  const Pose X_WC = LookDown(h);
  const RenderedView view = Shared().Render(
      {{&plane, Pose::Identity(), {0.5f, 0.5f, 0.5f}}, {&box, X_WB, {0.9f, 0.2f, 0.1f}}}, X_WC, K);
  // The top face's corners projected: the camera looks straight down so it is an axis-aligned
  // rectangle in the image; the sides are not visible from a camera above the top face.
  const Pose X_CW = X_WC.inverse();
  const Eigen::Vector3d c0 =
      X_CW * (X_WB * Eigen::Vector3d(-size.x() / 2, size.y() / 2, size.z() / 2));
  const Eigen::Vector3d c1 =
      X_CW * (X_WB * Eigen::Vector3d(size.x() / 2, -size.y() / 2, size.z() / 2));
  const double u0 = K.fx * c0.x() / c0.z() + K.cx, v0 = K.fy * c0.y() / c0.z() + K.cy;
  const double u1 = K.fx * c1.x() / c1.z() + K.cx, v1 = K.fy * c1.y() / c1.z() + K.cy;
  ASSERT_LT(u0, u1);
  ASSERT_LT(v0, v1);
  const double top = h - size.z();
  int inside = 0, outside = 0;
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      // Pixel centres more than half a pixel (+ a float margin) from the projected edges must
      // be classified exactly: the edges are within 0.51 px of the projection (the issue asks 1).
      const double m = 0.51;
      const bool in = u > u0 + m && u < u1 - m && v > v0 + m && v < v1 - m;
      const bool out = u < u0 - m || u > u1 + m || v < v0 - m || v > v1 + m;
      if (in) {
        ++inside;
        EXPECT_NEAR(view.depth(u, v), top, 1e-5) << u << "," << v;
      } else if (out) {
        ++outside;
        EXPECT_NEAR(view.depth(u, v), h, 1e-5) << u << "," << v;
      }
    }
  EXPECT_GT(inside, 4500);
  EXPECT_GT(outside, 200000);
  // Colour: the box's albedo with the light at the camera (|cos| ~ 1 at the centre).
  const int uc = static_cast<int>((u0 + u1) / 2), vc = static_cast<int>((v0 + v1) / 2);
  const size_t i = 3 * (static_cast<size_t>(vc) * K.width + uc);
  EXPECT_NEAR(view.rgb[i + 0], 0.9 * 255, 3);
  EXPECT_NEAR(view.rgb[i + 1], 0.2 * 255, 3);
  EXPECT_NEAR(view.rgb[i + 2], 0.1 * 255, 3);
  EXPECT_EQ(view.backface_pixels, 0);  // outward faces are front faces
}

TEST(Renderer, NothingHitGivesZeroDepthAndBackground) {
  const geometry::TriangleMesh box = Box({0.1, 0.1, 0.1});
  const CameraIntrinsics K = Carmine(64, 48);
  // The box is behind the camera.
  const RenderedView view =
      Shared().Render({{&box, Pose::Identity(), {1, 0, 0}}}, LookDown(-1.0), K);
  for (float z : view.depth_m) EXPECT_EQ(z, 0.0f);
  EXPECT_EQ(view.rgb[0], static_cast<uint8_t>(std::lround(0.05 * 255)));
}

TEST(Renderer, CachesBuffersPerMeshAndForgets) {
  Renderer r;
  const geometry::TriangleMesh a = Box({0.1, 0.1, 0.1}), b = Plane(2.0);
  const CameraIntrinsics K = Carmine(80, 60);
  for (int k = 0; k < 3; ++k) {
    r.Render({{&a, PoseFromXyzRpy(0.01 * k, 0, 0, 0, 0, 0), {1, 1, 1}},
              {&b, Pose::Identity(), {1, 1, 1}}},
             LookDown(1.0), K);
  }
  EXPECT_EQ(r.cached_meshes(), 2);
  r.Forget(&a);
  EXPECT_EQ(r.cached_meshes(), 1);
  EXPECT_NE(r.gl_info().find("llvmpipe"), std::string::npos) << r.gl_info();
}

TEST(Renderer, ResizesBetweenImageSizes) {
  const geometry::TriangleMesh plane = Plane(10.0);
  for (int w : {32, 640, 97}) {
    const CameraIntrinsics K = Carmine(w, w * 3 / 4);
    const RenderedView v =
        Shared().Render({{&plane, Pose::Identity(), {1, 1, 1}}}, LookDown(0.7), K);
    ASSERT_EQ(v.depth_m.size(), static_cast<size_t>(K.width) * K.height);
    EXPECT_NEAR(v.depth(w / 2, K.height / 2), 0.7, 1e-5);
  }
}

TEST(Renderer, ProjectionMatrixMapsPixelCentres) {
  CameraIntrinsics K = Carmine();
  K.cx = 310.25;
  K.cy = 250.5;
  const Eigen::Matrix4d P = ProjectionFromIntrinsics(K, 0.05, 20.0);
  const Eigen::Vector4d clip = P * Eigen::Vector4d(0.1, -0.05, 0.8, 1.0);
  const double xw = (clip.x() / clip.w() + 1) / 2 * K.width - 0.5;  // pixel u
  const double yw = (clip.y() / clip.w() + 1) / 2 * K.height - 0.5;
  EXPECT_NEAR(xw, K.fx * 0.1 / 0.8 + K.cx, 1e-9);
  EXPECT_NEAR(yw, K.fy * -0.05 / 0.8 + K.cy, 1e-9);
}

TEST(Renderer, BadInputIsAClearError) {
  const geometry::TriangleMesh box = Box({0.5, 0.5, 0.5});
  CameraIntrinsics K = Carmine();
  auto expect_error = [&](const CameraIntrinsics& k, const Pose& X_WC, const std::string& words) {
    try {
      Shared().Render({{&box, Pose::Identity(), {1, 1, 1}}}, X_WC, k);
      ADD_FAILURE() << "no error for " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  CameraIntrinsics zero = K;
  zero.width = 0;
  expect_error(zero, LookDown(1), "image size 0x480");
  CameraIntrinsics nofocal = K;
  nofocal.fx = 0;
  expect_error(nofocal, LookDown(1), "focal");
  Pose nan_pose = LookDown(1);
  nan_pose.translation().x() = std::nan("");
  expect_error(K, nan_pose, "not finite");
  Pose sheared = LookDown(1);
  sheared.linear()(0, 1) = 0.3;
  expect_error(K, sheared, "rigid");
  expect_error(K, LookDown(0.0), "inside a mesh");  // the camera at the box's centre
  EXPECT_THROW(Shared().Render({{nullptr, Pose::Identity(), {1, 1, 1}}}, LookDown(2), K),
               InputError);
  geometry::TriangleMesh broken = Box({0.1, 0.1, 0.1});
  broken.triangles[3] = Eigen::Vector3i(0, 1, 42);
  EXPECT_THROW(Shared().Render({{&broken, Pose::Identity(), {1, 1, 1}}}, LookDown(2), K),
               InputError);
  EXPECT_THROW(Renderer(RenderOptions{.near_m = 1.0, .far_m = 0.5}), InputError);
}

}  // namespace
}  // namespace kittwin::render
