#include "real/robotiq_registers.h"

#include <cstdio>

namespace kittwin::real::robotiq {

Registers PackBytes(const Bytes& b) {
  Registers r{};
  for (int k = 0; k < kNumRegisters; ++k) {
    r[k] = static_cast<uint16_t>((b[2 * k] << 8) | b[2 * k + 1]);
  }
  return r;
}

Bytes UnpackRegisters(const Registers& r) {
  Bytes b{};
  for (int k = 0; k < kNumRegisters; ++k) {
    b[2 * k] = static_cast<uint8_t>(r[k] >> 8);
    b[2 * k + 1] = static_cast<uint8_t>(r[k] & 0xFF);
  }
  return b;
}

Bytes Encode(const Request& r) {
  Bytes b{};
  b[0] = static_cast<uint8_t>((r.rACT ? 1 : 0) | ((r.rMOD & 3) << 1) | (r.rGTO ? 1 << 3 : 0) |
                              (r.rATR ? 1 << 4 : 0));
  b[1] = static_cast<uint8_t>((r.rGLV ? 1 : 0) | (r.rICF ? 1 << 2 : 0) | (r.rICS ? 1 << 3 : 0));
  b[2] = 0;
  for (int f = 0; f < 4; ++f) {
    b[3 + 3 * f] = r.rPR[f];
    b[4 + 3 * f] = r.rSP[f];
    b[5 + 3 * f] = r.rFR[f];
  }
  return b;
}

Request DecodeRequest(const Bytes& b) {
  Request r;
  r.rACT = b[0] & 1;
  r.rMOD = (b[0] >> 1) & 3;
  r.rGTO = (b[0] >> 3) & 1;
  r.rATR = (b[0] >> 4) & 1;
  r.rGLV = b[1] & 1;
  r.rICF = (b[1] >> 2) & 1;
  r.rICS = (b[1] >> 3) & 1;
  for (int f = 0; f < 4; ++f) {
    r.rPR[f] = b[3 + 3 * f];
    r.rSP[f] = b[4 + 3 * f];
    r.rFR[f] = b[5 + 3 * f];
  }
  return r;
}

Bytes Encode(const hw::GripperStatus& s) {
  Bytes b{};
  b[0] = static_cast<uint8_t>((s.gACT ? 1 : 0) | ((s.gMOD & 3) << 1) | (s.gGTO ? 1 << 3 : 0) |
                              ((s.gIMC & 3) << 4) | ((s.gSTA & 3) << 6));
  b[1] = static_cast<uint8_t>((s.gDT[0] & 3) | ((s.gDT[1] & 3) << 2) | ((s.gDT[2] & 3) << 4) |
                              ((s.gDT[3] & 3) << 6));
  b[2] = s.gFLT;
  for (int f = 0; f < 4; ++f) {
    b[3 + 3 * f] = s.gPR[f];
    b[4 + 3 * f] = s.gPO[f];
    b[5 + 3 * f] = s.gCU[f];
  }
  return b;
}

hw::GripperStatus DecodeStatus(const Bytes& b) {
  hw::GripperStatus s;
  s.gACT = b[0] & 1;
  s.gMOD = (b[0] >> 1) & 3;
  s.gGTO = (b[0] >> 3) & 1;
  s.gIMC = (b[0] >> 4) & 3;
  s.gSTA = (b[0] >> 6) & 3;
  for (int f = 0; f < 4; ++f) s.gDT[f] = (b[1] >> (2 * f)) & 3;
  s.gFLT = b[2];
  for (int f = 0; f < 4; ++f) {
    s.gPR[f] = b[3 + 3 * f];
    s.gPO[f] = b[4 + 3 * f];
    s.gCU[f] = b[5 + 3 * f];
  }
  return s;
}

std::string FaultText(uint8_t f) {
  switch (f) {
    case 0x00:
      return "none";
    case 0x05:
      return "action delayed: activation must be completed first";
    case 0x06:
      return "action delayed: mode change must be completed first";
    case 0x07:
      return "the activation bit must be set first";
    case 0x09:
      return "communication chip not ready (may be booting)";
    case 0x0A:
      return "mode change fault: interference on the scissor axis (< 20 s)";
    case 0x0B:
      return "automatic release in progress";
    case 0x0D:
      return "activation fault: check that no interference blocks the fingers";
    case 0x0E:
      return "mode change fault: interference on the scissor axis (> 20 s)";
    case 0x0F:
      return "automatic release completed: reset and activate again";
    default:
      break;
  }
  char buf[64];
  std::snprintf(buf, sizeof(buf), "unknown fault code 0x%02X", f);
  return buf;
}

}  // namespace kittwin::real::robotiq
