#include "vision/camera_geometry.h"

#include <cmath>

namespace kittwin::vision {

std::optional<Eigen::Vector3d> IntersectHorizontalPlane(const CameraIntrinsics& K, const Pose& X_WC,
                                                        double u, double v, double z_W) {
  const Eigen::Vector3d d = X_WC.linear() * PixelRay(K, u, v);
  const Eigen::Vector3d o = X_WC.translation();
  if (std::abs(d.z()) < 1e-12) return std::nullopt;
  const double s = (z_W - o.z()) / d.z();
  if (s <= 0) return std::nullopt;
  return o + s * d;
}

HeightModel::HeightModel(const CameraIntrinsics& K, const Pose& X_WC) {
  const Eigen::Matrix3d& R = X_WC.linear();
  a_u = R(2, 0) / K.fx;
  a_v = R(2, 1) / K.fy;
  a_0 = R(2, 2) - R(2, 0) * K.cx / K.fx - R(2, 1) * K.cy / K.fy;
  t_z = X_WC.translation().z();
}

}  // namespace kittwin::vision
