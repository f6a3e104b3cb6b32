#include "real/ur_arm.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "common/log.h"
#include "real/real_clock.h"
#include "real/tcp_socket.h"

namespace kittwin::real {
namespace {

constexpr int32_t kRobotModeRunning = 7;
constexpr int32_t kSafetyNormal = 1;
constexpr uint32_t kRuntimePlaying = 2;

}  // namespace

std::string UrArm::RobotModeName(int m) {
  static const char* names[] = {"no controller", "disconnected", "confirm safety",
                                "booting",       "power off",    "power on",
                                "idle",          "backdrive",    "running"};
  const std::string n = (m >= -1 && m <= 7) ? names[m + 1] : "unknown";
  return std::to_string(m) + " (" + n + ")";
}

std::string UrArm::SafetyModeName(int m) {
  static const char* names[] = {"normal",
                                "reduced",
                                "protective stop",
                                "recovery",
                                "safeguard stop",
                                "system emergency stop",
                                "robot emergency stop",
                                "violation",
                                "fault"};
  const std::string n = (m >= 1 && m <= 9) ? names[m - 1] : "unknown";
  return std::to_string(m) + " (" + n + ")";
}

std::string UrArm::RuntimeStateName(uint32_t s) {
  static const char* names[] = {"stopping", "stopped", "playing", "pausing", "paused", "resuming"};
  const std::string n = s <= 5 ? names[s] : "unknown";
  return std::to_string(s) + " (" + n + ")";
}

UrArm::UrArm(UrArmConfig config) : config_(std::move(config)) {}

UrArm::~UrArm() { Disconnect(); }

void UrArm::Disconnect() {
  if (rtde_) rtde_->Close();
}

void UrArm::Connect() {
  RtdeOptions o;
  o.host = config_.host;
  o.port = config_.rtde_port;
  o.frequency_hz = 1.0 / config_.servo_period_s;
  o.connect_timeout_s = config_.connect_timeout_s;
  o.watchdog_s = config_.watchdog_s;
  rtde_ = std::make_unique<RtdeClient>(o);
  rtde_->Connect();
  auto first = rtde_->WaitForNext(0);
  if (!first) {
    const std::string why = rtde_->health_message();
    rtde_->Close();
    throw RuntimeFailure("UR " + config_.host + ": no state package after connecting (" + why +
                         ")");
  }
  // Clear the command registers before the program reads them: command id 0, no command.
  command_id_ = 0;
  rtde_->Send(Inputs(0, UrCommand::kNone, robot::JointVector::Zero(), 0, false));

  {
    TcpSocket script =
        TcpSocket::Connect(config_.host, config_.script_port, config_.connect_timeout_s);
    std::string program = ControlScript();
    if (program.empty() || program.back() != '\n') program += '\n';
    if (!script.SendAll(program)) {
      throw RuntimeFailure("UR " + config_.host + ":" + std::to_string(config_.script_port) +
                           ": could not send the kittwin_control program");
    }
    script.ShutdownWrite();
  }
  // Running = our program plays and its heartbeat moves. The program starts its heartbeat at 0,
  // so where one from before was counting (a program an earlier connection left running, until
  // the controller has replaced it), the beat must first fall back below where it stood.
  const auto t0 = std::chrono::steady_clock::now();
  RtdeState s = *first;
  const int32_t beat0 = s.output_int[reg::kOutHeartbeat - reg::kFirstOutInt];
  bool restarted = beat0 <= 0;
  int32_t last_beat = beat0;
  bool beat_moved = false;
  while (SecondsSince(t0) < config_.script_start_timeout_s) {
    auto next = rtde_->WaitForNext(s.sequence);
    if (!next) {
      const std::string why = rtde_->health_message();
      rtde_->Close();
      throw RuntimeFailure("UR " + config_.host + ": state stream lost while starting " +
                           kControlProgramName + " (" + why + ")");
    }
    s = *next;
    const int32_t beat = s.output_int[reg::kOutHeartbeat - reg::kFirstOutInt];
    if (!restarted) {
      restarted = beat < beat0;
      last_beat = beat;
      continue;
    }
    if (beat != last_beat && s.runtime_state == kRuntimePlaying) {
      beat_moved = true;
      break;
    }
  }
  if (!beat_moved) {
    rtde_->Close();
    throw RuntimeFailure("UR " + config_.host + ": " + kControlProgramName +
                         " did not start within " + std::to_string(config_.script_start_timeout_s) +
                         " s (robot mode " + RobotModeName(s.robot_mode) + ", safety mode " +
                         SafetyModeName(s.safety_mode) + ", runtime state " +
                         RuntimeStateName(s.runtime_state) + "); " + StartHint(s));
  }
  command_id_ = s.output_int[reg::kOutAckId - reg::kFirstOutInt];
  KITTWIN_LOG(kInfo, "UR " << config_.host << ": " << kControlProgramName << " running, controller "
                           << rtde_->controller_version().ToString());
}

std::string UrArm::StartHint(const RtdeState& s) const {
  if (s.robot_mode != kRobotModeRunning) {
    return "the robot is not running: power it on and release the brakes on the pendant";
  }
  if (s.safety_mode != kSafetyNormal) {
    return "the safety mode is not normal: clear the stop on the pendant";
  }
  return "the robot runs and its safety mode is normal, but the program sent to port " +
         std::to_string(config_.script_port) +
         " did not start: on e-Series select remote control, and check that no other program "
         "holds the controller";
}

hw::MotionResult UrArm::CheckArrival(const RtdeState& s, const robot::JointVector& target) const {
  robot::JointVector e;
  for (int j = 0; j < 6; ++j) e[j] = s.actual_q[j] - target[j];
  if (e.cwiseAbs().maxCoeff() <= config_.arrival_tolerance_rad) return {hw::MotionStatus::kDone, ""};
  std::ostringstream m;
  m << "did not reach the target: joint errors [rad] =";
  for (int j = 0; j < 6; ++j) m << ' ' << e[j];
  m << " (tolerance " << config_.arrival_tolerance_rad << " rad), though " << kControlProgramName
    << " reported the motion done";
  KITTWIN_LOG(kError, "UR " << config_.host << ": " << m.str());
  return {hw::MotionStatus::kNotReached, m.str()};
}

hw::ArmState UrArm::DoGetState() {
  hw::ArmState a;
  if (!rtde_) return a;
  const RtdeState s = rtde_->Latest();
  for (int i = 0; i < 6; ++i) {
    a.q[i] = s.actual_q[i];
    a.qd[i] = s.actual_qd[i];
  }
  const auto& p = s.actual_TCP_pose;
  const Eigen::Vector3d rotvec(p[3], p[4], p[5]);
  const double angle = rotvec.norm();
  a.X_BF = Pose::Identity();
  if (angle > 1e-12) a.X_BF.linear() = Eigen::AngleAxisd(angle, rotvec / angle).toRotationMatrix();
  a.X_BF.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  a.ready = rtde_->streaming() && s.sequence > 0 && NotReadyReason(s).empty();
  return a;
}

std::string UrArm::NotReadyReason(const RtdeState& s) const {
  if (s.robot_mode != kRobotModeRunning) return "robot mode is " + RobotModeName(s.robot_mode);
  if (s.safety_mode != kSafetyNormal) return "safety mode is " + SafetyModeName(s.safety_mode);
  if (s.runtime_state != kRuntimePlaying) {
    return std::string(kControlProgramName) + " is not running (runtime state " +
           RuntimeStateName(s.runtime_state) + "); Connect() again";
  }
  return "";
}

RtdeInputs UrArm::Inputs(int32_t id, UrCommand command, const robot::JointVector& target,
                         int32_t seq, bool end) const {
  RtdeInputs in;
  in.ints[reg::kInCommandId - reg::kFirstInInt] = id;
  in.ints[reg::kInCommand - reg::kFirstInInt] = static_cast<int32_t>(command);
  in.ints[reg::kInSequence - reg::kFirstInInt] = seq;
  in.ints[reg::kInStreamEnd - reg::kFirstInInt] = end ? 1 : 0;
  for (int j = 0; j < 6; ++j) in.doubles[reg::kInTarget - reg::kFirstInDouble + j] = target[j];
  in.doubles[reg::kInAccel - reg::kFirstInDouble] = config_.stop_decel_rad_s2;
  in.doubles[reg::kInSpeed - reg::kFirstInDouble] = config_.limits.max_joint_speed_rad_s;
  in.doubles[reg::kInServoTime - reg::kFirstInDouble] = config_.servo_period_s;
  in.doubles[reg::kInLookahead - reg::kFirstInDouble] = config_.servo_lookahead_s;
  in.doubles[reg::kInGain - reg::kFirstInDouble] = config_.servo_gain;
  in.doubles[reg::kInStallTimeout - reg::kFirstInDouble] = config_.stream_stall_timeout_s;
  return in;
}

std::optional<hw::MotionResult> UrArm::CheckDuringMotion(const RtdeState& s, int32_t id) const {
  if (command_id_ != id) {  // Stop() from another thread (Ctrl-C) sent a stop command
    return hw::MotionResult{hw::MotionStatus::kProtectiveStop, "stopped by the host (Stop())"};
  }
  if (s.safety_mode != kSafetyNormal) {
    return hw::MotionResult{hw::MotionStatus::kProtectiveStop,
                        "the controller reports safety mode " + SafetyModeName(s.safety_mode)};
  }
  if (s.robot_mode != kRobotModeRunning) {
    return hw::MotionResult{hw::MotionStatus::kProtectiveStop,
                        "the robot left running mode: " + RobotModeName(s.robot_mode)};
  }
  if (s.runtime_state != kRuntimePlaying) {
    return hw::MotionResult{hw::MotionStatus::kProtectiveStop, std::string(kControlProgramName) +
                                                           " stopped (runtime state " +
                                                           RuntimeStateName(s.runtime_state) + ")"};
  }
  const int32_t ack = s.output_int[reg::kOutAckId - reg::kFirstOutInt];
  const int32_t status = s.output_int[reg::kOutStatus - reg::kFirstOutInt];
  if (ack == id && status == static_cast<int32_t>(UrCommandStatus::kError)) {
    const auto e = static_cast<UrCommandError>(s.output_int[reg::kOutError - reg::kFirstOutInt]);
    const std::string m = std::string(kControlProgramName) + " reports: " + ToString(e);
    if (e == UrCommandError::kStreamStalled) return hw::MotionResult{hw::MotionStatus::kConnectionLost, m};
    if (e == UrCommandError::kNotSettled) return hw::MotionResult{hw::MotionStatus::kTimeout, m};
    return hw::MotionResult{hw::MotionStatus::kRejected, m};
  }
  return std::nullopt;
}

void UrArm::SendStopCommand() {
  if (!rtde_) return;
  robot::JointVector target;
  {
    std::lock_guard<std::mutex> lock(target_mutex_);
    target = last_target_;
  }
  rtde_->Send(Inputs(++command_id_, UrCommand::kStop, target, 0, false));
}

void UrArm::SendStopScript() {
  try {
    TcpSocket script =
        TcpSocket::Connect(config_.host, config_.script_port, config_.connect_timeout_s);
    script.SendAll(StopScript(config_.stop_decel_rad_s2));
    script.ShutdownWrite();
  } catch (const RuntimeFailure& e) {
    KITTWIN_LOG(kError, "UR " << config_.host << ": could not send the stop program: " << e.what());
  }
}

hw::MotionResult UrArm::Fault(hw::MotionStatus status, const std::string& message) {
  SendStopCommand();
  if (status == hw::MotionStatus::kConnectionLost) {
    SendStopScript();
    if (rtde_) rtde_->Close();
  }
  KITTWIN_LOG(kError, "UR " << config_.host << ": " << ToString(status) << ": " << message
                            << " (arm stopped; kittwin does not retry the motion)");
  return {status, message};
}

hw::MotionResult UrArm::DoExecute(const robot::JointTrajectory& trajectory) {
  if (!rtde_ || rtde_->health() == RtdeHealth::kNotConnected) {
    return {hw::MotionStatus::kRejected, "the arm is not connected (Connect() first)"};
  }
  if (!rtde_->streaming()) {
    return {hw::MotionStatus::kConnectionLost,
            "the connection to the controller was lost earlier (" + rtde_->health_message() +
                "); kittwin does not reconnect by itself: Connect() again"};
  }
  const RtdeState s0 = rtde_->Latest();
  if (const std::string why = NotReadyReason(s0); !why.empty()) {
    return {hw::MotionStatus::kRejected, "robot not ready: " + why};
  }
  robot::JointVector q_actual;
  for (int i = 0; i < 6; ++i) q_actual[i] = s0.actual_q[i];
  const double start_error = (trajectory.q.front() - q_actual).cwiseAbs().maxCoeff();
  if (start_error > config_.start_tolerance_rad) {
    std::ostringstream m;
    m << "the trajectory starts " << start_error << " rad away from the actual joints (tolerance "
      << config_.start_tolerance_rad << " rad)";
    return {hw::MotionStatus::kRejected, m.str()};
  }
  const auto setpoints = SampleTrajectory(trajectory, config_.servo_period_s, config_.time_scale);
  if (auto why = CheckSetpoints(setpoints, config_.servo_period_s, config_.limits)) {
    return {hw::MotionStatus::kRejected, *why};
  }

  const int32_t id = ++command_id_;
  ++motions_sent_;
  SetLastTarget(setpoints.front());
  const bool single = setpoints.size() == 1;
  if (!rtde_->Send(Inputs(id, UrCommand::kServoStream, setpoints.front(), 0, single))) {
    return Fault(hw::MotionStatus::kConnectionLost, "could not write the command registers");
  }
  uint64_t seq = s0.sequence;
  // Wait until the program took the command.
  const auto t_ack = std::chrono::steady_clock::now();
  while (true) {
    auto s = rtde_->WaitForNext(seq);
    if (!s) return Fault(hw::MotionStatus::kConnectionLost, rtde_->health_message());
    seq = s->sequence;
    if (auto fault = CheckDuringMotion(*s, id)) return Fault(fault->status, fault->message);
    if (s->output_int[reg::kOutAckId - reg::kFirstOutInt] == id) break;
    if (SecondsSince(t_ack) > config_.ack_timeout_s) {
      return Fault(hw::MotionStatus::kTimeout, std::string(kControlProgramName) +
                                               " did not take the command within " +
                                               std::to_string(config_.ack_timeout_s) + " s");
    }
  }
  // Stream: one setpoint per state package.
  for (size_t i = 1; i < setpoints.size(); ++i) {
    auto s = rtde_->WaitForNext(seq);
    if (!s) return Fault(hw::MotionStatus::kConnectionLost, rtde_->health_message());
    seq = s->sequence;
    if (auto fault = CheckDuringMotion(*s, id)) return Fault(fault->status, fault->message);
    SetLastTarget(setpoints[i]);
    const bool end = i + 1 == setpoints.size();
    if (!rtde_->Send(
            Inputs(id, UrCommand::kServoStream, setpoints[i], static_cast<int32_t>(i), end))) {
      return Fault(hw::MotionStatus::kConnectionLost, "could not write a setpoint");
    }
  }
  // Wait for done.
  const auto t_end = std::chrono::steady_clock::now();
  while (true) {
    auto s = rtde_->WaitForNext(seq);
    if (!s) return Fault(hw::MotionStatus::kConnectionLost, rtde_->health_message());
    seq = s->sequence;
    if (auto fault = CheckDuringMotion(*s, id)) return Fault(fault->status, fault->message);
    if (s->output_int[reg::kOutAckId - reg::kFirstOutInt] == id &&
        s->output_int[reg::kOutStatus - reg::kFirstOutInt] ==
            static_cast<int32_t>(UrCommandStatus::kDone)) {
      return CheckArrival(*s, setpoints.back());
    }
    if (SecondsSince(t_end) > config_.settle_timeout_s) {
      return Fault(hw::MotionStatus::kTimeout, "the arm did not report the end of the motion within " +
                                               std::to_string(config_.settle_timeout_s) + " s");
    }
  }
}

void UrArm::DoStop() {
  if (!rtde_ || !rtde_->streaming()) {
    if (rtde_ && rtde_->health() != RtdeHealth::kNotConnected) SendStopScript();
    return;
  }
  SendStopCommand();
}

}  // namespace kittwin::real
