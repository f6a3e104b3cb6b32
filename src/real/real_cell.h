// The real cell's hardware, built from RealCellConfig: the UR10 over RTDE/URScript, the Robotiq
// 3-finger gripper over Modbus TCP, the Carmine over OpenNI2 (or, camera.device "tcp:HOST:PORT",
// the frames of a served twin: NetCamera) and a real clock, each connected.
// ConnectRealCell throws RuntimeFailure naming the device that failed (the others are closed).
#pragma once

#include <memory>

#include "real/net_camera.h"
#include "real/openni_camera.h"
#include "real/real_clock.h"
#include "real/real_config.h"
#include "real/robotiq_gripper.h"
#include "real/ur_arm.h"

namespace kittwin::real {

struct RealCell {
  std::unique_ptr<UrArm> arm;
  std::unique_ptr<RobotiqGripper> gripper;
  std::unique_ptr<hw::RgbdCamera> camera;  // OpenniCamera, or NetCamera for "tcp:HOST:PORT"
  std::unique_ptr<SteadyClock> clock;
  Pose X_FC = Pose::Identity();  // hand-eye from the cell file
};

/// Connects the arm and the gripper and opens the camera (camera skipped if open_camera false).
RealCell ConnectRealCell(const RealCellConfig& config, bool open_camera = true);

}  // namespace kittwin::real
