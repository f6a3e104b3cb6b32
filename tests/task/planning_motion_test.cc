// PlanningMotion with the real cell's caps in the CellDescription: plans keep the flange under
// the speed cap and inside the workspace box (so the real backend never refuses them), and a goal
// outside the box is no plan at all.
#include "task/planning_motion.h"

#include <gtest/gtest.h>

#include "robot/ur10_kinematics.h"

namespace kittwin::task {
namespace {

CellDescription Cell() {
  CellDescription c;
  c.arm_urdf = KITTWIN_SOURCE_DIR "/assets/robots/ur10.urdf";
  c.gripper_urdf = KITTWIN_SOURCE_DIR "/assets/robots/robotiq_3f.urdf";
  c.table_size_m = Eigen::Vector3d(1.6, 1.2, 0.8);
  c.X_WT.translation() = Eigen::Vector3d(0.4, 0, 0);
  c.X_FT.translation() = Eigen::Vector3d(0, 0, 0.1575);
  return c;
}

robot::JointVector Start() {
  robot::JointVector q;
  q << M_PI, -1.5708, 1.5708, -1.5708, -1.5708, 0;  // flange at x = +0.69 m
  return q;
}

Pose Down(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

TEST(PlanningMotionTest, PlansRespectTheCellsFlangeSpeedCapAndWorkspaceBox) {
  CellDescription cell = Cell();
  cell.max_flange_speed_m_s = 0.3;
  cell.max_joint_speed_rad_s = 0.8;
  cell.flange_box_B = {Eigen::Vector3d(-0.2, -0.8, 0.03), Eigen::Vector3d(1.1, 0.8, 1.0)};
  PlanningMotion motion(cell);
  const robot::Ur10Kinematics kin;
  const MotionPlan plan = motion.PlanTo(Start(), Down(0.6, 0.4, 0.35), 7);
  ASSERT_TRUE(plan.ok()) << plan.message;
  const auto& t = plan.trajectory;
  double v_max = 0;
  for (size_t i = 0; i < t.q.size(); ++i) {
    const Eigen::Vector3d p = kin.Forward(t.q[i]).translation();
    EXPECT_TRUE((p.array() >= cell.flange_box_B->first.array()).all() &&
                (p.array() <= cell.flange_box_B->second.array()).all())
        << "sample " << i << " at " << p.transpose();
    EXPECT_LE(t.qd[i].cwiseAbs().maxCoeff(), 0.8 * (1 + 1e-9));
    if (i == 0) continue;
    const Eigen::Vector3d p0 = kin.Forward(t.q[i - 1]).translation();
    v_max = std::max(v_max, (p - p0).norm() / (t.t_s[i] - t.t_s[i - 1]));
  }
  EXPECT_LE(v_max, 0.3 * 0.98 * (1 + 1e-3));  // 2 % kept for the backend's resampling
}

TEST(PlanningMotionTest, AGoalOutsideTheWorkspaceBoxIsNoPlan) {
  CellDescription cell = Cell();
  cell.flange_box_B = {Eigen::Vector3d(-0.2, -0.8, 0.03), Eigen::Vector3d(1.1, 0.8, 0.8)};
  PlanningMotion motion(cell);
  EXPECT_FALSE(motion.PlanTo(Start(), Down(0.6, 0.4, 0.9), 7).ok());  // flange z over 0.8 m
  EXPECT_TRUE(motion.PlanTo(Start(), Down(0.6, 0.4, 0.3), 7).ok());
}

}  // namespace
}  // namespace kittwin::task
