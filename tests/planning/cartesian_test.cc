#include "planning/cartesian.h"

#include <gtest/gtest.h>

#include "test_cell.h"

namespace kittwin::planning {
namespace {

using robot::JointVector;
using testing::TestCell;

TEST(CartesianTest, StraightDescentStaysOnTheLine) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  const Pose top = cell.ToolDown(0.6, -0.45, 0.35, 0.4);
  const Pose bottom = cell.ToolDown(0.6, -0.45, 0.12, 0.4);
  const auto q0 = cell.kin.InverseNearest(cell.Flange(top), cell.home);
  ASSERT_TRUE(q0.has_value());
  const CartesianResult r = PlanCartesian(scene.get(), cell.kin, *q0, bottom, cell.X_FT);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  EXPECT_EQ(r.fraction, 1.0);
  EXPECT_GE(r.path.size(), 46u);  // 0.23 m in 5 mm steps
  for (const JointVector& q : r.path) {
    const Pose X = ToolPose(*scene, cell.kin, q, cell.X_FT);
    EXPECT_NEAR(X.translation().x(), 0.6, 1e-6);
    EXPECT_NEAR(X.translation().y(), -0.45, 1e-6);
    EXPECT_LT(AngleBetween(X.linear(), top.linear()), 1e-6);
  }
  const Pose end = ToolPose(*scene, cell.kin, r.path.back(), cell.X_FT);
  EXPECT_LT((end.translation() - bottom.translation()).norm(), 1e-9);
  EXPECT_TRUE(scene->IsPathValid(r.path));
}

TEST(CartesianTest, RotationAndTranslationTogether) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  const Pose a = cell.ToolDown(0.55, -0.4, 0.3, 0.0);
  const Pose b = cell.ToolDown(0.7, -0.3, 0.25, 0.8);
  const auto q0 = cell.kin.InverseNearest(cell.Flange(a), cell.home);
  const CartesianResult r = PlanCartesian(scene.get(), cell.kin, *q0, b, cell.X_FT);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  const Pose end = ToolPose(*scene, cell.kin, r.path.back(), cell.X_FT);
  EXPECT_LT((end.translation() - b.translation()).norm(), 1e-9);
  EXPECT_LT(AngleBetween(end.linear(), b.linear()), 1e-9);
  for (size_t i = 1; i < r.path.size(); ++i)
    EXPECT_LE((r.path[i] - r.path[i - 1]).cwiseAbs().maxCoeff(), 0.1);
}

TEST(CartesianTest, DescentIntoAnObstacleIsNoPath) {
  TestCell cell;
  auto scene = cell.MakeScene(true);  // parts at (0.55, -0.5), (0.67, -0.42), (0.79, -0.5)
  const Pose top = cell.ToolDown(0.55, -0.5, 0.35, 0.0);
  const Pose low = cell.ToolDown(0.55, -0.5, 0.05, 0.0);
  const auto q0 = cell.kin.InverseNearest(cell.Flange(top), cell.home);
  const CartesianResult r = PlanCartesian(scene.get(), cell.kin, *q0, low, cell.X_FT);
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_GT(r.fraction, 0.1);
  EXPECT_LT(r.fraction, 1.0);
  EXPECT_FALSE(r.message.empty());
  // Without collision checks the line itself is feasible.
  CartesianParams p;
  p.check_collisions = false;
  EXPECT_EQ(PlanCartesian(scene.get(), cell.kin, *q0, low, cell.X_FT, p).status,
            PlanStatus::kSolved);
}

TEST(CartesianTest, OutOfReachIsIkFailedAndBadStartIsInvalid) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  const auto q0 = cell.kin.InverseNearest(cell.Flange(cell.ToolDown(0.6, 0, 0.3, 0)), cell.home);
  const CartesianResult r =
      PlanCartesian(scene.get(), cell.kin, *q0, cell.ToolDown(1.8, 0, 0.3, 0), cell.X_FT);
  EXPECT_EQ(r.status, PlanStatus::kIkFailed);
  EXPECT_GT(r.fraction, 0.0);
  JointVector bad = *q0;
  bad[1] = 0.4;
  EXPECT_EQ(PlanCartesian(scene.get(), cell.kin, bad, cell.ToolDown(0.6, 0, 0.2, 0), cell.X_FT)
                .status,
            PlanStatus::kInvalidStart);
}

TEST(CartesianTest, ParamsFromParamSet) {
  ParamSet ps("t: planning");
  ps.Set("cartesian_step", "0.002");
  ps.Set("cartesian_check", "false");
  const CartesianParams p = CartesianParams::FromParams(ps);
  EXPECT_EQ(p.step_m, 0.002);
  EXPECT_FALSE(p.check_collisions);
  ps.RejectUnknown();
}

}  // namespace
}  // namespace kittwin::planning
