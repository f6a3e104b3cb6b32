// The simulated UR10 follows joint trajectories with effort-limited joint motors: the tool point
// tracks a straight 40 cm line at 0.5 m/s within 1 mm of the reference and settles within
// 0.2 mm; bad trajectories are rejected. Tracking errors are printed.
#include "sim/sim_arm.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "../physics/physics_test_util.h"
#include "sim_test_util.h"

namespace kittwin::sim {
namespace {

using testing::DownTool;

TEST(SimArm, TracksAFreeSpaceLineWithin1mmAndSettlesWithin02mm) {
  const scene::Scene s = physics::testing::TestScene();
  physics::WorldOptions o = physics::WorldOptions::FromParams(s.physics);
  o.only_parts = {0};
  SimCell cell(s, physics::testing::ParkedLayout(s, physics::testing::BoxPose(s)),
               testing::ArmModel(), testing::GripperModel(), o);
  const robot::Ur10Kinematics kin;
  const Pose X_FT = robot::ToolPointInFlange();
  const Pose X_WR = cell.world().LinkPose(0);
  const Pose X0 = DownTool(Eigen::Vector3d(0.6, -0.2, 0.35), 0.3);
  const Pose X1 = DownTool(Eigen::Vector3d(0.6, 0.2, 0.35), 0.3);
  robot::JointVector q_start;
  {
    std::optional<robot::JointVector> best;
    for (const auto& sol : kin.InverseAllTool(X_WR.inverse() * X0, X_FT)) {
      bool above = true;
      for (const Pose& X : kin.ForwardAll(sol)) above = above && X.translation().z() > 0.1;
      if (above && (!best || (sol - DefaultHomeConfiguration()).norm() <
                                 (*best - DefaultHomeConfiguration()).norm()))
        best = sol;
    }
    ASSERT_TRUE(best);
    q_start = *best;
  }
  cell.arm().ResetTo(q_start);
  cell.clock().Sleep(0.5);
  auto tr = testing::LineTrajectory(kin, X_WR, X_FT, q_start, X0, X1, 0.5, 2.0);
  ASSERT_TRUE(tr);
  // Follow it step by step, comparing the tool point with the reference's FK.
  const int tool = cell.world().FindLink("tool_point");
  double worst = 0.0;
  const double t0 = cell.clock().Now();
  cell.clock().AddController([&](double t) {
    if (t <= t0 || t > t0 + tr->duration_s()) return;
    const robot::JointVector q_ref = SampleTrajectory(*tr, t - t0, nullptr);
    const Pose X_ref = X_WR * kin.ForwardTool(q_ref, X_FT);
    worst = std::max(worst, (cell.world().LinkPose(tool).translation() - X_ref.translation()).norm());
  });
  const hw::MotionResult r = cell.arm().Execute(*tr);
  ASSERT_TRUE(r.ok()) << r.message;
  const double final_err = (cell.world().LinkPose(tool).translation() - X1.translation()).norm();
  const hw::ArmState st = cell.arm().GetState();
  const double reported = (X_WR * st.X_BF * X_FT).translation().z() - X1.translation().z();
  std::printf("arm tracking: worst %.4f mm during a 0.5 m/s line, %.4f mm after settling "
              "(reported z error %.4f mm)\n",
              worst * 1e3, final_err * 1e3, reported * 1e3);
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(final_err, 2e-4);
}

TEST(SimArm, RejectsTrajectoriesThatDoNotStartHere) {
  const scene::Scene s = physics::testing::TestScene();
  physics::WorldOptions o;
  o.only_parts = {0};
  SimCell cell(s, physics::testing::ParkedLayout(s, physics::testing::BoxPose(s)),
               testing::ArmModel(), testing::GripperModel(), o);
  robot::JointTrajectory tr;
  tr.t_s = {0.0, 1.0};
  tr.q = {DefaultHomeConfiguration() + robot::JointVector::Constant(0.3),
          DefaultHomeConfiguration()};
  EXPECT_EQ(cell.arm().Execute(tr).status, hw::MotionStatus::kRejected);
  tr.q[0] = DefaultHomeConfiguration();
  tr.qd = {robot::JointVector::Zero(), robot::JointVector::Constant(10.0)};
  EXPECT_EQ(cell.arm().Execute(tr).status, hw::MotionStatus::kRejected);
}

}  // namespace
}  // namespace kittwin::sim
