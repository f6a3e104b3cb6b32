// RobotiqGripper against the libmodbus gripper peer: unit id and function codes on the wire,
// activation, mode change, motion to a position, contact with an object, a fault and a gripper
// that stops answering.
#include "real/robotiq_gripper.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.h"
#include "serve/robotiq_gripper_peer.h"

namespace kittwin::real {
namespace {

using serve::GripperPeerOptions;
using serve::RobotiqGripperPeer;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

RobotiqConfig ConfigFor(const RobotiqGripperPeer& peer) {
  RobotiqConfig c;
  c.host = "127.0.0.1";
  c.port = peer.port();
  c.response_timeout_s = 0.3;
  return c;
}

// A gripper peer and a RobotiqGripper connected to it.
struct Connected {
  explicit Connected(const GripperPeerOptions& o = {}) : peer(o), gripper(ConfigFor(peer)) {
    gripper.Connect();
  }
  RobotiqGripperPeer peer;
  RobotiqGripper gripper;
};

TEST(RobotiqGripperTest, ActivatesWithUnitId2AndTheDataSheetFunctions) {
  Connected cell;
  auto& [peer, g] = cell;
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
  Connected cell;
  auto& [peer, g] = cell;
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
  Connected cell(o);
  auto& g = cell.gripper;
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
  Connected cell(o);
  auto& g = cell.gripper;
  EXPECT_FALSE(g.Activate(1.0));
  EXPECT_THAT(g.last_error(), AllOf(HasSubstr("gFLT 0x0D"), HasSubstr("activation fault")));
}

TEST(RobotiqGripperTest, FaultDuringMotionEndsTheWait) {
  Connected cell;
  auto& [peer, g] = cell;
  ASSERT_TRUE(g.Activate(2.0));
  peer.SetFault(0x0B);
  g.Command(200, 10, 50);
  const hw::GripperStatus s = g.WaitForMotion(2.0);
  EXPECT_EQ(s.gFLT, 0x0B);
  EXPECT_THAT(g.last_error(), HasSubstr("automatic release"));
}

TEST(RobotiqGripperTest, AGripperThatStopsAnsweringThrowsNamingTheTimeout) {
  Connected cell;
  auto& [peer, g] = cell;
  ASSERT_TRUE(g.Activate(2.0));
  peer.StopAnswering();
  EXPECT_THAT([&cell] { cell.gripper.GetStatus(); },
              ThrowsMessage<RuntimeFailure>(AllOf(HasSubstr("unit 2"), HasSubstr("function 4"),
                                                  HasSubstr("no answer within"))));
  EXPECT_THROW(g.Command(10, 10, 10), RuntimeFailure);
}

TEST(RobotiqGripperTest, NoGripperListening) {
  RobotiqConfig c;
  c.port = 1;  // nothing listens on port 1 here
  c.response_timeout_s = 0.2;
  RobotiqGripper g(c);
  EXPECT_THAT([&] { g.Connect(); }, ThrowsMessage<RuntimeFailure>(HasSubstr("cannot connect")));
  EXPECT_THROW(g.GetStatus(), RuntimeFailure);
}

}  // namespace
}  // namespace kittwin::real
