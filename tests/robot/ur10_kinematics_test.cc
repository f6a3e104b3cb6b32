// IK round trip over 10,000 random reachable poses: every returned solution reproduces the pose
// within 1e-6 m and 1e-6 rad and the sampled configuration is among them (mod 2 pi); singular
// and unreachable poses give no solution.
#include "robot/ur10_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.h"

namespace kittwin::robot {
namespace {

double AngleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

TEST(Ur10KinematicsTest, ZeroConfigurationIsTheStretchedArm) {
  const Ur10Kinematics ur;
  const Pose X = ur.Forward(JointVector::Zero());
  // At q = 0 the arm points along -x: x = a2 + a3, y = -(d4 + d6), z = d1 - d5.
  EXPECT_NEAR(X.translation().x(), -0.612 - 0.5723, 1e-12);
  EXPECT_NEAR(X.translation().y(), -0.163941 - 0.0922, 1e-12);
  EXPECT_NEAR(X.translation().z(), 0.1273 - 0.1157, 1e-12);
}

TEST(Ur10KinematicsTest, RoundTripTenThousandRandomPoses) {
  const Ur10Kinematics ur;
  Rng rng(2026);
  int found_sampled = 0, total = 0, singular_skipped = 0;
  double worst_p = 0, worst_r = 0;
  size_t min_solutions = 8;
  for (int i = 0; i < 10000; ++i) {
    JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = rng.Uniform(ur.limits().lower[j], ur.limits().upper[j]);
    if (std::abs(std::sin(q[4])) < 1e-3) {
      ++singular_skipped;  // within 0.06 deg of the wrist singularity: tested below
      continue;
    }
    ++total;
    const Pose X = ur.Forward(q);
    const auto sols = ur.InverseAll(X);
    min_solutions = std::min(min_solutions, sols.size());
    bool has_q = false;
    for (const JointVector& s : sols) {
      EXPECT_TRUE(ur.WithinLimits(s));
      const Pose Y = ur.Forward(s);
      worst_p = std::max(worst_p, (Y.translation() - X.translation()).norm());
      worst_r = std::max(worst_r, AngleBetween(Y.linear(), X.linear()));
      double d = 0;
      for (int j = 0; j < 6; ++j) d = std::max(d, AngleDiff(s[j], q[j]));
      if (d < 1e-6) has_q = true;
    }
    if (has_q) ++found_sampled;
    else ADD_FAILURE() << "sampled q not among " << sols.size() << " solutions: "
                       << q.transpose();
    // The nearest solution to q is q itself (every 4th pose: keeps the ASan run short).
    if (i % 4 != 0) continue;
    const auto n = ur.InverseNearest(X, q);
    ASSERT_TRUE(n.has_value());
    EXPECT_LT((*n - q).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_EQ(found_sampled, total);
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_r, 1e-6);
  EXPECT_GE(min_solutions, 1u);
  EXPECT_LT(singular_skipped, 20);
  RecordProperty("worst_position_error_m", std::to_string(worst_p));
  RecordProperty("worst_rotation_error_rad", std::to_string(worst_r));
}

TEST(Ur10KinematicsTest, TypicalPoseHasEightSolutions) {
  const Ur10Kinematics ur;
  JointVector q;
  q << 0.3, -1.2, 1.4, -1.8, -1.5, 0.4;
  const auto sols = ur.InverseAll(ur.Forward(q));
  EXPECT_EQ(sols.size(), 8u);
}

TEST(Ur10KinematicsTest, WristSingularBranchesGiveNoSolution) {
  // With q5 = 0, q4 and q6 are only determined as a sum: those branches give nothing (not an
  // arbitrary split); the other shoulder branch of the same pose is regular and is returned.
  const Ur10Kinematics ur;
  JointVector q;
  q << 0.3, -1.2, 1.4, -1.8, 0.0, 0.4;
  const Pose X = ur.Forward(q);
  const auto sols = ur.InverseAll(X);
  EXPECT_EQ(sols.size(), 4u);
  for (const auto& s : sols) {
    EXPECT_GT(std::abs(std::sin(s[4])), 1e-3);
    EXPECT_GT(std::abs(std::remainder(s[0] - q[0], 2 * M_PI)), 1e-3);
    EXPECT_LT((ur.Forward(s).translation() - X.translation()).norm(), 1e-9);
  }
}

TEST(Ur10KinematicsTest, UnreachablePosesHaveNoSolution) {
  const Ur10Kinematics ur;
  EXPECT_TRUE(ur.InverseAll(PoseFromXyzRpy(2.0, 0, 0.5, M_PI, 0, 0)).empty());
  // Wrist centre on the base axis (shoulder singular).
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.5 + 0.0922);
  EXPECT_TRUE(ur.InverseAll(X).empty());
  // Within d4 of the base axis cannot be reached either.
  X = PoseFromXyzRpy(0.05, 0.0, 0.6, M_PI, 0, 0);
  EXPECT_TRUE(ur.InverseAll(X).empty());
  Pose bad = Pose::Identity();
  bad.translation().x() = std::nan("");
  EXPECT_TRUE(ur.InverseAll(bad).empty());
}

TEST(Ur10KinematicsTest, NarrowLimitsDropSolutions) {
  Ur10Limits lim;
  lim.lower[2] = 0.0;  // elbow only positive: elbow-down branches go
  const Ur10Kinematics ur(lim);
  const Ur10Kinematics full;
  JointVector q;
  q << 0.3, -1.2, 1.4, -1.8, -1.5, 0.4;
  const auto s = ur.InverseAll(ur.Forward(q));
  EXPECT_LT(s.size(), full.InverseAll(full.Forward(q)).size());
  for (const auto& x : s) EXPECT_GE(x[2], 0.0);
}

TEST(Ur10KinematicsTest, NearestPicksTheTwoPiRepresentative) {
  const Ur10Kinematics ur;
  JointVector q;
  q << 0.3 - 2 * M_PI, -1.2, 1.4, -1.8, -1.5, 0.4 - 2 * M_PI;
  const auto n = ur.InverseNearest(ur.Forward(q), q);
  ASSERT_TRUE(n.has_value());
  EXPECT_LT((*n - q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Ur10KinematicsTest, ToolAndCameraHelpers) {
  const Ur10Kinematics ur;
  JointVector q;
  q << -0.5, -1.0, 1.2, -1.7, -1.57, 0.2;
  const Pose X_FC = DefaultCameraMount();
  const Pose X_BC = ur.ForwardTool(q, X_FC);
  EXPECT_TRUE(X_BC.isApprox(ur.Forward(q) * X_FC, 1e-12));
  const auto n = ur.InverseNearestTool(X_BC, X_FC, q);
  ASSERT_TRUE(n.has_value());
  EXPECT_LT((*n - q).norm(), 1e-8);
  EXPECT_FALSE(ur.InverseAllTool(X_BC, X_FC).empty());
}

}  // namespace
}  // namespace kittwin::robot
