// The issue-2 test "FK of the arm matches the DH model": walking the URDF's joints gives the
// DH flange pose within 1e-6 m (in fact ~1e-15), for random configurations over the limits.
#include "robot/forward_kinematics.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "common/rng.h"
#include "robot/gripper_kinematics.h"
#include "robot/ur10_kinematics.h"
#include "robot/urdf_loader.h"

namespace kittwin::robot {
namespace {

TEST(ForwardKinematicsTest, UrdfWalkMatchesDhModel) {
  const RobotModel m = LoadUrdf("assets/robots/ur10.urdf");
  const KinematicTree tree(m);
  ASSERT_EQ(tree.num_positions(), 6);
  EXPECT_EQ(tree.position_name(0), "shoulder_pan_joint");
  EXPECT_EQ(tree.position_name(5), "wrist_3_joint");
  const Ur10Kinematics ur;
  Rng rng(7);
  double worst_p = 0, worst_r = 0;
  for (int i = 0; i < 2000; ++i) {
    JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = rng.Uniform(ur.limits().lower[j], ur.limits().upper[j]);
    const Pose X_dh = ur.Forward(q);
    const Pose X_urdf = tree.LinkPose(q, "flange");
    worst_p = std::max(worst_p, (X_dh.translation() - X_urdf.translation()).norm());
    worst_r = std::max(worst_r, AngleBetween(X_dh.linear(), X_urdf.linear()));
    // Every DH frame i is the URDF link i+1's frame moved by the next joint's fixed origin.
    const auto frames = ur.ForwardAll(q);
    const auto links = tree.LinkPoses(q);
    for (int k = 0; k < 5; ++k) {
      const Pose X = links[k + 1] * m.joints[k + 1].X_PJ;
      ASSERT_LT((X.translation() - frames[k].translation()).norm(), 1e-9);
    }
  }
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_r, 1e-6);
}

TEST(ForwardKinematicsTest, WorldPoseOfRootIsApplied) {
  const RobotModel m = LoadUrdf("assets/robots/ur10.urdf");
  const KinematicTree tree(m);
  const Pose X_WR = PoseFromXyzRpy(0.3, -0.2, 0.8, 0.1, 0.2, 0.3);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.4);
  const Pose a = X_WR * tree.LinkPose(q, "flange");
  const Pose b = tree.LinkPose(q, "flange", X_WR);
  EXPECT_TRUE(a.isApprox(b, 1e-12));
  EXPECT_THROW(tree.LinkPoses(Eigen::VectorXd::Zero(5)), std::invalid_argument);
}

TEST(ForwardKinematicsTest, GripperToolPointAndCameraFrames) {
  const RobotModel g = LoadUrdf("assets/robots/robotiq_3f.urdf");
  const KinematicTree tree(g);
  // Actuated: 2 scissor joints + 3 x 3 phalanges.
  EXPECT_EQ(tree.num_positions(), 11);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.num_positions());
  const Pose X_FT = tree.LinkPose(q, "tool_point");
  EXPECT_TRUE(X_FT.isApprox(ToolPointInFlange(), 1e-12)) << X_FT.matrix();
  const Pose X_FC = tree.LinkPose(q, "camera");
  EXPECT_TRUE(X_FC.isApprox(DefaultCameraMount(), 1e-12)) << X_FC.matrix();
  // Palm's approach axis (y) is the flange z.
  const Pose X_FP = tree.LinkPose(q, "palm");
  EXPECT_NEAR((X_FP.linear().col(1) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(ForwardKinematicsTest, FingersCloseTowardsThePalmAxis) {
  const RobotModel g = LoadUrdf("assets/robots/robotiq_3f.urdf");
  const KinematicTree tree(g);
  auto tip_distance_from_axis = [&](double p) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.num_positions());
    for (const auto& [name, v] : GripperJointsAt(p, GripperMode::kBasic).Named())
      q[tree.PositionIndex(name)] = v;
    const Pose X = tree.LinkPose(q, "finger_a_link_3");
    const Eigen::Vector3d tip = X * Eigen::Vector3d(0.031, 0, 0);
    std::printf("p %5.1f  finger A tip in F: %.4f %.4f %.4f\n", p, tip.x(), tip.y(), tip.z());
    return tip.x();  // finger A stands at +x and closes towards -x
  };
  double last = 1.0;
  for (double p : {0.0, 35.0, 70.0, 105.0, 140.0}) {
    const double x = tip_distance_from_axis(p);
    EXPECT_LT(x, last) << p;
    last = x;
  }
  // Open, the tip stands outside the finger base; at 140 it has passed the base inwards.
  EXPECT_GT(tip_distance_from_axis(0), 0.0455);
  EXPECT_LT(tip_distance_from_axis(140), 0.0455);
  tip_distance_from_axis(200);
  tip_distance_from_axis(255);
}

}  // namespace
}  // namespace kittwin::robot
