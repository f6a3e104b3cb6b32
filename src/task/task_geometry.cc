#include "task/task_geometry.h"

#include <algorithm>
#include <cmath>

namespace kittwin::task {

Eigen::Matrix3d DownRotation(double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Pose FlangeForCamera(const Eigen::Vector3d& p_WC, double yaw, const Pose& X_FC) {
  Pose X_WF = Pose::Identity();
  X_WF.linear() = DownRotation(yaw);
  X_WF.translation() = p_WC - X_WF.linear() * X_FC.translation();
  return X_WF;
}

Pose FlangeForTool(const Eigen::Vector3d& p_WT, double yaw, const Pose& X_FT) {
  Pose X_WF = Pose::Identity();
  X_WF.linear() = DownRotation(yaw);
  X_WF.translation() = p_WT - X_WF.linear() * X_FT.translation();
  return X_WF;
}

double WrapNear(double angle, double reference, double period) {
  return angle + period * std::round((reference - angle) / period);
}

double GraspYaw(std::optional<double> principal_rad, const std::string& closing_axis,
                double near_yaw) {
  if (!principal_rad) return near_yaw;
  // Closing along flange x: F x = (cos yaw, sin yaw) must be perpendicular to the axis. Along
  // flange y: F y = (sin yaw, -cos yaw) must be, i.e. yaw = axis angle.
  const double yaw = closing_axis == "y" ? *principal_rad : *principal_rad + M_PI / 2;
  return WrapNear(yaw, near_yaw, M_PI);
}

Eigen::Vector2d CarriedOffset(const Eigen::Vector2d& offset_at_grasp_W, double yaw_grasp,
                              double yaw_place) {
  return Eigen::Rotation2Dd(yaw_place - yaw_grasp) * offset_at_grasp_W;
}

double WidthAcross(const std::vector<Eigen::Vector2d>& outline, double axis_rad) {
  if (outline.empty()) return 0.0;
  const Eigen::Vector2d across(-std::sin(axis_rad), std::cos(axis_rad));
  double lo = across.dot(outline[0]), hi = lo;
  for (const Eigen::Vector2d& q : outline) {
    lo = std::min(lo, across.dot(q));
    hi = std::max(hi, across.dot(q));
  }
  return hi - lo;
}

}  // namespace kittwin::task
