// hw::Arm for a real UR10 (CB3 >= 3.4 or e-Series), no URCap needed: state over RTDE (port 30004,
// 125 Hz), motion through the kittwin_control URScript program (uploaded over port 30002 by
// Connect) fed with servoj setpoints through RTDE input registers, one per state package, exactly
// as the planner timed them (times stretched by time_scale >= 1). Before any motion: robot mode 7
// (running), safety mode 1 (normal), control program playing, start near the actual joints, joint
// limits, workspace box and speed caps on every setpoint; otherwise kRejected and nothing is sent.
// During motion: a protective stop, a lost connection or a state package later than watchdog_s
// stops the arm and returns the status; motion is never retried. Connect() throws RuntimeFailure.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "hw/arm.h"
#include "real/motion_guard.h"
#include "real/rtde_client.h"
#include "real/ur_control_script.h"

namespace kittwin::real {

struct UrArmConfig {
  std::string host = "127.0.0.1";
  int rtde_port = 30004;
  int script_port = 30002;
  double connect_timeout_s = 2.0;
  double watchdog_s = 0.1;              // state package gap that counts as a lost connection
  double script_start_timeout_s = 3.0;  // for kittwin_control to report it runs
  double ack_timeout_s = 0.5;           // for the program to take a command
  double settle_timeout_s = 2.0;        // after the last setpoint, to report done
  double stream_stall_timeout_s = 0.1;  // robot side: no new setpoint for longer -> stopj
  double time_scale = 1.0;              // >= 1: every trajectory runs this many times slower
  double servo_period_s = 0.008;        // one setpoint per RTDE package at 125 Hz
  double servo_lookahead_s = 0.1;
  double servo_gain = 300;
  double stop_decel_rad_s2 = 2.0;
  double start_tolerance_rad = 0.02;  // first knot vs actual joints
  double arrival_tolerance_rad = 0.01;  // actual joints vs the last knot once "done" is reported
  MotionLimits limits;
};

class UrArm : public hw::Arm {
 public:
  explicit UrArm(UrArmConfig config);
  ~UrArm() override;

  /// Connects RTDE, uploads kittwin_control and waits until it runs. Throws RuntimeFailure
  /// naming the step (connection, protocol version, recipe, program start and the robot mode).
  void Connect();
  /// Stops the stream and closes the connection (the control program stops itself when the
  /// setpoints stop; it is left running idle otherwise).
  void Disconnect();
  bool connected() const { return rtde_ && rtde_->streaming(); }

  const UrArmConfig& config() const { return config_; }
  RtdeState LatestRtdeState() const { return rtde_ ? rtde_->Latest() : RtdeState(); }
  rtde::ControllerVersion controller_version() const {
    return rtde_ ? rtde_->controller_version() : rtde::ControllerVersion();
  }
  /// Number of motion commands sent since construction (for logs and tests).
  int motions_sent() const { return motions_sent_; }

  /// Names of robot_mode, safety_mode and runtime_state values, as in the data sheet.
  static std::string RobotModeName(int mode);
  static std::string SafetyModeName(int mode);
  static std::string RuntimeStateName(uint32_t state);

 protected:
  hw::ArmState DoGetState() override;
  hw::MotionResult DoExecute(const robot::JointTrajectory& trajectory) override;
  void DoStop() override;

 private:
  std::optional<hw::MotionResult> CheckDuringMotion(const RtdeState& s, int32_t id) const;
  std::string NotReadyReason(const RtdeState& s) const;
  /// kDone if the actual joints of `s` are within arrival_tolerance_rad of `target`, else
  /// kNotReached with every joint's error.
  hw::MotionResult CheckArrival(const RtdeState& s, const robot::JointVector& target) const;
  /// What to do when kittwin_control's heartbeat did not start, from the modes seen in `s`.
  std::string StartHint(const RtdeState& s) const;
  RtdeInputs Inputs(int32_t id, UrCommand command, const robot::JointVector& target, int32_t seq,
                    bool end) const;
  /// Stops the arm after a fault: the stop command over RTDE if the socket is open, and over the
  /// script port too when the connection is in doubt (then RTDE is closed: Connect() again).
  hw::MotionResult Fault(hw::MotionStatus status, const std::string& message);
  void SendStopCommand();
  void SetLastTarget(const robot::JointVector& q) {
    std::lock_guard<std::mutex> lock(target_mutex_);
    last_target_ = q;
  }
  void SendStopScript();

  UrArmConfig config_;
  std::unique_ptr<RtdeClient> rtde_;
  std::atomic<int32_t> command_id_{0};  // Stop() may come from another thread (Ctrl-C)
  int motions_sent_ = 0;
  mutable std::mutex target_mutex_;  // guards last_target_ for a Stop() from another thread
  robot::JointVector last_target_ = robot::JointVector::Zero();
};

}  // namespace kittwin::real
