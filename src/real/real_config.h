// The real cell's hardware settings, read from the cell file's `hardware:` section (flattened by
// the scene loader into dotted keys: "arm.host", "workspace.min_m" = "x,y,z", ...). Every key is
// declared with its type, default and range; arm.host, gripper.host, arm.max_joint_speed_rad_s,
// workspace.min_m/max_m and hand_eye.translation_m/rpy_rad are required. A missing, malformed,
// out-of-range or unknown key throws InputError naming the file, key and value (exit code 2).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/params.h"
#include "common/pose.h"
#include "real/openni_camera.h"
#include "real/robotiq_gripper.h"
#include "real/ur_arm.h"

namespace kittwin::real {

struct RealCellConfig {
  UrArmConfig arm;  // includes limits: joints, workspace box (base frame), speed caps
  RobotiqConfig gripper;
  OpenniConfig camera;
  Pose X_FC = Pose::Identity();  // hand-eye: camera (OpenCV axes) in the flange frame
  /// hardware.start_joints (rad): where the dry run's twin arm starts (the real arm starts where
  /// it stands). Checked against the joint limits and, by its flange, the workspace box.
  std::optional<robot::JointVector> start_joints;
};

RealCellConfig ParseRealCellConfig(const ParamSet& hardware);

/// The declared keys, in the order docs/hardware.md lists them.
std::vector<std::string> RealCellConfigKeys();

}  // namespace kittwin::real
