#include "task/task_report.h"

namespace kittwin::task {

const char* ToString(AttemptStatus s) {
  switch (s) {
    case AttemptStatus::kPlaced:
      return "placed";
    case AttemptStatus::kNoHole:
      return "no_hole";
    case AttemptStatus::kNotSeen:
      return "not_seen";
    case AttemptStatus::kPlanner:
      return "planner";
    case AttemptStatus::kGraspLost:
      return "grasp_lost";
    case AttemptStatus::kArmStopped:
      return "arm_stopped";
  }
  return "placed";
}

}  // namespace kittwin::task
