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

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  p.erase(std::unique(p.begin(), p.end(), [](const auto& a, const auto& b) { return a == b; }),
          p.end());
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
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

std::vector<Eigen::Vector2d> Grow(const std::vector<Eigen::Vector2d>& hull, double margin_m) {
  if (hull.size() < 3) return hull;
  std::vector<Eigen::Vector2d> out;
  const size_t n = hull.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& prev = hull[(i + n - 1) % n];
    const Eigen::Vector2d& cur = hull[i];
    const Eigen::Vector2d& next = hull[(i + 1) % n];
    // Outward normals of the two edges (CCW ring: outward = edge direction turned clockwise).
    const Eigen::Vector2d e1 = (cur - prev).normalized(), e2 = (next - cur).normalized();
    const Eigen::Vector2d n1(e1.y(), -e1.x()), n2(e2.y(), -e2.x());
    Eigen::Vector2d bis = n1 + n2;
    const double len = bis.norm();
    if (len < 1e-12) {
      out.push_back(cur + margin_m * n1);
      continue;
    }
    bis /= len;
    const double c = std::max(0.2, bis.dot(n1));
    out.push_back(cur + bis * (margin_m / c));
  }
  return out;
}

}  // namespace kittwin::task
