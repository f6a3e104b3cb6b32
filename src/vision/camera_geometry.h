// Pinhole back-projection helpers shared by the stages. Pixel (u, v) uses OpenCV's convention:
// integer coordinates are pixel centres, a camera point p_C projects to (fx x/z + cx, fy y/z + cy).
// Depth is the camera-frame z in metres. World frame W has z up.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "common/depth_frame.h"

namespace kittwin::vision {

/// Camera-frame direction with z = 1 through pixel (u, v).
inline Eigen::Vector3d PixelRay(const CameraIntrinsics& K, double u, double v) {
  return {(u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0};
}

/// World point of pixel (u, v) at camera depth z_m.
inline Eigen::Vector3d BackProject(const CameraIntrinsics& K, const Pose& X_WC, double u, double v,
                                   double z_m) {
  return X_WC * (PixelRay(K, u, v) * z_m);
}

/// Where the ray through pixel (u, v) meets the horizontal world plane z = z_W (nullopt if the
/// ray is parallel to it or the plane is behind the camera).
std::optional<Eigen::Vector3d> IntersectHorizontalPlane(const CameraIntrinsics& K, const Pose& X_WC,
                                                        double u, double v, double z_W);

/// Per-pixel world height: z_W of pixel (u, v) at camera depth z_m, as a*u' ... precomputed.
struct HeightModel {
  HeightModel(const CameraIntrinsics& K, const Pose& X_WC);
  double Height(double u, double v, double z_m) const {
    return z_m * (a_u * u + a_v * v + a_0) + t_z;
  }
  double a_u, a_v, a_0, t_z;
};

}  // namespace kittwin::vision
