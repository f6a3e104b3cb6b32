// Time parameterisation of a joint-space path (straight between waypoints) into a
// robot::JointTrajectory within per-joint velocity and acceleration limits (defaults: URScript's
// movej, 1.05 rad/s and 1.4 rad/s^2 on every joint, below the UR10's 120/180 deg/s). The path is
// cut into sections at corners sharper than corner_tolerance_rad; each section gets one
// trapezoidal (or triangular) speed profile along its joint-space arc length, starting and ending
// at rest, with the speed bound the most restrictive joint of the section allows. In sections
// with interior waypoints the polyline stands for the smooth curve it samples: 20% of the
// acceleration is kept for the centripetal part (speed^2 x turn / segment length), 80% for the
// speed profile; at the polyline's vertices the sampled velocity still turns by up to
// speed x turn (small for dense paths). Joint-space plans (few sharp corners) stop at each waypoint,
// like movej through waypoints; dense Cartesian paths move in one smooth profile. Samples every
// sample_dt_s plus each section end. With a flange speed cap the section's speed bound also keeps
// the flange under it.
#pragma once

#include <functional>
#include <vector>

#include "common/params.h"
#include "robot/joint_trajectory.h"

namespace kittwin::planning {

struct TimingParams {
  robot::JointVector max_velocity = robot::JointVector::Constant(1.05);      // rad/s
  robot::JointVector max_acceleration = robot::JointVector::Constant(1.4);   // rad/s^2
  double sample_dt_s = 0.008;           // 125 Hz, the CB3 control rate
  double corner_tolerance_rad = 0.05;   // direction change that forces a stop
  /// Optional: a cap on the flange speed (m/s, > 0) with the flange position of a joint vector
  /// (any fixed frame); each section's speed bound keeps |d flange / dt| under it.
  double max_flange_speed_m_s = 0;
  std::function<Eigen::Vector3d(const robot::JointVector&)> flange_position;

  /// Reads max_joint_velocity, max_joint_acceleration (one number for all joints), sample_dt,
  /// corner_tolerance.
  static TimingParams FromParams(const ParamSet& params);
};

/// The timed trajectory along `path`. An empty path gives an empty trajectory, one waypoint a
/// single knot at t = 0. Consecutive duplicate waypoints are skipped.
robot::JointTrajectory TimeParameterize(const std::vector<robot::JointVector>& path,
                                        const TimingParams& params = TimingParams());

}  // namespace kittwin::planning
