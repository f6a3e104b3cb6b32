// The arm as the task sees it, sim or real: joint state, flange pose in the robot's base frame,
// and blocking execution of a timed joint trajectory. Expected outcomes (a protective stop, a
// lost connection, a refused command) come back as a MotionStatus, never as an exception.
// Public methods validate, then call the protected Do* that each backend implements.
#pragma once

#include <string>

#include "common/pose.h"
#include "robot/joint_trajectory.h"

namespace kittwin::hw {

enum class MotionStatus {
  kDone,            // reached the end of the trajectory
  kRejected,        // refused before moving (limits, workspace, robot not ready)
  kProtectiveStop,  // the controller stopped the arm
  kConnectionLost,  // state stream lost or late: the arm was told to stop
  kTimeout,         // did not finish in time
  kNotReached,      // reported done, but the actual joints are not at the target
};
const char* ToString(MotionStatus s);

struct MotionResult {
  MotionStatus status = MotionStatus::kDone;
  std::string message;
  bool ok() const { return status == MotionStatus::kDone; }
};

struct ArmState {
  robot::JointVector q = robot::JointVector::Zero();   // rad
  robot::JointVector qd = robot::JointVector::Zero();  // rad/s
  Pose X_BF = Pose::Identity();  // flange in the robot base frame, as the controller reports it
  bool ready = false;            // powered, running, safety normal
};

class Arm {
 public:
  virtual ~Arm() = default;

  ArmState GetState() { return DoGetState(); }

  /// Follows `trajectory` (starting at the current configuration) and blocks until it ends.
  MotionResult Execute(const robot::JointTrajectory& trajectory);

  /// Stops any motion as fast as the controller allows.
  void Stop() { DoStop(); }

 protected:
  virtual ArmState DoGetState() = 0;
  virtual MotionResult DoExecute(const robot::JointTrajectory& trajectory) = 0;
  virtual void DoStop() = 0;
};

}  // namespace kittwin::hw
