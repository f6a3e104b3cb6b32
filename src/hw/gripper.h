// The Robotiq 3-finger gripper as the task sees it, sim or real, in the gripper's own terms:
// position, speed and force commands 0-255, the four modes, and its status bytes (gIMC, gSTA,
// gDTx, gFLT, positions). Commands return at once; WaitForMotion blocks until the fingers stop.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "robot/gripper_mode.h"

namespace kittwin::hw {

using GripperMode = robot::GripperMode;  // the robot model's enum, not a copy of it

/// The status registers, named as in the data sheet. Index 0..3 = fingers A, B, C and scissor S.
struct GripperStatus {
  bool gACT = false;
  uint8_t gMOD = 0;
  bool gGTO = false;
  uint8_t gIMC = 0;  // 3 = activation and mode change done
  uint8_t gSTA = 0;  // 0 moving, 1 one or two fingers stopped early, 2 all stopped early, 3 at target
  std::array<uint8_t, 4> gDT{};   // 0 moving, 1 stopped by contact opening, 2 by contact closing, 3 at target
  uint8_t gFLT = 0;               // fault code, 0 = none
  std::array<uint8_t, 4> gPR{};   // position request echo
  std::array<uint8_t, 4> gPO{};   // actual position
  std::array<uint8_t, 4> gCU{};   // current
  bool InContact() const;         // any finger stopped by contact while closing
  int FingersInContact() const;   // fingers A, B, C stopped by contact while closing (gDT 2)
};

class Gripper {
 public:
  virtual ~Gripper() = default;

  /// Activates (homes) the gripper and blocks until gIMC = 3 or timeout; false on failure.
  bool Activate(double timeout_s = 5.0) { return DoActivate(timeout_s); }
  void SetMode(GripperMode mode) { DoSetMode(mode); }
  /// Moves all fingers toward `position` (0 open, 255 closed) with speed and force 0-255.
  void Command(uint8_t position, uint8_t speed, uint8_t force) { DoCommand(position, speed, force); }
  GripperStatus GetStatus() { return DoGetStatus(); }
  /// Blocks until the fingers stop (gSTA != 0) or timeout; returns the last status.
  GripperStatus WaitForMotion(double timeout_s = 3.0) { return DoWaitForMotion(timeout_s); }

 protected:
  virtual bool DoActivate(double timeout_s) = 0;
  virtual void DoSetMode(GripperMode mode) = 0;
  virtual void DoCommand(uint8_t position, uint8_t speed, uint8_t force) = 0;
  virtual GripperStatus DoGetStatus() = 0;
  virtual GripperStatus DoWaitForMotion(double timeout_s) = 0;
};

}  // namespace kittwin::hw
