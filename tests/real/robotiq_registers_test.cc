// The Robotiq register map: bit positions, byte order (high byte first) and round trips.
#include <gtest/gtest.h>

#include "real/robotiq_registers.h"

namespace kittwin::real::robotiq {
namespace {

TEST(RobotiqRegistersTest, RequestBitsAndBytesAsTheDataSheet) {
  Request r;
  r.rACT = true;
  r.rMOD = 2;  // wide
  r.rGTO = true;
  r.rICF = true;
  r.rPR = {200, 201, 202, 203};
  r.rSP = {10, 11, 12, 13};
  r.rFR = {50, 51, 52, 53};
  const Bytes b = Encode(r);
  EXPECT_EQ(b[0], 0x01 | (2 << 1) | 0x08);
  EXPECT_EQ(b[1], 0x04);
  EXPECT_EQ(b[2], 0);
  EXPECT_EQ(b[3], 200);
  EXPECT_EQ(b[4], 10);
  EXPECT_EQ(b[5], 50);
  EXPECT_EQ(b[12], 203);
  EXPECT_EQ(b[14], 53);
  const Registers regs = PackBytes(b);
  EXPECT_EQ(regs[0], (b[0] << 8) | b[1]);  // high byte first
  EXPECT_EQ(regs[1], (0 << 8) | 200);
  EXPECT_EQ(UnpackRegisters(regs), b);
  const Request back = DecodeRequest(b);
  EXPECT_EQ(back.rMOD, 2);
  EXPECT_TRUE(back.rICF);
  EXPECT_EQ(back.rFR[3], 53);
}

TEST(RobotiqRegistersTest, StatusBitsAndRoundTrip) {
  hw::GripperStatus s;
  s.gACT = true;
  s.gMOD = 1;
  s.gGTO = true;
  s.gIMC = 3;
  s.gSTA = 2;
  s.gDT = {2, 2, 1, 3};
  s.gFLT = 0x0D;
  s.gPR = {255, 255, 255, 0};
  s.gPO = {120, 121, 122, 10};
  s.gCU = {30, 31, 32, 0};
  const Bytes b = Encode(s);
  EXPECT_EQ(b[0], 0x01 | (1 << 1) | 0x08 | (3 << 4) | (2 << 6));
  EXPECT_EQ(b[1], 2 | (2 << 2) | (1 << 4) | (3 << 6));
  EXPECT_EQ(b[2], 0x0D);
  EXPECT_EQ(b[4], 120);
  const hw::GripperStatus d = DecodeStatus(b);
  EXPECT_EQ(d.gIMC, 3);
  EXPECT_EQ(d.gSTA, 2);
  EXPECT_EQ(d.gDT, s.gDT);
  EXPECT_EQ(d.gPO, s.gPO);
  EXPECT_EQ(d.gCU, s.gCU);
  EXPECT_TRUE(d.InContact());
}

TEST(RobotiqRegistersTest, FaultTexts) {
  EXPECT_EQ(FaultText(0), "none");
  EXPECT_NE(FaultText(0x0D).find("activation fault"), std::string::npos);
  EXPECT_NE(FaultText(0x42).find("0x42"), std::string::npos);
}

}  // namespace
}  // namespace kittwin::real::robotiq
