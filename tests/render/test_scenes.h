// Test-only meshes and cameras for the render tests: closed boxes and planes built here (the
// geometry builders are exercised in tests/geometry), and a Carmine-like pinhole camera.
#pragma once

#include <malloc.h>

#include <cmath>

#include "common/depth_frame.h"
#include "common/pose.h"
#include "geometry/mesh.h"

namespace kittwin::render::testing {

// llvmpipe page-faults every frame when glibc trims the heap (engineering notes); M_TRIM_THRESHOLD
// turns off the dynamic mmap threshold, so image buffers would be fresh mmaps: raise both.
inline const int kTrimThreshold =
    (mallopt(M_TRIM_THRESHOLD, 1 << 30), mallopt(M_MMAP_THRESHOLD, 1 << 30), 0);

/// Closed box of `size` centred on the origin, outward CCW triangles.
inline geometry::TriangleMesh Box(const Eigen::Vector3d& size) {
  geometry::TriangleMesh m;
  const Eigen::Vector3d h = size / 2;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

/// Square plane z = 0 of side `side`, normal +z (CCW seen from +z).
inline geometry::TriangleMesh Plane(double side) {
  geometry::TriangleMesh m;
  const double h = side / 2;
  m.vertices = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

/// The Carmine at VGA: 57.5 x 45 deg field of view, principal point at the centre.
inline CameraIntrinsics Carmine(int w = 640, int h = 480) {
  CameraIntrinsics K;
  K.width = w;
  K.height = h;
  K.fx = (w / 2.0) / std::tan(57.5 / 2 * M_PI / 180);
  K.fy = (h / 2.0) / std::tan(45.0 / 2 * M_PI / 180);
  K.cx = (w - 1) / 2.0;
  K.cy = (h - 1) / 2.0;
  return K;
}

/// A camera at height `height` above the world origin looking straight down (z_C = -z_W,
/// x_C = x_W, y_C = -y_W).
inline Pose LookDown(double height) {
  Pose X_WC = Pose::Identity();
  X_WC.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  X_WC.translation() = Eigen::Vector3d(0, 0, height);
  return X_WC;
}

}  // namespace kittwin::render::testing
