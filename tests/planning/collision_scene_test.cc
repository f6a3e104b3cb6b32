#include "planning/collision_scene.h"

#include <gtest/gtest.h>

#include "geometry/polygon_ops.h"

#include "common/error.h"
#include "test_cell.h"

namespace kittwin::planning {
namespace {

using testing::TestCell;

std::string Describe(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::string s;
  for (const auto& [a, b] : pairs) s += a + "-" + b + " ";
  return s;
}

TEST(CollisionSceneTest, HomeIsFreeAndLooksDown) {
  TestCell cell;
  auto scene = cell.MakeScene();
  EXPECT_TRUE(scene->IsValid(cell.home)) << Describe(scene->Collisions(cell.home));
  const Pose X_WT = cell.kin.Forward(cell.home) * cell.X_FT;
  EXPECT_LT(X_WT.linear().col(2).z(), -0.99);  // tool axis down
  EXPECT_GT(X_WT.translation().z(), 0.2);
}

TEST(CollisionSceneTest, StretchedArmIntoTheTableCollides) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  robot::JointVector q;
  q << 0.0, 0.3, 0.0, 0.0, 0.0, 0.0;  // shoulder lifted down: the arm points into the table
  EXPECT_FALSE(scene->IsValid(q));
  const auto pairs = scene->Collisions(q);
  bool table = false;
  for (const auto& [a, b] : pairs) table |= a == "table" || b == "table";
  EXPECT_TRUE(table) << Describe(pairs);
}

TEST(CollisionSceneTest, GripperBoxesAgainstTheTableBox) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  // Open fingertips reach ~0.067 m beyond the tool point (F z 0.224 vs 0.1575), padded 5 mm.
  const auto high = cell.kin.InverseNearest(cell.Flange(cell.ToolDown(0.6, -0.4, 0.10, 0)), cell.home);
  const auto low = cell.kin.InverseNearest(cell.Flange(cell.ToolDown(0.6, -0.4, 0.06, 0)), cell.home);
  ASSERT_TRUE(high && low);
  EXPECT_TRUE(scene->IsValid(*high)) << Describe(scene->Collisions(*high));
  EXPECT_FALSE(scene->IsValid(*low));
  const auto pairs = scene->Collisions(*low);
  ASSERT_EQ(pairs.size(), 1u) << Describe(pairs);
  EXPECT_EQ(pairs[0], std::make_pair(std::string("gripper"), std::string("table")));
}

TEST(CollisionSceneTest, FoldedElbowSelfCollides) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  robot::JointVector q = cell.home;
  q[2] = 3.1;  // forearm folded back onto the upper arm
  EXPECT_FALSE(scene->IsValid(q));
  EXPECT_FALSE(scene->Collisions(q).empty());
}

TEST(CollisionSceneTest, OutOfLimitsIsInvalid) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  robot::JointVector q = cell.home;
  q[2] = 3.3;
  EXPECT_FALSE(scene->WithinLimits(q));
  EXPECT_FALSE(scene->IsValid(q));
}

TEST(CollisionSceneTest, ObstacleWithMarginBlocksTheTool) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  // Put the tool 0.30 m over the table at (0.6, -0.4), then raise an obstacle under it.
  const auto q = cell.kin.InverseNearest(cell.Flange(cell.ToolDown(0.6, -0.4, 0.30, 0)), cell.home);
  ASSERT_TRUE(q.has_value());
  ASSERT_TRUE(scene->IsValid(*q)) << Describe(scene->Collisions(*q)) << q->transpose();
  // The open fingertips reach ~0.067 m beyond the tool point: 0.233 m over the table.
  ExtrudedObstacle o;
  o.name = "tower";
  o.outline.outer = {{-0.05, -0.05}, {0.05, -0.05}, {0.05, 0.05}, {-0.05, 0.05}};
  o.z_min_m = 0.0;
  o.z_max_m = 0.20;
  o.margin_m = 0.0;
  o.X_WO = TestCell::PoseAt(0.6, -0.4, 0.0);
  scene->AddObstacle(o);
  EXPECT_TRUE(scene->IsValid(*q)) << Describe(scene->Collisions(*q));
  ASSERT_TRUE(scene->Remove("tower"));
  o.margin_m = 0.05;  // the margin inflates it up to 0.25 m
  scene->AddObstacle(o);
  EXPECT_FALSE(scene->IsValid(*q));
  EXPECT_FALSE(scene->Remove("nothing"));
  EXPECT_THROW(scene->AddObstacle(o), InputError);  // duplicate name
}

TEST(CollisionSceneTest, HeldObjectCollidesWithObstaclesButNotTheGripper) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  const auto q = cell.kin.InverseNearest(cell.Flange(cell.ToolDown(0.6, -0.4, 0.15, 0)), cell.home);
  ASSERT_TRUE(q.has_value());
  ASSERT_TRUE(scene->IsValid(*q)) << Describe(scene->Collisions(*q)) << q->transpose();
  // A held part 0.12 m tall hanging from the tool point down: its bottom 0.03 m over the table.
  ExtrudedObstacle held;
  held.outline.outer = {{-0.03, -0.02}, {0.03, -0.02}, {0.03, 0.02}, {-0.03, 0.02}};
  held.z_min_m = -0.01;
  held.z_max_m = 0.11;  // in the flange frame along F z: it overlaps the fingers
  held.X_WO = cell.X_FT;  // X_FO: at the tool point
  held.margin_m = 0.005;
  scene->SetHeldObject(held);
  EXPECT_TRUE(scene->IsValid(*q)) << Describe(scene->Collisions(*q));
  ExtrudedObstacle low = held;
  low.z_max_m = 0.2;  // reaches 0.05 m below the table top
  scene->SetHeldObject(low);
  EXPECT_FALSE(scene->IsValid(*q));
  scene->SetAllowed("held", "table", true);
  EXPECT_TRUE(scene->IsValid(*q));
  scene->ClearHeldObject();
  EXPECT_TRUE(scene->IsValid(*q));
}

TEST(CollisionSceneTest, DenseSegmentCheckFindsThinObstacles) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  robot::JointVector a = cell.home, b = cell.home;
  a[0] = -0.6;
  b[0] = 0.6;
  ASSERT_TRUE(scene->IsSegmentValid(a, b));
  // A thin wall the tool sweeps through at q0 = 0.
  const Pose X_WT = cell.kin.Forward(cell.home) * cell.X_FT;
  ExtrudedObstacle wall;
  wall.name = "wall";
  wall.outline.outer = {{-0.3, -0.003}, {0.3, -0.003}, {0.3, 0.003}, {-0.3, 0.003}};
  wall.z_min_m = 0.0;
  wall.z_max_m = 1.5;
  wall.margin_m = 0.0;
  wall.X_WO = PoseFromXyzRpy(X_WT.translation().x(), X_WT.translation().y(), 0, 0, 0,
                             std::atan2(X_WT.translation().y(), X_WT.translation().x()));
  scene->AddObstacle(wall);
  EXPECT_TRUE(scene->IsValid(a)) << Describe(scene->Collisions(a));
  EXPECT_TRUE(scene->IsValid(b));
  EXPECT_FALSE(scene->IsSegmentValid(a, b));
  int bad = -1;
  EXPECT_FALSE(scene->IsPathValid({a, a, b}, CollisionScene::kDenseStepRad, &bad));
  EXPECT_EQ(bad, 1);
}

TEST(CollisionSceneTest, BadShapesAreInputErrors) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  ExtrudedObstacle o;
  o.name = "flat";
  o.outline.outer = {{0, 0}, {1, 0}, {0, 1}};
  o.z_min_m = 0.1;
  o.z_max_m = 0.1;
  EXPECT_THROW(scene->AddObstacle(o), InputError);
  o.outline.outer.pop_back();
  o.z_max_m = 0.2;
  EXPECT_THROW(scene->AddObstacle(o), InputError);
  EXPECT_THROW(scene->AddBox({"b", Eigen::Vector3d(0, 1, 1), Pose::Identity()}), InputError);
  EXPECT_THROW(scene->SetGripperJoints({{"no_such_joint", 0.0}}), InputError);
}

// A perceived outline that crosses itself (a figure eight whose small lobe runs the other way
// round) has no convex decomposition: the obstacle stands as its convex hull, which covers it,
// instead of failing the plan.
TEST(CollisionSceneTest, AnOutlineWithoutConvexPiecesBecomesItsConvexHull) {
  TestCell cell;
  auto scene = cell.MakeScene(false);
  ExtrudedObstacle o;
  o.name = "figure eight";
  o.outline.outer = {{-0.06, -0.05}, {0.04, 0.02}, {0.05, 0.0}, {0.04, -0.02}, {-0.06, 0.05}};
  ASSERT_THROW(geometry::ConvexPieces(o.outline), InputError);  // what the fallback is for
  o.z_min_m = 0.0;
  o.z_max_m = 0.25;
  o.X_WO = TestCell::PoseAt(0.6, -0.4, 0.0);
  ASSERT_NO_THROW(scene->AddObstacle(o));
  // The tool over either lobe is blocked, far from it free.
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(-0.045, 0.0), Eigen::Vector2d(0.035, 0.0)}) {
    const auto q = cell.kin.InverseNearest(
        cell.Flange(cell.ToolDown(0.6 + d.x(), -0.4 + d.y(), 0.30, 0)), cell.home);
    ASSERT_TRUE(q.has_value());
    EXPECT_FALSE(scene->IsValid(*q)) << d.transpose();
  }
  const auto far = cell.kin.InverseNearest(cell.Flange(cell.ToolDown(0.6, 0.2, 0.30, 0)), cell.home);
  ASSERT_TRUE(far.has_value());
  EXPECT_TRUE(scene->IsValid(*far)) << Describe(scene->Collisions(*far));
}

TEST(CollisionSceneTest, CountsChecks) {
  TestCell cell;
  auto scene = cell.MakeScene();
  const int64_t n = scene->num_checks();
  scene->IsValid(cell.home);
  scene->IsValid(cell.home);
  EXPECT_EQ(scene->num_checks(), n + 2);
}

}  // namespace
}  // namespace kittwin::planning
