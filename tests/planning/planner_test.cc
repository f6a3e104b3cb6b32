// Planner: statuses for invalid start/goal and IK failure, paths collision-free when checked
// densely (every 1 degree), bit-for-bit determinism per seed, and the success rate over the
// benchmark's typical queries (tool above the parts area <-> above the box area, 0.2-0.6 m over
// the table, looking down) >= 99.5%, every failure logged with its query.
#include "planning/planner.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "common/error.h"
#include "test_cell.h"

namespace kittwin::planning {
namespace {

using robot::JointVector;
using testing::TestCell;

// Goal behind a wall so the straight line is blocked and OMPL must plan.
void AddWall(CollisionScene* scene, double height_m = 0.75) {
  ExtrudedObstacle wall;
  wall.name = "wall";
  wall.outline.outer = {{0.3, -0.01}, {1.1, -0.01}, {1.1, 0.01}, {0.3, 0.01}};
  wall.z_min_m = 0.0;
  wall.z_max_m = height_m;
  wall.margin_m = 0.01;
  scene->AddObstacle(wall);
}

// The test cell and its scene, and two queries' ends: a, b are the tool down 0.3 m over the
// table at (0.65, -0.3) and (0.65, 0.3), either side of AddWall's wall.
class PlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto qa =
        cell.kin.InverseNearest(cell.Flange(cell.ToolDown(0.65, -0.3, 0.3, 0)), cell.home);
    const auto qb =
        cell.kin.InverseNearest(cell.Flange(cell.ToolDown(0.65, 0.3, 0.3, 0)), cell.home);
    ASSERT_TRUE(qa && qb);
    a = *qa;
    b = *qb;
  }
  // A plan from a to b by a planner with parameters p.
  PlanResult PlanAB(const PlannerParams& p, uint64_t seed) {
    Planner planner(scene.get(), p);
    return planner.Plan(a, b, seed);
  }
  static PlannerParams Named(const char* planner) {
    PlannerParams p;
    p.planner = planner;
    return p;
  }

  TestCell cell;
  std::unique_ptr<CollisionScene> scene = cell.MakeScene();
  JointVector a, b;
};

TEST_F(PlannerTest, StatusValues) {
  Planner planner(scene.get());
  JointVector bad = cell.home;
  bad[1] = 0.4;  // arm in the table
  EXPECT_EQ(planner.Plan(bad, cell.home, 1).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(planner.Plan(cell.home, bad, 1).status, PlanStatus::kInvalidGoal);
  JointVector out = cell.home;
  out[2] = 3.5;  // beyond the elbow limit
  EXPECT_EQ(planner.Plan(cell.home, out, 1).status, PlanStatus::kInvalidGoal);
  EXPECT_EQ(planner.PlanToPose(cell.home, cell.Flange(cell.ToolDown(2.5, 0, 0.3, 0)), cell.kin, 1)
                .status,
            PlanStatus::kIkFailed);
  // A pose only reachable inside the table: every IK solution collides.
  EXPECT_EQ(planner.PlanToPose(cell.home, cell.Flange(cell.ToolDown(0.6, -0.4, 0.02, 0)), cell.kin,
                               1)
                .status,
            PlanStatus::kInvalidGoal);
  EXPECT_STREQ(ToString(PlanStatus::kNoPath), "no_path");
}

TEST_F(PlannerTest, UnknownPlannerIsAnInputError) {
  PlannerParams p;
  p.planner = "Teleport";
  EXPECT_THROW(Planner(scene.get(), p), InputError);
  ParamSet ps("test: planning");
  ps.Set("planner", "Teleport");
  EXPECT_THROW(PlannerParams::FromParams(ps), InputError);
  ParamSet ok("test: planning");
  ok.Set("planner", "RRT");
  ok.Set("max_checks", "5000");
  ok.Set("retries", "2");
  const PlannerParams q = PlannerParams::FromParams(ok);
  EXPECT_EQ(q.planner, "RRT");
  EXPECT_EQ(q.max_checks, 5000);
  EXPECT_EQ(q.retries, 2);
  ok.RejectUnknown();
}

TEST_F(PlannerTest, PathAroundAWallIsDenselyFree) {
  AddWall(scene.get());
  ASSERT_FALSE(scene->IsSegmentValid(a, b));
  // (RRT, a single tree, is slow on this one: it gets a lower wall below.)
  for (const char* name : {"RRTConnect", "KPIECE1", "BKPIECE1", "LBKPIECE1", "SBL", "EST"}) {
    const PlanResult r = PlanAB(Named(name), 42);
    ASSERT_EQ(r.status, PlanStatus::kSolved) << name << ": " << r.message;
    EXPECT_EQ(r.path.front(), a);
    EXPECT_LT((r.path.back() - b).norm(), 1e-9);
    EXPECT_TRUE(scene->IsPathValid(r.path, CollisionScene::kDenseStepRad)) << name;
    EXPECT_GT(r.checks, 0);
    EXPECT_GE(r.attempts, 1);
    EXPECT_NEAR(r.length_rad, PathLength(r.path), 1e-12);
  }
}

TEST_F(PlannerTest, RrtAndPrmOverALowerWall) {
  AddWall(scene.get(), 0.4);
  ASSERT_FALSE(scene->IsSegmentValid(a, b));
  for (const char* name : {"RRT", "PRM"}) {
    const PlanResult r = PlanAB(Named(name), 5);
    ASSERT_EQ(r.status, PlanStatus::kSolved) << name << ": " << r.message;
    EXPECT_TRUE(scene->IsPathValid(r.path, CollisionScene::kDenseStepRad)) << name;
  }
}

TEST_F(PlannerTest, SameSeedSamePathBitForBit) {
  AddWall(scene.get());
  Planner planner(scene.get());
  const PlanResult r1 = planner.Plan(a, b, 7);
  const PlanResult other = planner.Plan(a, b, 8);  // an unrelated query in between
  const PlanResult r2 = planner.Plan(a, b, 7);
  // A fresh scene and planner give the same too.
  auto scene2 = cell.MakeScene();
  AddWall(scene2.get());
  Planner planner2(scene2.get());
  const PlanResult r3 = planner2.Plan(a, b, 7);
  ASSERT_EQ(r1.status, PlanStatus::kSolved);
  ASSERT_EQ(other.status, PlanStatus::kSolved);
  for (const PlanResult* r : {&r2, &r3}) {
    ASSERT_EQ(r->path.size(), r1.path.size());
    for (size_t i = 0; i < r1.path.size(); ++i)
      EXPECT_EQ(std::memcmp(r->path[i].data(), r1.path[i].data(), sizeof(double) * 6), 0);
    EXPECT_EQ(r->checks, r1.checks);
  }
}

TEST_F(PlannerTest, ExhaustedBudgetIsNoPathAndReportsRetries) {
  AddWall(scene.get());
  PlannerParams p;
  p.max_checks = 2000;
  p.bounds_window_rad = 0.1;  // the search box is too small to get over the wall
  p.retries = 2;
  const PlanResult r = PlanAB(p, 3);
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_EQ(r.attempts, 3);
  EXPECT_EQ(r.retries, 2);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.message.empty());
}

TEST_F(PlannerTest, AbsurdlyLongPathsAreRejected) {
  AddWall(scene.get());
  PlannerParams p;
  p.max_path_length_factor = 1e-6;  // every detour is "absurd": 1 rad allowance only
  p.retries = 2;
  const PlanResult r = PlanAB(p, 3);
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_EQ(r.rejected_long, 3);
  EXPECT_EQ(r.retries, 2);
}

TEST_F(PlannerTest, BenchmarkQueriesSucceedAtLeast995Permille) {
  Planner planner(scene.get());
  Rng rng(20260101);
  int n = 0, ok = 0, skipped = 0;
  JointVector q = cell.home;
  for (int i = 0; i < 400; ++i) {
    const bool to_parts = i % 2 == 0;
    const Pose goal = cell.RandomAbove(rng, to_parts);
    const PlanResult r = planner.PlanToPose(q, cell.Flange(goal), cell.kin, 1000 + i);
    if (r.status == PlanStatus::kIkFailed) {
      ++skipped;  // outside the reach: not a planner query
      continue;
    }
    ++n;
    if (r.status == PlanStatus::kSolved) {
      ++ok;
      ASSERT_TRUE(scene->IsPathValid(r.path, CollisionScene::kDenseStepRad));
      q = r.path.back();
    } else {
      const Eigen::Vector3d p = goal.translation();
      std::printf("planning failure %d: %s (%s) from q = [%s] to tool (%.3f %.3f %.3f) yaw %.3f\n",
                  i, ToString(r.status), r.message.c_str(),
                  [&] {
                    std::string s;
                    for (int j = 0; j < 6; ++j) s += std::to_string(q[j]) + (j < 5 ? " " : "");
                    return s;
                  }()
                      .c_str(),
                  p.x(), p.y(), p.z(), RpyFromRotation(goal.linear()).z());
    }
  }
  std::printf("benchmark-type queries: %d of %d solved (%d unreachable skipped)\n", ok, n, skipped);
  EXPECT_GE(ok, 0.995 * n);
  EXPECT_LT(skipped, 10);
}

}  // namespace
}  // namespace kittwin::planning
