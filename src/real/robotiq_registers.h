// The Robotiq 3-finger gripper's Modbus register map (data sheet): 16 bytes each way, packed two
// per 16-bit register, high byte first. Robot -> gripper (function 16 from register 0):
// byte 0 rACT|rMOD<<1|rGTO<<3|rATR<<4, byte 1 rGLV|rICF<<2|rICS<<3, byte 2 reserved, 3..14
// rPR/rSP/rFR for A, B, C, S. Gripper -> robot (function 4 from register 0): byte 0
// gACT|gMOD<<1|gGTO<<3|gIMC<<4|gSTA<<6, byte 1 gDTA..gDTS, byte 2 gFLT, 3..14 gPR/gPO/gCU.
// Shared by the Modbus client (robotiq_gripper) and the test peer.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "hw/gripper.h"

namespace kittwin::real::robotiq {

constexpr int kNumRegisters = 8;  // 16 bytes
constexpr int kDefaultPort = 502;
constexpr int kDefaultUnitId = 2;

using Registers = std::array<uint16_t, kNumRegisters>;
using Bytes = std::array<uint8_t, 2 * kNumRegisters>;

Registers PackBytes(const Bytes& bytes);    // byte 2k -> high byte of register k
Bytes UnpackRegisters(const Registers& r);  // inverse

/// The robot output (command) bytes.
struct Request {
  bool rACT = false;
  uint8_t rMOD = 0;  // GripperMode
  bool rGTO = false;
  bool rATR = false;
  bool rGLV = false;
  bool rICF = false;             // individual finger control
  bool rICS = false;             // individual scissor control
  std::array<uint8_t, 4> rPR{};  // A, B, C, S
  std::array<uint8_t, 4> rSP{};
  std::array<uint8_t, 4> rFR{};
};
Bytes Encode(const Request& r);
Request DecodeRequest(const Bytes& b);

Bytes Encode(const hw::GripperStatus& s);
hw::GripperStatus DecodeStatus(const Bytes& b);

/// The fault codes of gFLT as the Robotiq 3F manual names them ("none" for 0).
std::string FaultText(uint8_t gFLT);

}  // namespace kittwin::real::robotiq
