// RobotiqGripper against the libmodbus gripper peer: unit id and function codes on the wire,
// activation, mode change, motion to a position, contact with an object, a fault and a gripper
// that stops answering.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.h"
#include "real/robotiq_gripper.h"
#include "serve/robotiq_gripper_peer.h"

namespace kittwin::real {
namespace {

using serve::GripperPeerOptions;
using serve::RobotiqGripperPeer;

RobotiqConfig ConfigFor(const RobotiqGripperPeer& peer) {
  RobotiqConfig c;
  c.host = "127.0.0.1";
  c.port = peer.port();
  c.response_timeout_s = 0.3;
  return c;
}

TEST(RobotiqGripperTest, ActivatesWithUnitId2AndTheDataSheetFunctions) {
  RobotiqGripperPeer peer(GripperPeerOptions{});
  RobotiqGripper g(ConfigFor(peer));
  g.Connect();
  EXPECT_FALSE(g.GetStatus().gACT);
  ASSERT_TRUE(g.Activate(2.0)) << g.last_error();
  const hw::GripperStatus s = g.GetStatus();
  EXPECT_TRUE(s.gACT);
  EXPECT_EQ(s.gIMC, 3);
  EXPECT_EQ(s.gFLT, 0);
  const auto units = peer.unit_ids();
  ASSERT_FALSE(units.empty());
  EXPECT_TRUE(std::all_of(units.begin(), units.end(), [](int u) { return u == 2; }));
  const auto f = peer.function_codes();
  EXPECT_TRUE(std::all_of(f.begin(), f.end(), [](int c) { return c == 4 || c == 16; }));
  EXPECT_NE(std::find(f.begin(), f.end(), 16), f.end());
  EXPECT_TRUE(peer.last_request().rACT);
  // Activating an active gripper does not home it again.
  const size_t writes = std::count(f.begin(), f.end(), 16);
  ASSERT_TRUE(g.Activate(2.0));
  const auto f2 = peer.function_codes();
  EXPECT_EQ(static_cast<size_t>(std::count(f2.begin(), f2.end(), 16)), writes);
}

TEST(RobotiqGripperTest, ModeAndMotionToTheRequestedPosition) {
  RobotiqGripperPeer peer(GripperPeerOptions{});
  RobotiqGripper g(ConfigFor(peer));
  g.Connect();
  ASSERT_TRUE(g.Activate(2.0));
  g.SetMode(hw::GripperMode::kPinch);
  EXPECT_EQ(g.last_error(), "");
  EXPECT_EQ(g.GetStatus().gMOD, 1);
  g.Command(180, 255, 100);
  const auto r = peer.last_request();
  EXPECT_TRUE(r.rGTO);
  EXPECT_EQ(r.rMOD, 1);
  EXPECT_EQ(r.rPR[0], 180);
  EXPECT_EQ(r.rSP[0], 255);
  EXPECT_EQ(r.rFR[0], 100);
  const hw::GripperStatus s = g.WaitForMotion(3.0);
  EXPECT_EQ(s.gSTA, 3) << g.last_error();
  EXPECT_EQ(s.gPR[0], 180);
  EXPECT_EQ(s.gPO[0], 180);
  EXPECT_EQ(s.gPO[2], 180);
  EXPECT_FALSE(s.InContact());
  g.Command(0, 255, 100);
  EXPECT_EQ(g.WaitForMotion(3.0).gPO[1], 0);
}

TEST(RobotiqGripperTest, ContactWithAnObjectStopsTheFingers) {
  GripperPeerOptions o;
  o.simple.object_at = 120;
  RobotiqGripperPeer peer(o);
  RobotiqGripper g(ConfigFor(peer));
  g.Connect();
  ASSERT_TRUE(g.Activate(2.0));
  g.Command(255, 128, 150);
  const hw::GripperStatus s = g.WaitForMotion(3.0);
  EXPECT_EQ(s.gSTA, 2);  // all fingers stopped before the request
  EXPECT_TRUE(s.InContact());
  EXPECT_EQ(s.gDT[0], 2);
  EXPECT_EQ(s.gPO[0], 120);
  EXPECT_GT(s.gCU[0], 0);
}

TEST(RobotiqGripperTest, ActivationFaultIsReported) {
  GripperPeerOptions o;
  o.simple.activation_fault = 0x0D;
  RobotiqGripperPeer peer(o);
  RobotiqGripper g(ConfigFor(peer));
  g.Connect();
  EXPECT_FALSE(g.Activate(1.0));
  EXPECT_NE(g.last_error().find("gFLT 0x0D"), std::string::npos) << g.last_error();
  EXPECT_NE(g.last_error().find("activation fault"), std::string::npos) << g.last_error();
}

TEST(RobotiqGripperTest, FaultDuringMotionEndsTheWait) {
  RobotiqGripperPeer peer(GripperPeerOptions{});
  RobotiqGripper g(ConfigFor(peer));
  g.Connect();
  ASSERT_TRUE(g.Activate(2.0));
  peer.SetFault(0x0B);
  g.Command(200, 10, 50);
  const hw::GripperStatus s = g.WaitForMotion(2.0);
  EXPECT_EQ(s.gFLT, 0x0B);
  EXPECT_NE(g.last_error().find("automatic release"), std::string::npos) << g.last_error();
}

TEST(RobotiqGripperTest, AGripperThatStopsAnsweringThrowsNamingTheTimeout) {
  RobotiqGripperPeer peer(GripperPeerOptions{});
  RobotiqGripper g(ConfigFor(peer));
  g.Connect();
  ASSERT_TRUE(g.Activate(2.0));
  peer.StopAnswering();
  try {
    g.GetStatus();
    FAIL() << "a silent gripper answered";
  } catch (const RuntimeFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unit 2"), std::string::npos) << m;
    EXPECT_NE(m.find("function 4"), std::string::npos) << m;
    EXPECT_NE(m.find("no answer within"), std::string::npos) << m;
  }
  EXPECT_THROW(g.Command(10, 10, 10), RuntimeFailure);
}

TEST(RobotiqGripperTest, NoGripperListening) {
  RobotiqConfig c;
  c.port = 1;  // nothing listens on port 1 here
  c.response_timeout_s = 0.2;
  RobotiqGripper g(c);
  try {
    g.Connect();
    FAIL();
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("cannot connect"), std::string::npos) << e.what();
  }
  EXPECT_THROW(g.GetStatus(), RuntimeFailure);
}

}  // namespace
}  // namespace kittwin::real
