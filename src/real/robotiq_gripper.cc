#include "real/robotiq_gripper.h"

#include <modbus.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "common/error.h"
#include "common/log.h"
#include "real/real_clock.h"

namespace kittwin::real {
namespace {

using Clock = std::chrono::steady_clock;

std::string Hex(uint8_t v) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "0x%02X", v);
  return buf;
}

}  // namespace

RobotiqGripper::RobotiqGripper(RobotiqConfig config) : config_(std::move(config)) {}

RobotiqGripper::~RobotiqGripper() { Disconnect(); }

std::string RobotiqGripper::Where() const {
  return "Robotiq gripper " + config_.host + ":" + std::to_string(config_.port) + " unit " +
         std::to_string(config_.unit_id);
}

void RobotiqGripper::Connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (ctx_) return;
  const std::string port = std::to_string(config_.port);
  modbus_t* ctx = modbus_new_tcp_pi(config_.host.c_str(), port.c_str());
  if (!ctx) throw RuntimeFailure(Where() + ": cannot create a Modbus context");
  modbus_set_slave(ctx, config_.unit_id);
  const double t = config_.response_timeout_s;
  const auto sec = static_cast<uint32_t>(t);
  const auto usec = static_cast<uint32_t>(std::lround((t - sec) * 1e6));
  modbus_set_response_timeout(ctx, sec, usec);
  if (modbus_connect(ctx) != 0) {
    const std::string err = modbus_strerror(errno);
    modbus_free(ctx);
    throw RuntimeFailure(Where() + ": cannot connect: " + err);
  }
  ctx_ = ctx;
}

void RobotiqGripper::Disconnect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (ctx_) {
    modbus_close(ctx_);
    modbus_free(ctx_);
    ctx_ = nullptr;
  }
}

void RobotiqGripper::Fail(const std::string& what, int err) {
  const std::string message =
      Where() + ": " + what + ": " + modbus_strerror(err) +
      (err == ETIMEDOUT ? " (no answer within " + std::to_string(config_.response_timeout_s) + " s)"
                        : "");
  last_error_ = message;
  throw RuntimeFailure(message);
}

void RobotiqGripper::Write(const robotiq::Request& r) {
  if (!ctx_) throw RuntimeFailure(Where() + ": not connected (Connect() first)");
  const robotiq::Registers regs = robotiq::PackBytes(robotiq::Encode(r));
  if (modbus_write_registers(ctx_, 0, robotiq::kNumRegisters, regs.data()) !=
      robotiq::kNumRegisters) {
    const int err = errno;
    modbus_flush(ctx_);
    Fail("writing the command registers (function 16) failed", err);
  }
  request_ = r;
}

hw::GripperStatus RobotiqGripper::Read() {
  if (!ctx_) throw RuntimeFailure(Where() + ": not connected (Connect() first)");
  robotiq::Registers regs{};
  if (modbus_read_input_registers(ctx_, 0, robotiq::kNumRegisters, regs.data()) !=
      robotiq::kNumRegisters) {
    const int err = errno;
    modbus_flush(ctx_);
    Fail("reading the status registers (function 4) failed", err);
  }
  return robotiq::DecodeStatus(robotiq::UnpackRegisters(regs));
}

void RobotiqGripper::Sleep() const {
  std::this_thread::sleep_for(std::chrono::duration<double>(config_.poll_period_s));
}

std::string RobotiqGripper::last_error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_error_;
}

robotiq::Request RobotiqGripper::last_request() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return request_;
}

bool RobotiqGripper::DoActivate(double timeout_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_error_.clear();
  hw::GripperStatus s = Read();
  if (s.gACT && s.gIMC == 3 && s.gFLT == 0) {
    request_.rACT = true;
    request_.rMOD = s.gMOD;
    return true;
  }
  // Reset (rACT = 0) clears a fault, then activate; the fingers home during activation.
  robotiq::Request reset;
  Write(reset);
  Sleep();
  robotiq::Request activate;
  activate.rACT = true;
  activate.rMOD = request_.rMOD;
  Write(activate);
  const auto t0 = Clock::now();
  while (true) {
    Sleep();
    s = Read();
    if (s.gACT && s.gIMC == 3) return true;
    if (s.gFLT != 0 && s.gFLT != 0x05) {  // 0x05: activation still running
      last_error_ =
          Where() + ": activation failed, gFLT " + Hex(s.gFLT) + ": " + robotiq::FaultText(s.gFLT);
      KITTWIN_LOG(kError, last_error_);
      return false;
    }
    if (SecondsSince(t0) > timeout_s) {
      last_error_ = Where() + ": activation did not complete within " + std::to_string(timeout_s) +
                    " s (gACT " + std::to_string(s.gACT) + ", gIMC " + std::to_string(s.gIMC) + ")";
      KITTWIN_LOG(kError, last_error_);
      return false;
    }
  }
}

void RobotiqGripper::DoSetMode(hw::GripperMode mode) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_error_.clear();
  robotiq::Request r = request_;
  r.rACT = true;
  r.rMOD = static_cast<uint8_t>(mode);
  r.rGTO = true;
  Write(r);
  const auto t0 = Clock::now();
  while (true) {
    Sleep();
    const hw::GripperStatus s = Read();
    if (s.gIMC == 3 && s.gMOD == static_cast<uint8_t>(mode)) return;
    if (s.gFLT != 0 && s.gFLT != 0x06) {
      last_error_ = Where() + ": mode change failed: " + robotiq::FaultText(s.gFLT);
      KITTWIN_LOG(kError, last_error_);
      return;
    }
    if (SecondsSince(t0) > config_.mode_change_timeout_s) {
      last_error_ = Where() + ": mode change did not complete within " +
                    std::to_string(config_.mode_change_timeout_s) + " s";
      KITTWIN_LOG(kError, last_error_);
      return;
    }
  }
}

void RobotiqGripper::DoCommand(uint8_t position, uint8_t speed, uint8_t force) {
  std::lock_guard<std::mutex> lock(mutex_);
  robotiq::Request r = request_;
  r.rACT = true;
  r.rGTO = true;
  r.rICF = false;
  r.rICS = false;
  for (int f = 0; f < 4; ++f) {
    r.rPR[f] = position;
    r.rSP[f] = speed;
    r.rFR[f] = force;
  }
  Write(r);
}

hw::GripperStatus RobotiqGripper::DoGetStatus() {
  std::lock_guard<std::mutex> lock(mutex_);
  return Read();
}

hw::GripperStatus RobotiqGripper::DoWaitForMotion(double timeout_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_error_.clear();
  const auto t0 = Clock::now();
  while (true) {
    const hw::GripperStatus s = Read();
    if (s.gFLT != 0) {
      last_error_ = Where() + ": fault " + Hex(s.gFLT) + ": " + robotiq::FaultText(s.gFLT);
      KITTWIN_LOG(kError, last_error_);
      return s;
    }
    // gPR echoes the request once the gripper took it; before that gSTA is the previous motion's.
    if (s.gPR[0] == request_.rPR[0] && s.gSTA != 0) return s;
    if (SecondsSince(t0) > timeout_s) {
      last_error_ = Where() + ": fingers still moving after " + std::to_string(timeout_s) + " s";
      KITTWIN_LOG(kWarn, last_error_);
      return s;
    }
    Sleep();
  }
}

}  // namespace kittwin::real
