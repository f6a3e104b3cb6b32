// The ports every unit of the kitting task acts through: the cell's description, the hardware,
// the perception and motion ports (all outlive the task), and the observer of the current run.
// Poses in W; nothing here throws.
#pragma once

#include "common/pose.h"
#include "hw/arm.h"
#include "hw/gripper.h"
#include "hw/rgbd_camera.h"
#include "task/cell_description.h"
#include "task/motion.h"
#include "task/perception.h"
#include "task/task_report.h"

namespace kittwin::task {

struct TaskHardware {
  hw::Arm* arm = nullptr;
  hw::Gripper* gripper = nullptr;
  hw::RgbdCamera* camera = nullptr;
  hw::Clock* clock = nullptr;
};

struct TaskPorts {
  const CellDescription& cell;
  TaskHardware hw;
  Perception& perception;
  Motion& motion;
  TaskObserver* observer = nullptr;  // for the current run, or none

  /// The flange's pose in W now.
  Pose X_WF() const { return cell.X_WR * hw.arm->GetState().X_BF; }
  void Event(TaskEvent event, const AttemptReport& a) const {
    if (observer) observer->OnEvent(event, a);
  }
};

}  // namespace kittwin::task
