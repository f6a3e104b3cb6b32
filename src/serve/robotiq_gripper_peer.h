// A peer that plays a Robotiq 3-finger gripper (kittwin serve, tests)
// on 127.0.0.1 with libmodbus's own server side
// (modbus_new_tcp + modbus_tcp_listen + modbus_receive/modbus_reply over a register mapping):
// function 16 writes the 8 command registers, function 4 reads the 8 status registers, byte layout
// as the data sheet. A GripperModel turns the request into status (activation sequence, fingers
// moving toward the request, contact with a simulated object); a simulator can stand behind it.
// Faults: a gFLT code, and a gripper that stops answering. Every thread stops in Stop().
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "hw/gripper.h"
#include "real/robotiq_registers.h"

namespace kittwin::serve {

/// Turns the latest request into the gripper's status; Step() is called with the elapsed time.
class GripperModel {
 public:
  virtual ~GripperModel() = default;
  virtual hw::GripperStatus Step(double dt, const real::robotiq::Request& request) = 0;
};

/// Activation takes activation_time_s; fingers move toward rPR at a speed set by rSP; while
/// closing, a finger that reaches object_at stops there with gDT = 2 (contact).
class SimpleGripperModel : public GripperModel {
 public:
  struct Options {
    double activation_time_s = 0.2;
    std::optional<int> object_at;  // position count where the fingers meet an object
    uint8_t activation_fault = 0;  // gFLT raised when activation is requested (0 = none)
  };
  explicit SimpleGripperModel(Options o) : o_(o) {}
  hw::GripperStatus Step(double dt, const real::robotiq::Request& request) override;

 private:
  Options o_;
  hw::GripperStatus s_;
  double activation_s_ = 0;
  std::array<double, 4> pos_{};
};

struct GripperPeerOptions {
  SimpleGripperModel::Options simple;
  std::shared_ptr<GripperModel> model;     // null: SimpleGripperModel(simple)
  double max_elapsed_per_request_s = 1e9;  // caps the model time advanced per request
  int port = 0;                            // 0: a free port
};

class RobotiqGripperPeer {
 public:
  explicit RobotiqGripperPeer(GripperPeerOptions options);
  ~RobotiqGripperPeer();
  void Stop();

  int port() const { return port_; }
  /// From now on requests are read but never answered (the client times out).
  void StopAnswering() { silent_ = true; }
  /// Overrides gFLT in every status from now on (0 = the model's own).
  void SetFault(uint8_t gFLT) { forced_fault_ = gFLT; }

  std::vector<int> unit_ids() const;        // unit id of every request
  std::vector<int> function_codes() const;  // function code of every request
  real::robotiq::Request last_request() const;

 private:
  void Loop();

  GripperPeerOptions options_;
  void* ctx_ = nullptr;      // modbus_t
  void* mapping_ = nullptr;  // modbus_mapping_t
  int listen_fd_ = -1;
  int port_ = 0;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> silent_{false};
  std::atomic<uint8_t> forced_fault_{0};
  mutable std::mutex mutex_;
  std::vector<int> unit_ids_, functions_;
  real::robotiq::Request request_;
};

}  // namespace kittwin::serve
