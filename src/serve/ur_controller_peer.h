// A peer that plays a UR controller (kittwin serve and the real backend's tests)
// on 127.0.0.1 for the real arm backend: the RTDE server
// (protocol v2 byte for byte: version, controller version, output/input recipes with NOT_FOUND and
// IN_USE, start, pause, data packages at 125 Hz) and the script port (receives URScript programs).
// When kittwin_control arrives it emulates that program's register protocol (commands, servoj
// stream, done/error, heartbeat) against an ArmModel, so the joint state can come from a simple
// kinematic model or from a simulator. Scripted faults: protective stop mid-move, dropped
// connection, a slow (late) package, a rejected protocol version. Every thread stops in Stop().
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "real/tcp_socket.h"
#include "robot/joint_trajectory.h"

namespace kittwin::serve {

/// What stands behind the peer. Step() is called at 125 Hz from the peer's thread.
class ArmModel {
 public:
  virtual ~ArmModel() = default;
  /// Advances dt seconds toward `target` (servoj) or holds still (`target` null: stopped).
  /// `last_setpoint`: the host marked `target` as the last setpoint of the stream.
  virtual void Step(double dt, const robot::JointVector* target, bool last_setpoint) = 0;
  virtual robot::JointVector q() const = 0;
  virtual robot::JointVector qd() const = 0;
  /// True while the model is still executing what it was given (the program waits for it).
  virtual bool busy() const { return false; }
};

/// Follows servoj targets at up to max_speed rad/s per joint; stops at once when told.
class KinematicArmModel : public ArmModel {
 public:
  explicit KinematicArmModel(const robot::JointVector& q0, double max_speed_rad_s = 3.0)
      : q_(q0), max_speed_(max_speed_rad_s) {}
  void Step(double dt, const robot::JointVector* target, bool last_setpoint) override;
  robot::JointVector q() const override { return q_; }
  robot::JointVector qd() const override { return qd_; }

 private:
  robot::JointVector q_;
  robot::JointVector qd_ = robot::JointVector::Zero();
  double max_speed_;
};

struct UrPeerOptions {
  enum class Fault { kNone, kProtectiveStop, kDropConnection, kSlowPacket };
  int rtde_port = 0, script_port = 0;        // 0: a free port each
  bool accept_protocol_v2 = true;            // false: answer the version request with "rejected"
  std::vector<std::string> unknown_outputs;  // answered NOT_FOUND
  std::vector<std::string> inputs_in_use;    // answered IN_USE
  int32_t robot_mode = 7;
  int32_t safety_mode = 1;
  bool run_programs = true;  // false: programs arrive but never start
  // The controller takes this long to replace a running program with one that arrived (the
  // program before goes on beating meanwhile), as a busy controller may.
  double program_replace_delay_s = 0.0;
  Fault fault = Fault::kNone;
  int fault_after_setpoints = 20;  // streamed setpoints before the fault strikes
  double slow_packet_delay_s = 0.4;
  double settle_timeout_s = 2.0;  // after the last setpoint, as kittwin_control's 2 s
  bool done_without_arriving = false;  // report done once the model is idle, wherever it is
  robot::JointVector q0 = robot::JointVector::Zero();
  std::shared_ptr<ArmModel> model;  // null: a KinematicArmModel at q0
};

/// A change of input_int_register_24 (the command id) as the host wrote it.
struct PeerCommand {
  int32_t id = 0;
  int32_t command = 0;
  int setpoints_before = 0;  // stream setpoints received before this command
};

class UrControllerPeer {
 public:
  explicit UrControllerPeer(UrPeerOptions options);
  ~UrControllerPeer();
  void Stop();

  int rtde_port() const { return rtde_.port(); }
  int script_port() const { return script_.port(); }

  std::vector<PeerCommand> commands() const;  // every command id the host wrote
  std::vector<std::string> programs() const;  // every program received on the script port
  std::vector<uint16_t> requested_versions() const;
  int setpoints() const;  // servoj stream setpoints the host wrote (sequence advances)
  bool fault_struck() const { return fault_struck_; }
  robot::JointVector q() const;
  int32_t safety_mode() const;
  uint64_t packages_sent() const { return packages_sent_; }
  /// Changes the controller's modes while running (a program only starts in 7 running / 1 normal).
  void SetRobotMode(int32_t mode);
  void SetSafetyMode(int32_t mode);

 private:
  void RtdeLoop();
  void ScriptLoop();
  void Serve(real::TcpSocket& client);
  void Tick(double dt);  // program emulation + model step; mutex held

  UrPeerOptions options_;
  real::TcpListener rtde_;
  real::TcpListener script_;
  std::thread rtde_thread_, script_thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> fault_struck_{false};
  std::atomic<uint64_t> packages_sent_{0};

  mutable std::mutex mutex_;
  // Controller state.
  int32_t robot_mode_, safety_mode_;
  uint32_t runtime_state_ = 1;  // stopped until a program runs
  std::array<int32_t, 48> in_int_{};
  std::array<double, 48> in_double_{};
  std::array<int32_t, 48> out_int_{};
  std::vector<std::string> output_names_;
  std::vector<std::string> input_names_;
  double time_s_ = 0;
  // Emulated kittwin_control.
  bool program_running_ = false;
  int start_delay_ticks_ = 0;
  int32_t last_id_ = 0;
  int32_t heartbeat_ = 0;
  bool streaming_ = false;
  int32_t stream_id_ = 0, stream_seq_ = 0;
  robot::JointVector stream_target_ = robot::JointVector::Zero();
  double stale_s_ = 0, settle_s_ = 0;
  bool holding_ = false;  // servo target active
  // Records.
  std::vector<PeerCommand> commands_;
  int32_t last_logged_id_ = 0;
  std::vector<std::string> programs_;
  std::vector<uint16_t> versions_;
  int setpoints_ = 0;
};

}  // namespace kittwin::serve
