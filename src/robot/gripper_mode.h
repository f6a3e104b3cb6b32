// The Robotiq 3-finger gripper's four operation modes, numbered as its rMOD/gMOD register. One
// enum for the kinematics (robot/gripper_kinematics.h) and the hardware contract (hw/gripper.h).
#pragma once

#include <cstdint>

namespace kittwin::robot {

enum class GripperMode : uint8_t { kBasic = 0, kPinch = 1, kWide = 2, kScissor = 3 };

}  // namespace kittwin::robot
