// Helpers for the simulated-hardware tests: the test scene, the robot models, tool poses that
// point the gripper down with its fingers closing across a given direction, and joint
// trajectories built directly from the UR10's analytic IK along straight tool-point lines with
// a trapezoidal speed profile (planning is not used here).
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>

#include "common/pose.h"
#include "sim/sim_cell.h"
#include "robot/gripper_kinematics.h"
#include "robot/joint_trajectory.h"
#include "robot/ur10_kinematics.h"
#include "robot/urdf_loader.h"
#include "scene/scene.h"

namespace kittwin::sim::testing {

inline std::filesystem::path Source(const std::string& rel) {
  return std::filesystem::path(KITTWIN_SOURCE_DIR) / rel;
}

inline const robot::RobotModel& ArmModel() {
  static const robot::RobotModel m = robot::LoadUrdf(Source("assets/robots/ur10.urdf"));
  return m;
}
inline const robot::RobotModel& GripperModel() {
  static const robot::RobotModel m = robot::LoadUrdf(Source("assets/robots/robotiq_3f.urdf"));
  return m;
}

/// X_WT of a tool pointing down (tool z = -W z) at p, fingers closing along `close_dir_rad`.
inline Pose DownTool(const Eigen::Vector3d& p, double close_dir_rad) {
  const double c = std::cos(close_dir_rad), s = std::sin(close_dir_rad);
  Pose X = Pose::Identity();
  X.linear().col(0) = Eigen::Vector3d(c, s, 0);
  X.linear().col(1) = Eigen::Vector3d(s, -c, 0);
  X.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  X.translation() = p;
  return X;
}

/// A straight tool-point line from X_WT0 to X_WT1 (orientation interpolated by slerp), with a
/// trapezoidal speed profile (v_max m/s, a_max m/s^2), sampled every dt, as joint knots by IK
/// nearest the previous knot. Velocities by central differences. nullopt if IK fails.
inline std::optional<robot::JointTrajectory> LineTrajectory(const robot::Ur10Kinematics& kin,
                                                            const Pose& X_WR, const Pose& X_FT,
                                                            const robot::JointVector& q_start,
                                                            const Pose& X_WT0, const Pose& X_WT1,
                                                            double v_max, double a_max,
                                                            double dt = 0.01) {
  const double L = (X_WT1.translation() - X_WT0.translation()).norm();
  const double angle = AngleBetween(X_WT0.linear(), X_WT1.linear());
  // Profile on s in [0, 1]: distance L, but at least an angle-based length for pure turns.
  const double len = std::max(L, 0.2 * angle);
  double t_acc = v_max / a_max, d_acc = 0.5 * a_max * t_acc * t_acc, T;
  if (2 * d_acc > len) {
    t_acc = std::sqrt(len / a_max);
    d_acc = 0.5 * len;
    T = 2 * t_acc;
  } else {
    T = 2 * t_acc + (len - 2 * d_acc) / v_max;
  }
  const double v_peak = std::min(v_max, a_max * t_acc);
  auto dist = [&](double t) {
    if (t <= t_acc) return 0.5 * a_max * t * t;
    if (t >= T - t_acc) return len - 0.5 * a_max * (T - t) * (T - t);
    return d_acc + v_peak * (t - t_acc);
  };
  const Eigen::Quaterniond q0(X_WT0.linear()), q1(X_WT1.linear());
  robot::JointTrajectory tr;
  robot::JointVector q_prev = q_start;
  const int n = std::max(1, static_cast<int>(std::ceil(T / dt)));
  for (int k = 0; k <= n; ++k) {
    const double t = T * k / n;
    const double s = len > 0 ? dist(t) / len : 1.0;
    Pose X = Pose::Identity();
    X.translation() = X_WT0.translation() + s * (X_WT1.translation() - X_WT0.translation());
    X.linear() = q0.slerp(s, q1).toRotationMatrix();
    auto q = kin.InverseNearestTool(X_WR.inverse() * X, X_FT, q_prev);
    if (!q) return std::nullopt;
    tr.t_s.push_back(t);
    tr.q.push_back(*q);
    q_prev = *q;
  }
  tr.qd.resize(tr.q.size(), robot::JointVector::Zero());
  for (size_t k = 1; k + 1 < tr.q.size(); ++k)
    tr.qd[k] = (tr.q[k + 1] - tr.q[k - 1]) / (tr.t_s[k + 1] - tr.t_s[k - 1]);
  return tr;
}

}  // namespace kittwin::sim::testing
