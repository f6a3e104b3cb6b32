// The real backends' wire protocols against the twin: UrArm streams a trajectory over RTDE to the
// controller peer whose joints are the simulated UR10's (SimArmModel over src/sim's SimArm), and
// RobotiqGripper drives the simulated gripper through the libmodbus peer (SimGripperModel). This
// is the building block of the rehearsal (the whole task over the wire); see docs/hardware.md.
#include <gtest/gtest.h>

#include "common/rng.h"
#include "real/robotiq_gripper.h"
#include "real/ur_arm.h"
#include "sim/sim_cell.h"
#include "scene/layout.h"
#include "scene/scene.h"
#include "serve/sim_backed_models.h"

namespace kittwin::real {
namespace {

struct Twin {
  scene::Scene scene = scene::LoadScene("scenes/real_cell.example.yaml");
  Rng rng{1};
  scene::Layout layout = scene::SampleLayout(scene, rng);
  sim::SimCell cell{scene, layout};
};

TEST(TwinBehindPeersTest, UrArmStreamsATrajectoryToTheSimulatedArm) {
  Twin twin;
  auto model = std::make_shared<serve::SimArmModel>(twin.cell.arm(), twin.cell.clock());
  serve::UrPeerOptions o;
  o.model = model;
  o.settle_timeout_s = 60;  // the twin executes the stream after its last setpoint
  serve::UrControllerPeer peer(o);
  UrArmConfig c;
  c.rtde_port = peer.rtde_port();
  c.script_port = peer.script_port();
  c.watchdog_s = 0.5;
  c.settle_timeout_s = 60;
  c.limits.workspace_min_m = Eigen::Vector3d(-1.5, -1.5, -0.2);
  UrArm arm(c);
  arm.Connect();
  const robot::JointVector q0 = arm.GetState().q;
  EXPECT_LT((q0 - sim::DefaultHomeConfiguration()).cwiseAbs().maxCoeff(), 1e-3);
  // The flange pose the backend reports (controller kinematics) is the twin's.
  EXPECT_LT(
      (arm.GetState().X_BF.translation() - twin.cell.arm().GetState().X_BF.translation()).norm(),
      1e-6);
  robot::JointVector q1 = q0;
  q1[0] += 0.3;
  q1[4] += 0.2;
  robot::JointTrajectory t;
  t.t_s = {0.0, 0.5, 1.0};
  t.q = {q0, 0.5 * (q0 + q1), q1};
  t.qd = {robot::JointVector::Zero(), (q1 - q0) / 1.0 * 1.5, robot::JointVector::Zero()};
  const hw::MotionResult r = arm.Execute(t);
  ASSERT_EQ(r.status, hw::MotionStatus::kDone) << r.message;
  ASSERT_EQ(model->results().size(), 1u);
  EXPECT_EQ(model->results()[0].status, hw::MotionStatus::kDone) << model->results()[0].message;
  EXPECT_LT((twin.cell.arm().JointPositions() - q1).cwiseAbs().maxCoeff(), 5e-3);
  EXPECT_LT((arm.GetState().q - q1).cwiseAbs().maxCoeff(), 5e-3);
}

TEST(TwinBehindPeersTest, RobotiqGripperClosesTheSimulatedFingers) {
  Twin twin;
  serve::GripperPeerOptions o;
  o.model = std::make_shared<serve::SimGripperModel>(twin.cell.gripper(), twin.cell.clock());
  o.max_elapsed_per_request_s = 0.02;
  serve::RobotiqGripperPeer peer(o);
  RobotiqConfig c;
  c.port = peer.port();
  c.response_timeout_s = 2.0;
  RobotiqGripper g(c);
  g.Connect();
  ASSERT_TRUE(g.Activate(5.0)) << g.last_error();
  g.Command(200, 255, 100);
  const hw::GripperStatus s = g.WaitForMotion(20.0);
  EXPECT_NE(s.gSTA, 0) << g.last_error();
  EXPECT_GT(twin.cell.gripper().FingerPosition(0), 150.0);
  EXPECT_GT(s.gPO[0], 150);
}

}  // namespace
}  // namespace kittwin::real
