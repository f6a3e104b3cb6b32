// InterruptGate (kittwin run's Ctrl-C on the real cell): before the interrupt every call passes
// through; Interrupt() stops the arm once, and every later motion or gripper command throws
// without reaching the device, so nothing moves or opens after it.
#include "real/interrupt_gate.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace kittwin::real {
namespace {

struct CountingArm : hw::Arm {
  int executes = 0, stops = 0;
  hw::ArmState DoGetState() override { return {}; }
  hw::MotionResult DoExecute(const robot::JointTrajectory&) override {
    ++executes;
    return {};
  }
  void DoStop() override { ++stops; }
};

struct CountingGripper : hw::Gripper {
  int commands = 0;
  bool DoActivate(double) override { return ++commands > 0; }
  void DoSetMode(hw::GripperMode) override { ++commands; }
  void DoCommand(uint8_t, uint8_t, uint8_t) override { ++commands; }
  hw::GripperStatus DoGetStatus() override { return {}; }
  hw::GripperStatus DoWaitForMotion(double) override { return {}; }
};

robot::JointTrajectory OneKnot() {
  robot::JointTrajectory t;
  t.t_s = {0.0};
  t.q = {robot::JointVector::Zero()};
  return t;
}

TEST(InterruptGateTest, AfterTheInterruptNothingReachesTheDevices) {
  CountingArm arm;
  CountingGripper gripper;
  InterruptGate gate(arm, gripper);
  EXPECT_TRUE(gate.arm().Execute(OneKnot()).ok());
  gate.gripper().Command(0, 128, 100);
  EXPECT_EQ(arm.executes, 1);
  EXPECT_EQ(gripper.commands, 1);
  gate.Interrupt();
  gate.Interrupt();  // once
  EXPECT_TRUE(gate.interrupted());
  EXPECT_EQ(arm.stops, 1);
  EXPECT_THROW(gate.arm().Execute(OneKnot()), RuntimeFailure);
  EXPECT_THROW(gate.gripper().Command(0, 128, 100), RuntimeFailure);  // open nothing
  EXPECT_THROW(gate.gripper().Activate(1.0), RuntimeFailure);
  EXPECT_EQ(arm.executes, 1);
  EXPECT_EQ(gripper.commands, 1);
  gate.gripper().GetStatus();  // reading is still fine
}

}  // namespace
}  // namespace kittwin::real
