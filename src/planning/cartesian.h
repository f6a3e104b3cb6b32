// Straight-line Cartesian moves of the tool (approach, descent, retreat): the tool point moves on
// the line from its start pose to the goal (orientation by slerp) in small steps, each solved by
// the UR10 IK nearest the previous configuration, checked for joint continuity, limits and
// collisions (densely, every 1 degree). Metres, radians; X_WT in W, X_FT the tool in the flange.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/params.h"
#include "common/pose.h"
#include "planning/collision_scene.h"
#include "planning/planner.h"
#include "robot/ur10_kinematics.h"

namespace kittwin::planning {

struct CartesianParams {
  double step_m = 0.005;              // tool translation per IK step
  double step_rad = 0.02;             // tool rotation per IK step
  double max_joint_step_rad = 0.1;    // largest joint change allowed between two steps
  bool check_collisions = true;

  /// Reads cartesian_step, cartesian_rot_step, cartesian_max_joint_step, cartesian_check.
  static CartesianParams FromParams(const ParamSet& params);
};

struct CartesianResult {
  PlanStatus status = PlanStatus::kNoPath;  // kSolved, kInvalidStart, kIkFailed (no IK or a
                                            // jump), kNoPath (collision on the line)
  std::vector<robot::JointVector> path;     // start, then one configuration per step
  double fraction = 0.0;                    // of the line achieved before a failure
  std::string message;
  /// On a collision: the first colliding configuration of the failing step (for diagnostics).
  std::optional<robot::JointVector> colliding;
};

/// Moves the tool from its pose at `start` to X_WT_goal along a straight line.
CartesianResult PlanCartesian(CollisionScene* scene, const robot::Ur10Kinematics& kinematics,
                              const robot::JointVector& start, const Pose& X_WT_goal,
                              const Pose& X_FT, const CartesianParams& params = CartesianParams());

/// The tool's pose in W at q (scene's base pose X_WR times FK times X_FT).
Pose ToolPose(const CollisionScene& scene, const robot::Ur10Kinematics& kinematics,
              const robot::JointVector& q, const Pose& X_FT);

}  // namespace kittwin::planning
