// Checks a real arm backend makes before any motion is sent: joint limits, a workspace box for
// the flange origin (robot base frame B, m), a joint speed cap (rad/s) and a flange speed cap
// (m/s), on the exact setpoints that would be streamed. Also the nominal UR10 forward kinematics
// (DH from the data sheet) used for the workspace check, and the trajectory sampler that turns
// knots into 125 Hz setpoints. Pure functions, no I/O, no exceptions for expected outcomes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/pose.h"
#include "robot/joint_trajectory.h"

namespace kittwin::real {

struct MotionLimits {
  robot::JointVector q_min_rad;
  robot::JointVector q_max_rad;
  double max_joint_speed_rad_s = 1.0;
  double max_tcp_speed_m_s = 0.5;
  Eigen::Vector3d workspace_min_m = Eigen::Vector3d(-1.3, -1.3, 0.0);
  Eigen::Vector3d workspace_max_m = Eigen::Vector3d(1.3, 1.3, 1.3);
  MotionLimits();  // UR10 joint limits: +-2 pi, elbow +-pi
};

/// Nominal UR10 flange pose in the base frame (DH of the data sheet, the controller's frames).
Pose Ur10Flange(const robot::JointVector& q);

/// Setpoints every period_s along `trajectory` slowed down by time_scale >= 1 (the path is
/// unchanged, time is stretched): cubic Hermite between knots when velocities are given, else
/// linear. The first setpoint is the first knot and the last is exactly the last knot.
std::vector<robot::JointVector> SampleTrajectory(const robot::JointTrajectory& trajectory,
                                                 double period_s, double time_scale);

/// nullopt if every setpoint respects `limits`, else the first violation in words (which setpoint,
/// joint or coordinate, value and limit).
std::optional<std::string> CheckSetpoints(const std::vector<robot::JointVector>& setpoints,
                                          double period_s, const MotionLimits& limits);

}  // namespace kittwin::real
