// UrArm against the UR controller peer: handshake, program upload, streamed motion, the checks
// before motion, and the scripted faults (protective stop, dropped connection, late package,
// wrong protocol version). Every fault test asserts the status and that no motion is resent.
#include "real/ur_arm.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>

#include "common/error.h"
#include "real/motion_guard.h"
#include "serve/ur_controller_peer.h"

namespace kittwin::real {
namespace {

using serve::PeerCommand;
using serve::UrControllerPeer;
using serve::UrPeerOptions;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

robot::JointVector Home() {
  robot::JointVector q;
  q << 0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0;
  return q;
}

UrArmConfig ConfigFor(const UrControllerPeer& peer) {
  UrArmConfig c;
  c.host = "127.0.0.1";
  c.rtde_port = peer.rtde_port();
  c.script_port = peer.script_port();
  c.watchdog_s = 0.3;  // generous on a loaded test machine; the late-package test uses 0.1
  c.limits.max_joint_speed_rad_s = 1.0;
  c.limits.max_tcp_speed_m_s = 1.5;
  return c;
}

// Home() with the base turned by base_rad and the last wrist joint by wrist3_rad.
robot::JointVector HomeTurned(double base_rad, double wrist3_rad = 0) {
  robot::JointVector q = Home();
  q[0] += base_rad;
  q[5] += wrist3_rad;
  return q;
}

UrPeerOptions AtHome() {
  UrPeerOptions o;
  o.q0 = Home();
  return o;
}

// A peer with options `o` and a UrArm connected to it, with ConfigFor's config as `adjust` leaves
// it.
struct Connected {
  explicit Connected(const UrPeerOptions& o = AtHome(),
                     const std::function<void(UrArmConfig&)>& adjust = nullptr)
      : peer(o), arm(Adjusted(ConfigFor(peer), adjust)) {
    arm.Connect();
  }
  static UrArmConfig Adjusted(UrArmConfig c, const std::function<void(UrArmConfig&)>& adjust) {
    if (adjust) adjust(c);
    return c;
  }
  UrControllerPeer peer;
  UrArm arm;
};

robot::JointTrajectory Move(const robot::JointVector& q0, const robot::JointVector& q1,
                            double duration_s) {
  robot::JointTrajectory t;
  const int n = 5;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    t.t_s.push_back(s * duration_s);
    t.q.push_back(q0 + s * (q1 - q0));
  }
  return t;
}

int MotionCommands(const std::vector<PeerCommand>& commands) {
  int n = 0;
  for (const auto& c : commands)
    if (c.command == 4 || c.command == 1 || c.command == 2) ++n;
  return n;
}

bool HasStopCommand(const std::vector<PeerCommand>& commands) {
  for (const auto& c : commands)
    if (c.command == 3) return true;
  return false;
}

// Bounded wait for something the peer does on its own thread.
template <typename F>
bool Eventually(F f) {
  for (int i = 0; i < 200; ++i) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return f();
}

bool ReceivedStopProgram(const UrControllerPeer& peer) {
  for (const auto& p : peer.programs())
    if (p.find("def kittwin_stop():") != std::string::npos) return true;
  return false;
}

// A 0.5 rad move of the base on an arm whose peer strikes `fault` after 20 setpoints; the peer
// options and the arm's config can be adjusted before the move.
struct FaultMidMove {
  static UrPeerOptions Options(UrPeerOptions::Fault fault, double slow_packet_delay_s) {
    UrPeerOptions o = AtHome();
    o.fault = fault;
    o.fault_after_setpoints = 20;
    if (slow_packet_delay_s > 0) o.slow_packet_delay_s = slow_packet_delay_s;
    return o;
  }
  static UrArmConfig Config(const UrControllerPeer& peer, double watchdog_s) {
    UrArmConfig c = ConfigFor(peer);
    if (watchdog_s > 0) c.watchdog_s = watchdog_s;
    return c;
  }
  FaultMidMove(UrPeerOptions::Fault fault, double slow_packet_delay_s = 0, double watchdog_s = 0)
      : peer(Options(fault, slow_packet_delay_s)), arm(Config(peer, watchdog_s)) {
    arm.Connect();
    r = arm.Execute(Move(Home(), q1, 1.0));
  }
  UrControllerPeer peer;
  UrArm arm;
  robot::JointVector q1 = HomeTurned(0.5);
  hw::MotionResult r;
};

TEST(UrArmTest, ConnectsUploadsTheControlProgramAndReportsState) {
  Connected cell;
  auto& [peer, arm] = cell;
  ASSERT_EQ(peer.programs().size(), 1u);
  EXPECT_NE(peer.programs()[0].find("def kittwin_control():"), std::string::npos);
  EXPECT_EQ(peer.requested_versions(), std::vector<uint16_t>{2});
  EXPECT_EQ(arm.controller_version().ToString(), "3.15.7.106331");
  const hw::ArmState s = arm.GetState();
  EXPECT_TRUE(s.ready);
  EXPECT_LT((s.q - Home()).norm(), 1e-9);
  const Pose X = Ur10Flange(Home());
  EXPECT_LT((s.X_BF.translation() - X.translation()).norm(), 1e-9);
  EXPECT_LT(AngleBetween(s.X_BF.linear(), X.linear()), 1e-9);
  EXPECT_EQ(MotionCommands(peer.commands()), 0);
}

TEST(UrArmTest, ExecutesATrajectoryAsStreamedServojSetpoints) {
  Connected cell;
  auto& [peer, arm] = cell;
  const robot::JointVector q1 = HomeTurned(0.2, -0.1);
  const auto traj = Move(Home(), q1, 0.4);
  const hw::MotionResult r = arm.Execute(traj);
  ASSERT_EQ(r.status, hw::MotionStatus::kDone) << r.message;
  EXPECT_LT((peer.q() - q1).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_LT((arm.GetState().q - q1).cwiseAbs().maxCoeff(), 0.005);
  // Every setpoint after the first was taken: 0.4 s at 125 Hz = 50 of them.
  EXPECT_EQ(peer.setpoints(), static_cast<int>(SampleTrajectory(traj, 0.008, 1.0).size()) - 1);
  EXPECT_EQ(MotionCommands(peer.commands()), 1);
  // A second motion back works too and is a new command.
  const hw::MotionResult back = arm.Execute(Move(arm.GetState().q, Home(), 0.4));
  ASSERT_EQ(back.status, hw::MotionStatus::kDone) << back.message;
  EXPECT_EQ(MotionCommands(peer.commands()), 2);
}

// A connection that finds kittwin_control still beating from an earlier one (which left it
// running) must wait for its own upload to start before it moves: the controller below takes
// 0.3 s to replace the old program, and the old one's heartbeat goes on meanwhile.
TEST(UrArmTest, ConnectWaitsForItsOwnProgramWhereAnEarlierOneStillBeats) {
  UrPeerOptions o = AtHome();
  o.program_replace_delay_s = 0.3;
  UrControllerPeer peer(o);
  {
    UrArm earlier(ConfigFor(peer));
    earlier.Connect();
  }
  UrArm arm(ConfigFor(peer));
  arm.Connect();
  const robot::JointVector q1 = HomeTurned(0.2);
  const hw::MotionResult r = arm.Execute(Move(Home(), q1, 0.8));
  ASSERT_EQ(r.status, hw::MotionStatus::kDone) << r.message;
  EXPECT_LT((peer.q() - q1).cwiseAbs().maxCoeff(), 0.005);
}

TEST(UrArmTest, TimeScaleStretchesTheStream) {
  Connected cell(AtHome(), [](UrArmConfig& c) { c.time_scale = 2.0; });
  auto& [peer, arm] = cell;
  ASSERT_EQ(arm.Execute(Move(Home(), HomeTurned(0.1), 0.2)).status, hw::MotionStatus::kDone);
  EXPECT_EQ(peer.setpoints(), 50);  // 0.2 s * 2 at 125 Hz
}

TEST(UrArmTest, RefusesMotionOutsideLimitsWorkspaceAndSpeedCapWithoutSending) {
  Connected cell(AtHome(), [](UrArmConfig& c) {
    c.limits.q_max_rad[0] = 0.1;
    c.limits.workspace_max_m.z() = 1.0;
  });
  auto& [peer, arm] = cell;
  robot::JointVector q1 = Home();
  q1[0] = 0.3;  // beyond the narrowed base limit
  hw::MotionResult r = arm.Execute(Move(Home(), q1, 1.0));
  EXPECT_EQ(r.status, hw::MotionStatus::kRejected);
  EXPECT_NE(r.message.find("base joint"), std::string::npos) << r.message;

  robot::JointVector up = Home();
  up[1] = -1.5708;
  up[2] = 0.0;  // arm straight up: flange far above z = 1 m
  r = arm.Execute(Move(Home(), up, 4.0));
  EXPECT_EQ(r.status, hw::MotionStatus::kRejected);
  EXPECT_NE(r.message.find("workspace box"), std::string::npos) << r.message;

  robot::JointVector fast = Home();
  fast[5] += 0.5;
  r = arm.Execute(Move(Home(), fast, 0.2));  // 2.5 rad/s > 1 rad/s cap
  EXPECT_EQ(r.status, hw::MotionStatus::kRejected);
  EXPECT_NE(r.message.find("speed cap"), std::string::npos) << r.message;

  robot::JointVector elsewhere = Home();
  elsewhere[3] += 0.3;
  r = arm.Execute(Move(elsewhere, Home(), 1.0));
  EXPECT_EQ(r.status, hw::MotionStatus::kRejected);
  EXPECT_NE(r.message.find("away from the actual joints"), std::string::npos) << r.message;

  EXPECT_EQ(MotionCommands(peer.commands()), 0);
}

TEST(UrArmTest, RefusesMotionUnlessRunningAndSafetyNormal) {
  Connected cell;
  UrControllerPeer& peer = cell.peer;
  UrArm& arm = cell.arm;  // (a reference, not a binding: the lambdas below capture it)
  const robot::JointVector q1 = HomeTurned(0.1);
  peer.SetSafetyMode(2);  // reduced
  ASSERT_TRUE(Eventually([&] { return arm.LatestRtdeState().safety_mode == 2; }));
  hw::MotionResult r = arm.Execute(Move(Home(), q1, 0.5));
  EXPECT_EQ(r.status, hw::MotionStatus::kRejected);
  EXPECT_NE(r.message.find("safety mode is 2 (reduced)"), std::string::npos) << r.message;
  EXPECT_FALSE(arm.GetState().ready);
  peer.SetSafetyMode(1);
  peer.SetRobotMode(5);  // idle
  ASSERT_TRUE(Eventually([&] { return arm.LatestRtdeState().robot_mode == 5; }));
  r = arm.Execute(Move(Home(), q1, 0.5));
  EXPECT_EQ(r.status, hw::MotionStatus::kRejected);
  EXPECT_NE(r.message.find("robot mode is 5 (idle)"), std::string::npos) << r.message;
  EXPECT_EQ(MotionCommands(peer.commands()), 0);
}

TEST(UrArmTest, ConnectFailsClearlyWhenTheProgramCannotStart) {
  UrPeerOptions o = AtHome();
  o.robot_mode = 3;  // power off
  UrControllerPeer peer(o);
  UrArmConfig c = ConfigFor(peer);
  c.script_start_timeout_s = 0.5;
  UrArm arm(c);
  EXPECT_THAT([&] { arm.Connect(); },
              ThrowsMessage<RuntimeFailure>(HasSubstr("robot mode 3 (power off)")));
  EXPECT_EQ(arm.Execute(Move(Home(), Home(), 0.1)).status, hw::MotionStatus::kRejected);
  EXPECT_EQ(MotionCommands(peer.commands()), 0);
}

TEST(UrArmTest, ConnectSaysWhatItSawWhenTheRunningRobotDoesNotStartTheProgram) {
  UrPeerOptions o = AtHome();
  o.run_programs = false;  // robot mode 7 running, safety mode 1 normal
  UrControllerPeer peer(o);
  UrArmConfig c = ConfigFor(peer);
  c.script_start_timeout_s = 0.5;
  UrArm arm(c);
  EXPECT_THAT([&] { arm.Connect(); },
              ThrowsMessage<RuntimeFailure>(
                  AllOf(HasSubstr("robot mode 7 (running), safety mode 1 (normal)"),
                        HasSubstr("the robot runs and its safety mode is normal"),
                        Not(HasSubstr("release the brakes")))));
}

// An arm that never moves, behind a controller that reports every motion done.
class StuckArm : public serve::ArmModel {
 public:
  explicit StuckArm(const robot::JointVector& q) : q_(q) {}
  void Step(double, const robot::JointVector*, bool) override {}
  robot::JointVector q() const override { return q_; }
  robot::JointVector qd() const override { return robot::JointVector::Zero(); }

 private:
  robot::JointVector q_;
};

TEST(UrArmTest, DoneIsCheckedAgainstTheActualJoints) {
  UrPeerOptions o = AtHome();
  o.model = std::make_shared<StuckArm>(Home());
  o.done_without_arriving = true;
  Connected cell(o);
  UrArm& arm = cell.arm;
  const hw::MotionResult r = arm.Execute(Move(Home(), HomeTurned(0.2, -0.1), 0.5));
  EXPECT_EQ(r.status, hw::MotionStatus::kNotReached) << r.message;
  EXPECT_NE(r.message.find("did not reach the target: joint errors [rad] = -0.2 0 0 0 0 0.1"),
            std::string::npos)
      << r.message;
  // A motion that ends where the arm stands is done.
  EXPECT_EQ(arm.Execute(Move(Home(), Home(), 0.1)).status, hw::MotionStatus::kDone);
}

TEST(UrArmTest, ProtectiveStopMidMoveStopsAndIsNotRetried) {
  FaultMidMove m(UrPeerOptions::Fault::kProtectiveStop);
  EXPECT_EQ(m.r.status, hw::MotionStatus::kProtectiveStop);
  EXPECT_NE(m.r.message.find("protective stop"), std::string::npos) << m.r.message;
  EXPECT_TRUE(m.peer.fault_struck());
  // Stopped short of the goal, never resent; a stop command followed.
  EXPECT_GT((m.peer.q() - m.q1).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_TRUE(Eventually([&] { return HasStopCommand(m.peer.commands()); }));
  EXPECT_EQ(MotionCommands(m.peer.commands()), 1);
  // While the stop lasts, further motion is refused.
  const hw::MotionResult again = m.arm.Execute(Move(m.arm.GetState().q, m.q1, 1.0));
  EXPECT_EQ(again.status, hw::MotionStatus::kRejected);
  EXPECT_EQ(MotionCommands(m.peer.commands()), 1);
}

TEST(UrArmTest, DroppedConnectionMidMoveStopsAndIsNotRetried) {
  FaultMidMove m(UrPeerOptions::Fault::kDropConnection);
  EXPECT_EQ(m.r.status, hw::MotionStatus::kConnectionLost) << m.r.message;
  EXPECT_NE(m.r.message.find("closed"), std::string::npos) << m.r.message;
  // RTDE is gone: the stop goes over the script port.
  EXPECT_TRUE(Eventually([&] { return ReceivedStopProgram(m.peer); }));
  EXPECT_EQ(MotionCommands(m.peer.commands()), 1);
  EXPECT_FALSE(m.arm.connected());
  const hw::MotionResult again = m.arm.Execute(Move(Home(), m.q1, 1.0));
  EXPECT_NE(again.status, hw::MotionStatus::kDone);
  EXPECT_NE(again.message.find("Connect() again"), std::string::npos) << again.message;
  EXPECT_EQ(MotionCommands(m.peer.commands()), 1);
}

TEST(UrArmTest, LateStatePackageCountsAsLostConnection) {
  FaultMidMove m(UrPeerOptions::Fault::kSlowPacket, /*slow_packet_delay_s=*/0.5,
                 /*watchdog_s=*/0.1);  // the 100 ms
  EXPECT_EQ(m.r.status, hw::MotionStatus::kConnectionLost) << m.r.message;
  EXPECT_NE(m.r.message.find("no state package"), std::string::npos) << m.r.message;
  EXPECT_TRUE(Eventually([&] { return HasStopCommand(m.peer.commands()); }));
  EXPECT_TRUE(Eventually([&] { return ReceivedStopProgram(m.peer); }));
  EXPECT_EQ(MotionCommands(m.peer.commands()), 1);
  EXPECT_EQ(m.arm.Execute(Move(m.arm.GetState().q, m.q1, 1.0)).status,
            hw::MotionStatus::kConnectionLost);
  EXPECT_EQ(MotionCommands(m.peer.commands()), 1);
}

TEST(UrArmTest, WrongProtocolVersionFailsBeforeAnyProgramIsSent) {
  UrPeerOptions o;
  o.accept_protocol_v2 = false;
  UrControllerPeer peer(o);
  UrArm arm(ConfigFor(peer));
  EXPECT_THAT([&] { arm.Connect(); },
              ThrowsMessage<RuntimeFailure>(HasSubstr("protocol version 2")));
  EXPECT_EQ(peer.requested_versions(), std::vector<uint16_t>{2});
  EXPECT_TRUE(peer.programs().empty());
  EXPECT_EQ(arm.Execute(Move(Home(), Home(), 0.1)).status, hw::MotionStatus::kRejected);
}

TEST(UrArmTest, StopSendsAStopCommand) {
  Connected cell;
  cell.arm.Stop();
  EXPECT_TRUE(Eventually([&cell] { return HasStopCommand(cell.peer.commands()); }));
  EXPECT_EQ(MotionCommands(cell.peer.commands()), 0);
}

}  // namespace
}  // namespace kittwin::real
