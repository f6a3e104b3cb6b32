#include "hw/arm.h"

#include <cmath>

namespace kittwin::hw {

const char* ToString(MotionStatus s) {
  switch (s) {
    case MotionStatus::kDone: return "done";
    case MotionStatus::kRejected: return "rejected";
    case MotionStatus::kProtectiveStop: return "protective_stop";
    case MotionStatus::kConnectionLost: return "connection_lost";
    case MotionStatus::kTimeout: return "timeout";
    case MotionStatus::kNotReached: return "not_reached";
  }
  return "unknown";
}

MotionResult Arm::Execute(const robot::JointTrajectory& trajectory) {
  if (trajectory.empty()) return {MotionStatus::kRejected, "empty trajectory"};
  if (trajectory.q.size() != trajectory.t_s.size() ||
      (!trajectory.qd.empty() && trajectory.qd.size() != trajectory.t_s.size())) {
    return {MotionStatus::kRejected, "trajectory arrays differ in length"};
  }
  for (size_t i = 1; i < trajectory.t_s.size(); ++i) {
    if (!(trajectory.t_s[i] > trajectory.t_s[i - 1])) {
      return {MotionStatus::kRejected, "trajectory times are not increasing"};
    }
  }
  for (const auto& q : trajectory.q) {
    if (!q.allFinite()) return {MotionStatus::kRejected, "trajectory holds a non-finite position"};
  }
  return DoExecute(trajectory);
}

}  // namespace kittwin::hw
