#include "real/interrupt_gate.h"

#include "common/error.h"

namespace kittwin::real {

InterruptGate::InterruptGate(hw::Arm& arm, hw::Gripper& gripper)
    : inner_arm_(arm), inner_gripper_(gripper) {}

void InterruptGate::Interrupt() {
  if (interrupted_.exchange(true)) return;
  inner_arm_.Stop();
}

void InterruptGate::ThrowIfInterrupted() const {
  if (interrupted_) {
    throw RuntimeFailure("interrupted by the operator (Ctrl-C): the arm was stopped, nothing more "
                         "was sent");
  }
}

hw::MotionResult InterruptGate::GatedArm::DoExecute(const robot::JointTrajectory& t) {
  g_.ThrowIfInterrupted();
  const hw::MotionResult r = g_.inner_arm_.Execute(t);
  g_.ThrowIfInterrupted();  // the stop ended this motion: end the task here too
  return r;
}

bool InterruptGate::GatedGripper::DoActivate(double timeout_s) {
  g_.ThrowIfInterrupted();
  return g_.inner_gripper_.Activate(timeout_s);
}

void InterruptGate::GatedGripper::DoSetMode(hw::GripperMode mode) {
  g_.ThrowIfInterrupted();
  g_.inner_gripper_.SetMode(mode);
}

void InterruptGate::GatedGripper::DoCommand(uint8_t position, uint8_t speed, uint8_t force) {
  g_.ThrowIfInterrupted();
  g_.inner_gripper_.Command(position, speed, force);
}

hw::GripperStatus InterruptGate::GatedGripper::DoWaitForMotion(double timeout_s) {
  g_.ThrowIfInterrupted();
  return g_.inner_gripper_.WaitForMotion(timeout_s);
}

}  // namespace kittwin::real
