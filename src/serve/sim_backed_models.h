// Peer models with the twin standing behind them: the UR controller peer's ArmModel driven by the
// simulated arm (src/sim SimArm), and the gripper peer's GripperModel driven by the simulated
// gripper, so the real backends' wire protocols run against the physics world. SimArm takes whole
// trajectories (no servo input), so SimArmModel collects the streamed setpoints and, when the host
// marks the last one, executes the stream on the simulated arm in a worker thread while the peer
// keeps reporting the simulated joints (cached at every physics step).
#pragma once

#include <mutex>
#include <thread>
#include <vector>

#include "sim/sim_arm.h"
#include "sim/sim_clock.h"
#include "sim/sim_gripper.h"
#include "serve/robotiq_gripper_peer.h"
#include "serve/ur_controller_peer.h"

namespace kittwin::serve {

class SimArmModel : public ArmModel {
 public:
  SimArmModel(sim::SimArm& arm, sim::SimClock& clock, double period_s = 0.008);
  ~SimArmModel() override;
  void Step(double dt, const robot::JointVector* target, bool last_setpoint) override;
  robot::JointVector q() const override;
  robot::JointVector qd() const override;
  bool busy() const override;
  /// Results of the simulated executions so far.
  std::vector<hw::MotionResult> results() const;

 private:
  sim::SimArm& arm_;
  double period_s_;
  mutable std::mutex mutex_;
  robot::JointVector q_, qd_;
  std::vector<robot::JointVector> stream_;
  std::thread worker_;
  bool running_ = false;
  std::vector<hw::MotionResult> results_;
};

class SimGripperModel : public GripperModel {
 public:
  SimGripperModel(sim::SimGripper& gripper, sim::SimClock& clock)
      : gripper_(gripper), clock_(clock) {}
  hw::GripperStatus Step(double dt, const real::robotiq::Request& request) override;

 private:
  sim::SimGripper& gripper_;
  sim::SimClock& clock_;
  real::robotiq::Request last_;
  bool first_ = true;
};

}  // namespace kittwin::serve
