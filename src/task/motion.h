// The task's view of motion planning (a port): timed, collision-checked joint trajectories to a
// flange pose in W, straight tool-line moves for descending and lifting, a re-check of a
// trajectory, and the perceived obstacles. PlanningMotion (planning_motion.h) is the real one.
// Expected outcomes (no path, no IK) are a PlanOutcome, never an exception.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/pose.h"
#include "robot/gripper_geometry.h"
#include "robot/gripper_kinematics.h"
#include "robot/joint_trajectory.h"

namespace kittwin::task {

enum class PlanOutcome { kSolved, kNoPath, kInvalidStart, kInvalidGoal, kIkFailed };
const char* ToString(PlanOutcome outcome);

struct MotionPlan {
  PlanOutcome outcome = PlanOutcome::kNoPath;
  robot::JointTrajectory trajectory;  // starts at the given start configuration
  std::string message;
  bool ok() const { return outcome == PlanOutcome::kSolved; }
};

/// Something the camera saw, for the collision scene: an outline extruded from z_min to z_max.
struct PerceivedObstacle {
  std::string name;
  std::vector<Eigen::Vector2d> outline_W;
  double z_min_m = 0, z_max_m = 0;
  double margin_m = -1;  // grown by this much; < 0: the planner's own obstacle margin
};

class Motion {
 public:
  virtual ~Motion() = default;
  /// Collision-free move from q_start to the flange pose X_WF. `seed` makes it reproducible.
  virtual MotionPlan PlanTo(const robot::JointVector& q_start, const Pose& X_WF, uint64_t seed) = 0;
  /// Straight line of the tool from where it is to X_WF (short vertical moves near parts: the
  /// target part and the box are not obstacles for it).
  virtual MotionPlan PlanLine(const robot::JointVector& q_start, const Pose& X_WF) = 0;
  /// Dense re-check of a trajectory against the current obstacles.
  virtual bool Check(const robot::JointTrajectory& trajectory) = 0;
  /// Replaces the perceived obstacles.
  virtual void SetObstacles(const std::vector<PerceivedObstacle>& obstacles) = 0;
  /// The part in the gripper (outline in W at the current flange pose X_WF), or none.
  virtual void SetHeld(const std::optional<PerceivedObstacle>& held, const Pose& X_WF) = 0;
  /// The finger position command (0 open .. 255 closed) the collision model should assume.
  virtual void SetFingerPosition(int position) = 0;
  /// The gripper's operating mode the collision model and FingerReach should assume (the
  /// scissor angle of fingers B and C, and every finger's path in that mode).
  virtual void SetFingerMode(robot::GripperMode mode) = 0;
  /// How far beyond the tool point, along the tool axis, the fingers reach at any position
  /// between `from` and `to` (position counts, no contact): the task keeps the fingertips, not
  /// the tool point, clear of a part's top and of the surface it stands on.
  virtual double FingerReach(int from, int to) = 0;
  /// The fingers' pads (robot::FingerPadsOf, frame T) at `position` (no contact) in `mode`, for
  /// what the task derives from the hand's geometry; none when the port has no gripper model.
  virtual std::optional<robot::FingerPads> FingerPads(int position, robot::GripperMode mode) = 0;
  /// True when some inverse kinematics solution of the flange pose X_WF is collision-free with
  /// the current obstacles, held part and finger position (a static check, nothing moves).
  virtual bool IsFree(const Pose& X_WF) = 0;
};

}  // namespace kittwin::task
