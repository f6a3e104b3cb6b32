#include "real/motion_guard.h"

#include "robot/ur10_kinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace kittwin::real {

MotionLimits::MotionLimits() {
  q_max_rad << 2 * M_PI, 2 * M_PI, M_PI, 2 * M_PI, 2 * M_PI, 2 * M_PI;
  q_min_rad = -q_max_rad;
}

Pose Ur10Flange(const robot::JointVector& q) {
  static const robot::Ur10Kinematics kinematics;  // the project's one UR10 DH model
  return kinematics.Forward(q);
}

std::vector<robot::JointVector> SampleTrajectory(const robot::JointTrajectory& traj,
                                                 double period_s, double time_scale) {
  std::vector<robot::JointVector> out;
  if (traj.empty()) return out;
  const double scale = std::max(1.0, time_scale);
  const double span = traj.t_s.back() - traj.t_s.front();
  const double duration = span * scale;
  const int n = std::max(1, static_cast<int>(std::ceil(duration / period_s - 1e-9)));
  const bool hermite = traj.qd.size() == traj.q.size();
  size_t k = 0;
  out.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    if (i == n) {
      out.push_back(traj.q.back());
      break;
    }
    const double t = traj.t_s.front() + std::min(i * period_s / scale, span);
    while (k + 2 < traj.t_s.size() && traj.t_s[k + 1] <= t) ++k;
    if (traj.t_s.size() == 1) {
      out.push_back(traj.q[0]);
      continue;
    }
    const double t0 = traj.t_s[k], t1 = traj.t_s[k + 1], h = t1 - t0;
    const double s = std::clamp((t - t0) / h, 0.0, 1.0);
    if (hermite) {
      const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
      const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
      out.push_back(h00 * traj.q[k] + h10 * h * traj.qd[k] + h01 * traj.q[k + 1] +
                    h11 * h * traj.qd[k + 1]);
    } else {
      out.push_back((1 - s) * traj.q[k] + s * traj.q[k + 1]);
    }
  }
  return out;
}

std::optional<std::string> CheckSetpoints(const std::vector<robot::JointVector>& setpoints,
                                          double period_s, const MotionLimits& limits) {
  static const char* kJoint[6] = {"base", "shoulder", "elbow", "wrist 1", "wrist 2", "wrist 3"};
  static const char* kAxis[3] = {"x", "y", "z"};
  Eigen::Vector3d p_prev = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < setpoints.size(); ++i) {
    const auto& q = setpoints[i];
    std::ostringstream m;
    for (int j = 0; j < 6; ++j) {
      if (q[j] < limits.q_min_rad[j] || q[j] > limits.q_max_rad[j]) {
        m << "setpoint " << i << ": " << kJoint[j] << " joint at " << q[j]
          << " rad is outside its limits [" << limits.q_min_rad[j] << ", " << limits.q_max_rad[j]
          << "]";
        return m.str();
      }
    }
    const Eigen::Vector3d p = Ur10Flange(q).translation();
    for (int a = 0; a < 3; ++a) {
      if (p[a] < limits.workspace_min_m[a] || p[a] > limits.workspace_max_m[a]) {
        m << "setpoint " << i << ": flange " << kAxis[a] << " = " << p[a]
          << " m is outside the workspace box [" << limits.workspace_min_m[a] << ", "
          << limits.workspace_max_m[a] << "]";
        return m.str();
      }
    }
    if (i > 0) {
      const robot::JointVector qd = (q - setpoints[i - 1]) / period_s;
      for (int j = 0; j < 6; ++j) {
        if (std::abs(qd[j]) > limits.max_joint_speed_rad_s * (1 + 1e-6)) {
          m << "setpoint " << i << ": " << kJoint[j] << " joint speed " << std::abs(qd[j])
            << " rad/s exceeds the cell's speed cap of " << limits.max_joint_speed_rad_s
            << " rad/s (raise arm.time_scale or re-plan slower)";
          return m.str();
        }
      }
      const double v = (p - p_prev).norm() / period_s;
      if (v > limits.max_tcp_speed_m_s * (1 + 1e-6)) {
        m << "setpoint " << i << ": flange speed " << v << " m/s exceeds the cell's speed cap of "
          << limits.max_tcp_speed_m_s << " m/s (raise arm.time_scale or re-plan slower)";
        return m.str();
      }
    }
    p_prev = p;
  }
  return std::nullopt;
}

}  // namespace kittwin::real
