// Ctrl-C on the real cell: decorators of the arm and the gripper that, once Interrupt() is called
// (from any thread, e.g. a watcher of a SIGINT flag), stop the arm at once and refuse every later
// command by throwing RuntimeFailure("interrupted ..."), so the task ends at its next step without
// moving or opening anything; the caller then closes the connections. A motion already streaming
// when the stop comes ends with the controller's own status.
#pragma once

#include <atomic>

#include "hw/arm.h"
#include "hw/gripper.h"

namespace kittwin::real {

class InterruptGate {
 public:
  /// `arm` and `gripper` must outlive the gate.
  InterruptGate(hw::Arm& arm, hw::Gripper& gripper);
  /// Stops the arm (once) and closes the gate. Thread-safe.
  void Interrupt();
  bool interrupted() const { return interrupted_; }
  hw::Arm& arm() { return arm_; }
  hw::Gripper& gripper() { return gripper_; }

 private:
  class GatedArm : public hw::Arm {
   public:
    explicit GatedArm(InterruptGate& g) : g_(g) {}

   protected:
    hw::ArmState DoGetState() override { return g_.inner_arm_.GetState(); }
    hw::MotionResult DoExecute(const robot::JointTrajectory& t) override;
    void DoStop() override { g_.inner_arm_.Stop(); }

   private:
    InterruptGate& g_;
  };
  class GatedGripper : public hw::Gripper {
   public:
    explicit GatedGripper(InterruptGate& g) : g_(g) {}

   protected:
    bool DoActivate(double timeout_s) override;
    void DoSetMode(hw::GripperMode mode) override;
    void DoCommand(uint8_t position, uint8_t speed, uint8_t force) override;
    hw::GripperStatus DoGetStatus() override { return g_.inner_gripper_.GetStatus(); }
    hw::GripperStatus DoWaitForMotion(double timeout_s) override;

   private:
    InterruptGate& g_;
  };
  void ThrowIfInterrupted() const;

  hw::Arm& inner_arm_;
  hw::Gripper& inner_gripper_;
  std::atomic<bool> interrupted_{false};
  GatedArm arm_{*this};
  GatedGripper gripper_{*this};
};

}  // namespace kittwin::real
