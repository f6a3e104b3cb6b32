// The URScript control program that the real arm backend uploads (kittwin_control.script, embedded
// at build time) and its register protocol, shared by src/real/ur_arm and the test peer. The host
// writes RTDE input registers (ints 24-27, doubles 24-35), the program answers on output int
// registers 24-27. Units: rad, m, s.
#pragma once

#include <cstdint>
#include <string>

namespace kittwin::real {

namespace reg {
// input_int_register_N
constexpr int kInCommandId = 24;  // a new id = a new command
constexpr int kInCommand = 25;    // UrCommand
constexpr int kInSequence = 26;   // servoj stream setpoint number
constexpr int kInStreamEnd = 27;  // 1 = last setpoint written
constexpr int kFirstInInt = 24, kNumInInts = 4;
// input_double_register_N
constexpr int kInTarget = 24;  // 24..29: joints (rad) or pose (m, rotation vector)
constexpr int kInAccel = 30;
constexpr int kInSpeed = 31;
constexpr int kInServoTime = 32;
constexpr int kInLookahead = 33;
constexpr int kInGain = 34;
constexpr int kInStallTimeout = 35;
constexpr int kFirstInDouble = 24, kNumInDoubles = 12;
// output_int_register_N
constexpr int kOutAckId = 24;
constexpr int kOutStatus = 25;  // UrCommandStatus
constexpr int kOutError = 26;   // UrCommandError
constexpr int kOutHeartbeat = 27;
constexpr int kFirstOutInt = 24, kNumOutInts = 4;
}  // namespace reg

enum class UrCommand : int32_t { kNone = 0, kMoveJ = 1, kMoveL = 2, kStop = 3, kServoStream = 4 };
enum class UrCommandStatus : int32_t { kIdle = 0, kBusy = 1, kDone = 2, kError = 3 };
enum class UrCommandError : int32_t {
  kNone = 0,
  kStreamStalled = 1,
  kUnknownCommand = 2,
  kAborted = 3,
  kNotSettled = 4,
};
const char* ToString(UrCommandError e);

/// The full text of kittwin_control.script (starts with comments, then "def kittwin_control():").
const char* ControlScript();
constexpr const char* kControlProgramName = "kittwin_control";

/// A one-line program that stops the arm (sent over port 30002 when RTDE is gone; it replaces
/// the running control program).
std::string StopScript(double decel_rad_s2);

}  // namespace kittwin::real
