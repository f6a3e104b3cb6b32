// hw::Gripper for a real Robotiq 3-finger gripper over Modbus TCP (libmodbus): port 502, unit id
// 2, commands with function 16 from register 0, status with function 4 from register 0 (byte
// layout in robotiq_registers.h). All fingers move together (rICF = 0). Activate() resets and
// activates the gripper when it is not active or reports a fault, then waits for gIMC = 3; faults
// (gFLT) make it return false with fault_text(). SetMode() waits for the mode change (gIMC = 3).
// A gripper that does not answer within response_timeout_s (or a lost connection) throws
// RuntimeFailure naming host, port, unit id and the Modbus error: that is a device failure.
#pragma once

#include <mutex>
#include <string>

#include "hw/gripper.h"
#include "real/robotiq_registers.h"

typedef struct _modbus modbus_t;

namespace kittwin::real {

struct RobotiqConfig {
  std::string host = "127.0.0.1";
  int port = robotiq::kDefaultPort;
  int unit_id = robotiq::kDefaultUnitId;
  double response_timeout_s = 0.5;
  double poll_period_s = 0.01;  // status poll while waiting (the gripper updates at 100 Hz)
  double mode_change_timeout_s = 5.0;
};

class RobotiqGripper : public hw::Gripper {
 public:
  explicit RobotiqGripper(RobotiqConfig config);
  ~RobotiqGripper() override;
  RobotiqGripper(const RobotiqGripper&) = delete;
  RobotiqGripper& operator=(const RobotiqGripper&) = delete;

  /// Opens the Modbus TCP connection; throws RuntimeFailure naming host, port and the cause.
  void Connect();
  void Disconnect();
  bool connected() const { return ctx_ != nullptr; }
  const RobotiqConfig& config() const { return config_; }

  /// Why the last Activate/SetMode/WaitForMotion did not succeed ("" if it did).
  std::string last_error() const;
  /// The request bytes last written (for logs and tests).
  robotiq::Request last_request() const;

 protected:
  bool DoActivate(double timeout_s) override;
  void DoSetMode(hw::GripperMode mode) override;
  void DoCommand(uint8_t position, uint8_t speed, uint8_t force) override;
  hw::GripperStatus DoGetStatus() override;
  hw::GripperStatus DoWaitForMotion(double timeout_s) override;

 private:
  void Write(const robotiq::Request& r);  // throws RuntimeFailure
  hw::GripperStatus Read();                   // throws RuntimeFailure
  [[noreturn]] void Fail(const std::string& what, int err);
  void Sleep() const;
  std::string Where() const;

  RobotiqConfig config_;
  modbus_t* ctx_ = nullptr;
  robotiq::Request request_;
  std::string last_error_;
  mutable std::mutex mutex_;
};

}  // namespace kittwin::real
