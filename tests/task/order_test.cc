// The order of the attempts: a shuffle from the "order" stream, lowest-first by how far a part
// will stand out of the plate, and the two decisions to try an object again.
#include "task/order.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace kittwin::task {
namespace {

TaskReport FourObjects() {
  TaskReport r;
  const double heights[4] = {0.020, 0.012, 0.030, 0.012};
  const double depths[2] = {-0.015, -0.004};
  for (double h : heights) {
    Blob b;
    b.step_m = h;
    r.objects.push_back(b);
  }
  for (double d : depths) {
    Blob b;
    b.step_m = d;
    r.holes.push_back(b);
  }
  r.matches = {0, 1, -1, -1};  // stand out 5 mm, 8 mm, 30 mm, 12 mm
  return r;
}

TEST(AttemptOrder, IsAPermutationFromTheOrderStreamAndReproducible) {
  const TaskReport r = FourObjects();
  const Rng rng(7);
  const std::vector<int> order = AttemptOrder(r, rng, false);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(AttemptOrder(r, Rng(7), false), order);
}

TEST(AttemptOrder, LowestFirstSortsByHowFarThePartWillStandOut) {
  const TaskReport r = FourObjects();
  EXPECT_EQ(AttemptOrder(r, Rng(3), true), (std::vector<int>{0, 1, 3, 2}));
}

TEST(AttemptOrder, NoObjectsNoOrder) {
  EXPECT_TRUE(AttemptOrder(TaskReport{}, Rng(1), true).empty());
}

TEST(Order, OnlyAPartLostAfterTheLiftOrTheCarryIsLookedForAgain) {
  AttemptReport a;
  a.status = AttemptStatus::kGraspLost;
  a.stage = "lift";
  EXPECT_TRUE(LostOnTheWay(a));
  a.stage = "carry";
  EXPECT_TRUE(LostOnTheWay(a));
  a.stage = "grasp";  // the fingers closed on nothing over the table: not lost on the way
  EXPECT_FALSE(LostOnTheWay(a));
  a.stage = "lift";
  a.status = AttemptStatus::kPlanner;
  EXPECT_FALSE(LostOnTheWay(a));
}

TEST(Order, APickNoPlanReachesIsDeferredOnceUnlessLast) {
  OrderParams p;
  p.defer_blocked_picks = true;
  AttemptReport a;
  a.status = AttemptStatus::kPlanner;
  EXPECT_TRUE(Defer(a, p, false, false));
  EXPECT_FALSE(Defer(a, p, true, false));  // once only
  EXPECT_FALSE(Defer(a, p, false, true));  // nothing comes after the last one
  a.grasps = 1;                            // the hand touched it: not blocked before the grasp
  EXPECT_FALSE(Defer(a, p, false, false));
  a.grasps = 0;
  p.defer_blocked_picks = false;
  EXPECT_FALSE(Defer(a, p, false, false));
}

}  // namespace
}  // namespace kittwin::task
