// The planner's scene from the perceived one: the table's parts but the skipped and the picked
// ones, the box as its pockets' grown hull, and the placed parts only when they count and are
// not hidden; Restore() sets the last scene again.
#include "task/obstacles.h"

#include <gtest/gtest.h>

#include "mock_cell.h"

namespace kittwin::task {
namespace {

struct Scene {
  testing::FakeWorld world;
  testing::PoseRegistry registry;
  CellDescription cell;
  testing::MockMotion motion{registry};
  testing::MockPerception perception{world};
  TaskPorts ports{cell, {}, perception, motion};
  TaskReport report;
  ObstacleParams p;
  Obstacles obstacles{ports, report, p};
  Scene() {
    for (int i = 0; i < 3; ++i) {
      Blob b;
      b.outline_W = {{0.1 * i, 0.0}, {0.1 * i + 0.05, 0.0}, {0.1 * i, 0.05}};
      b.top_z_W = 0.02;
      report.objects.push_back(b);
    }
    Blob h;
    h.outline_W = {{0.0, -0.4}, {0.05, -0.4}, {0.0, -0.35}};
    report.holes.push_back(h);
    obstacles.StartRun();
  }
};

TEST(Obstacles, TheTablesPartsButTheSkippedAndPickedOnesAndTheBox) {
  Scene s;
  s.obstacles.Set(1);
  EXPECT_EQ(s.motion.current_obstacles, (std::set<std::string>{"object_0", "object_2", "box"}));
  s.obstacles.Picked(0);
  s.obstacles.Set(-1, PerceivedObstacle{"target", {}, 0.0, 0.01});
  EXPECT_EQ(s.motion.current_obstacles,
            (std::set<std::string>{"target", "object_1", "object_2", "box"}));
  s.motion.SetObstacles({});
  s.obstacles.Restore();
  EXPECT_EQ(s.motion.current_obstacles.count("target"), 1u);
  s.obstacles.Dropped(0);
  s.obstacles.Set(-1);
  EXPECT_EQ(s.motion.current_obstacles.count("object_0"), 1u);
}

TEST(Obstacles, PlacedPartsCountOnlyWhenSwitchedOnAndNotHidden) {
  Scene s;
  s.obstacles.AddPlaced({"placed_2", {}, 0.0, 0.01});
  s.obstacles.Set(-1);
  EXPECT_EQ(s.motion.current_obstacles.count("placed_2"), 0u);  // placed_as_obstacles off
  s.p.placed_as_obstacles = true;
  s.obstacles.Set(-1);
  EXPECT_EQ(s.motion.current_obstacles.count("placed_2"), 1u);
  s.obstacles.HidePlaced(true);
  EXPECT_EQ(s.motion.current_obstacles.count("placed_2"), 0u);
  s.obstacles.HidePlaced(false);
  EXPECT_EQ(s.motion.current_obstacles.count("placed_2"), 1u);
  s.obstacles.StartRun();
  s.obstacles.Set(-1);
  EXPECT_TRUE(s.obstacles.placed().empty());
  EXPECT_EQ(s.motion.current_obstacles.count("placed_2"), 0u);
}

}  // namespace
}  // namespace kittwin::task
