// The kitting strategy against the fake cell of mock_cell.h: every object ends in its matched
// pocket, the measured shift is carried with the tool's turn, the improved strategy re-grasps
// until settled, re-plans, and corrects a bad release, and failures end one attempt only.
#include "task/kitting_task.h"

#include <gtest/gtest.h>

#include "mock_cell.h"

namespace kittwin::task {
namespace {

using testing::FakeWorld;

struct Fixture {
  FakeWorld world;
  testing::PoseRegistry registry;
  CellDescription cell;
  std::unique_ptr<testing::MockArm> arm;
  testing::MockGripper gripper{world};
  testing::MockCamera camera;
  testing::MockClock clock;
  testing::MockPerception perception{world};
  testing::MockMotion motion{registry};

  Fixture() {
    cell.parts_area = {{0.4, 0.2}, {0.8, 0.6}};
    cell.box_area = {{0.4, -0.6}, {0.8, -0.2}};
    cell.X_FC.translation() = Eigen::Vector3d(0, 0.095, 0.035);
    cell.X_FT.translation() = Eigen::Vector3d(0, 0, 0.1575);
    // Three parts of different sizes, and their pockets (grown by 2.25 mm a side) rotated.
    const std::vector<Eigen::Vector2d> sizes = {{0.06, 0.03}, {0.08, 0.025}, {0.045, 0.04}};
    for (int i = 0; i < 3; ++i) {
      FakeWorld::Obj o;
      o.xy = {0.5 + 0.1 * i, 0.3 + 0.08 * (i % 2)};
      o.yaw = 0.4 * i - 0.3;
      o.size = sizes[i];
      world.objects.push_back(o);
      FakeWorld::Pocket p;
      p.xy = {0.5 + 0.1 * i, -0.4};
      p.yaw = 1.2 - 0.5 * i;
      p.size = sizes[i] + Eigen::Vector2d(0.0045, 0.0045);
      p.part = i;
      world.pockets.push_back(p);
    }
    arm = std::make_unique<testing::MockArm>(world, registry, cell.X_FT);
  }
  TaskHardware Hw() { return {arm.get(), &gripper, &camera, &clock}; }
  TaskReport Run(const std::string& strategy, uint64_t seed = 1, const ParamSet& extra = {}) {
    const StrategyParams p = StrategyParams::FromParamSet(strategy, extra);
    KittingTask task(cell, p, Hw(), perception, motion);
    Rng rng(seed);
    return task.Run(rng);
  }
};

TEST(KittingTask, PaperStrategyPlacesEveryObjectInItsPocket) {
  Fixture f;
  const TaskReport r = f.Run("paper");
  ASSERT_EQ(r.objects.size(), 3u);
  ASSERT_EQ(r.holes.size(), 3u);
  ASSERT_EQ(r.attempts.size(), 3u);
  EXPECT_EQ(f.perception.last_global, false);
  EXPECT_EQ(f.perception.last_robust, false);
  for (const AttemptReport& a : r.attempts) {
    EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.stage << " " << a.message;
    EXPECT_EQ(a.grasps, 2);  // the paper's two grasps
    ASSERT_TRUE(a.slip_measured_W.has_value());
    EXPECT_LT(a.slip_measured_W->norm(), 1e-9);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(f.world.PositionError(i, i), 1e-6) << i;
    EXPECT_LT(std::abs(f.world.AngleError(i, i)), 1e-6) << i;
    EXPECT_LT(f.world.objects[i].z, f.world.box_top_z);  // seated
  }
  EXPECT_EQ(f.camera.captures, 2 + 3 * 3);  // overviews; per part: look, look again, hole
}

TEST(KittingTask, TheMeasuredShiftIsCarriedWithTheToolsTurn) {
  Fixture f;
  // The first grasp pushes each part 3 mm; the second grasp holds it where it lies.
  for (int i = 0; i < 3; ++i) f.world.slip_at_closing[{i, 1}] = Eigen::Vector2d(0.003, -0.001);
  const TaskReport r = f.Run("paper");
  for (const AttemptReport& a : r.attempts) {
    ASSERT_EQ(a.status, AttemptStatus::kPlaced);
    ASSERT_TRUE(a.slip_measured_W.has_value());
    EXPECT_NEAR(a.slip_measured_W->x(), 0.003, 1e-9);
    EXPECT_NEAR(a.slip_measured_W->y(), -0.001, 1e-9);
    EXPECT_GT(std::abs(a.place_rotation_rad), 0.1);  // the tool turned between grasp and place
  }
  // Without carrying the shift through the turn the parts would be ~3 mm off.
  for (int i = 0; i < 3; ++i) EXPECT_LT(f.world.PositionError(i, i), 1e-6) << i;
}

TEST(KittingTask, ImprovedStrategyGraspsAgainUntilThePartStopsMoving) {
  Fixture f;
  for (int i = 0; i < 3; ++i) {
    f.world.slip_at_closing[{i, 1}] = Eigen::Vector2d(0.003, 0.0);
    f.world.slip_at_closing[{i, 2}] = Eigen::Vector2d(0.0, 0.002);
  }
  const TaskReport r = f.Run("improved");
  EXPECT_EQ(f.perception.last_global, true);
  EXPECT_EQ(f.perception.last_robust, true);
  for (const AttemptReport& a : r.attempts) {
    ASSERT_EQ(a.status, AttemptStatus::kPlaced) << a.stage;
    EXPECT_EQ(a.grasps, 4);  // moved, moved, settled, final
    EXPECT_LT(a.slip_measured_W->norm(), 1e-9);
  }
  for (int i = 0; i < 3; ++i) EXPECT_LT(f.world.PositionError(i, i), 1e-6);
}

// improved: a part that every closing moves 2 mm and turns 0.02 rad (above both thresholds)
// is still moving when max_grasps ends the loop; the final grasp is expected to move it on by
// grasp_drift_fraction of the last measured move and turn. With the whole of it the part lands
// exactly; with none it is off by the final closing's move and turn (closed loop off, so that no
// correction hides it).
TEST(KittingTask, APartThatEachGraspStillMovesIsExpectedToMoveOnInTheFinalGrasp) {
  auto run = [](const std::string& fraction, FakeWorld* out) {
    Fixture f;
    for (int i = 0; i < 3; ++i)
      for (int n = 1; n <= 4; ++n) {
        f.world.slip_at_closing[{i, n}] = Eigen::Vector2d(0.002, 0.0);
        f.world.turn_at_closing[{i, n}] = 0.02;
      }
    ParamSet p;
    p.Set("grasp_drift_fraction", fraction);
    p.Set("closed_loop_place", "false");
    for (const AttemptReport& a : f.Run("improved", 1, p).attempts) {
      EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.stage;
      EXPECT_EQ(a.grasps, 4);  // three measuring grasps, none settled, and the final one
    }
    *out = f.world;
  };
  FakeWorld all, none;
  run("1", &all);
  run("0", &none);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(all.PositionError(i, i), 1e-6) << i;
    EXPECT_LT(std::abs(all.AngleError(i, i)), 1e-6) << i;
    EXPECT_NEAR(none.PositionError(i, i), 0.002, 1e-6) << i;
    EXPECT_NEAR(std::abs(none.AngleError(i, i)), 0.02, 1e-6) << i;
  }
}

// improved: a part seen narrower than pinch_below_width_m across its axis is grasped in pinch
// mode, the others in the base mode; the planner's model follows every switch, and paper never
// switches.
TEST(KittingTask, NarrowPartsAreGraspedInPinchMode) {
  Fixture f;  // widths across the axis: 30, 25 and 40 mm
  ParamSet extra;
  extra.Set("pinch_below_width_m", "0.035");
  const TaskReport r = f.Run("improved", 1, extra);
  ASSERT_EQ(r.attempts.size(), 3u);
  // Each closing of an attempt in its object's mode.
  size_t k = 0;
  for (const AttemptReport& a : r.attempts) {
    ASSERT_EQ(a.status, AttemptStatus::kPlaced) << a.stage;
    const hw::GripperMode want = a.object == 2 ? hw::GripperMode::kBasic : hw::GripperMode::kPinch;
    for (int g = 0; g < a.grasps; ++g, ++k) {
      ASSERT_LT(k, f.gripper.modes_at_closing.size());
      EXPECT_EQ(f.gripper.modes_at_closing[k], want) << "object " << a.object << " grasp " << g;
    }
  }
  EXPECT_EQ(k, f.gripper.modes_at_closing.size());
  // The planner's model: basic first, then a switch whenever the mode changed.
  ASSERT_FALSE(f.motion.finger_modes.empty());
  EXPECT_EQ(f.motion.finger_modes.front(), robot::GripperMode::kBasic);
  EXPECT_GE(f.motion.finger_modes.size(), 2u);

  Fixture paper;
  paper.Run("paper");
  for (hw::GripperMode m : paper.gripper.modes_at_closing) EXPECT_EQ(m, hw::GripperMode::kBasic);
  EXPECT_EQ(paper.motion.finger_modes.size(), 1u);
}

// improved: a placed part that stands proud of the plate (30 mm tall in a 15 mm pocket) is an
// obstacle for the attempts after it, and over its pocket the hand opens only
// box_release_margin counts beyond the contact; paper keeps neither.
TEST(KittingTask, PlacedPartsAreObstaclesAndTheBoxReleaseIsNarrow) {
  Fixture f;
  const TaskReport r = f.Run("improved");
  ASSERT_EQ(r.attempts.size(), 3u);
  for (const AttemptReport& a : r.attempts) ASSERT_EQ(a.status, AttemptStatus::kPlaced) << a.stage;
  for (size_t k = 0; k + 1 < r.attempts.size(); ++k) {  // the last one is placed after all others
    EXPECT_EQ(f.motion.obstacle_names.count("placed_" + std::to_string(r.attempts[k].object)), 1u)
        << "object " << r.attempts[k].object;
  }
  EXPECT_EQ(f.motion.obstacle_names.count("placed_" + std::to_string(r.attempts.back().object)),
            0u);
  const StrategyParams p = StrategyParams::FromParamSet("improved", {});
  const int narrow = f.gripper.contact_position - p.hand.box_release_margin;
  EXPECT_LT(p.hand.box_release_margin, p.hand.release_margin);
  // One release over a pocket per attempt (the fake places exactly, so no corrections).
  EXPECT_EQ(std::count(f.gripper.commands.begin(), f.gripper.commands.end(), narrow), 3);

  Fixture paper;
  paper.Run("paper");
  for (const auto& n : paper.motion.obstacle_names)
    EXPECT_EQ(n.rfind("placed_", 0), std::string::npos) << n;
  EXPECT_EQ(std::count(paper.gripper.commands.begin(), paper.gripper.commands.end(), narrow), 0);
}

// improved: where no release height clears the parts placed around a pocket (here every line
// into the box meets them), the part is lowered past them rather than given up
// (release_past_placed); without that, every attempt after the first is a planner failure.
TEST(KittingTask, WhereNoHeightClearsThePlacedPartsThePartIsLoweredPastThem) {
  Fixture f;
  f.motion.placed_block_lines_below_y = -0.2;
  const TaskReport r = f.Run("improved");
  ASSERT_EQ(r.attempts.size(), 3u);
  for (const AttemptReport& a : r.attempts) EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.stage;

  Fixture off;
  off.motion.placed_block_lines_below_y = -0.2;
  ParamSet p;
  p.Set("release_past_placed", "false");
  const TaskReport r_off = off.Run("improved", 1, p);
  ASSERT_EQ(r_off.attempts.size(), 3u);
  EXPECT_EQ(r_off.attempts[0].status, AttemptStatus::kPlaced);
  for (size_t k = 1; k < 3; ++k) {
    EXPECT_EQ(r_off.attempts[k].status, AttemptStatus::kPlanner);
    EXPECT_EQ(r_off.attempts[k].stage, "descend_hole");
  }
}

// improved: the part is lowered 5 mm into its pocket before the fingers open (insert_depth_m),
// so that the pocket's walls hold it while they do; where the fingers would meet the parts
// placed around it on the way in, it is let go where the descent ended (3 mm over the plate).
TEST(KittingTask, ThePartIsLoweredIntoItsPocketBeforeTheFingersOpen) {
  Fixture f;
  for (const AttemptReport& a : f.Run("improved").attempts)
    EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.object << " " << a.stage;
  ASSERT_EQ(f.world.box_release_bottoms.size(), 3u);
  for (double z : f.world.box_release_bottoms) EXPECT_NEAR(z, f.world.box_top_z - 0.005, 1e-9);

  Fixture off;
  ParamSet p;
  p.Set("insert_depth_m", "0");
  off.Run("improved", 1, p);
  ASSERT_EQ(off.world.box_release_bottoms.size(), 3u);
  for (double z : off.world.box_release_bottoms) EXPECT_NEAR(z, off.world.box_top_z + 0.003, 1e-9);

  Fixture blocked;  // every line into the box meets the placed parts
  blocked.motion.placed_block_lines_below_y = -0.2;
  for (const AttemptReport& a : blocked.Run("improved").attempts)
    EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.object << " " << a.stage;
  ASSERT_EQ(blocked.world.box_release_bottoms.size(), 3u);
  EXPECT_NEAR(blocked.world.box_release_bottoms[0], blocked.world.box_top_z - 0.005, 1e-9);
  for (size_t k = 1; k < 3; ++k)
    EXPECT_NEAR(blocked.world.box_release_bottoms[k], blocked.world.box_top_z + 0.003, 1e-9) << k;
}

// improved's own rule (no key set): pinch for a part shorter along its axis than the fake
// hand's B and C pad centres are apart (72 mm), whatever its width: the 60 x 30 and 45 x 40 mm
// parts are pinched, the 80 x 25 mm bar, the narrowest, spans both pads and is held in basic.
TEST(KittingTask, PartsShorterThanTheSpanOfFingersBAndCArePinched) {
  Fixture f;
  const TaskReport r = f.Run("improved");
  ASSERT_EQ(r.attempts.size(), 3u);
  size_t k = 0;
  for (const AttemptReport& a : r.attempts) {
    ASSERT_EQ(a.status, AttemptStatus::kPlaced) << a.stage;
    const hw::GripperMode want = a.object == 1 ? hw::GripperMode::kBasic : hw::GripperMode::kPinch;
    for (int g = 0; g < a.grasps; ++g, ++k) {
      ASSERT_LT(k, f.gripper.modes_at_closing.size());
      EXPECT_EQ(f.gripper.modes_at_closing[k], want) << "object " << a.object << " grasp " << g;
    }
  }
}

// improved: where the release over a pocket would have to be raised (its closed fingers meet
// a placed part lower down), the part is grasped that much higher instead (max_grasp_raise_m),
// and goes as much deeper into its pocket before the fingers open; with the key off it is
// grasped as low as ever.
TEST(KittingTask, APartWhoseReleaseWouldBeRaisedIsGraspedHigher) {
  // Over the box, with a placed part in the planner's scene, the tool point must stay 6 mm over
  // the usual release height (3 mm gap + 8 mm fingertip clearance over the plate).
  auto blocked_below = [](Fixture& f, double tool_z) {
    f.motion.free_pose = [&f, tool_z](const Pose& X_WF) {
      const Pose X_WT = X_WF * f.cell.X_FT;
      bool placed = false;
      for (const std::string& n : f.motion.current_obstacles) placed |= n.rfind("placed_", 0) == 0;
      return !(placed && X_WT.translation().y() < -0.2 && X_WT.translation().z() < tool_z - 1e-6);
    };
  };
  Fixture f;
  const double release_tool_z = f.world.box_top_z + 0.003 + 0.008;
  blocked_below(f, release_tool_z + 0.006);
  const TaskReport r = f.Run("improved");
  ASSERT_EQ(r.attempts.size(), 3u);
  for (const AttemptReport& a : r.attempts)
    EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.object << " " << a.stage;
  for (size_t k = 0; k < 3; ++k) {
    const int obj = r.attempts[k].object;
    // The first part has no placed neighbour; the others are held 6 mm higher over their bottom.
    EXPECT_NEAR(f.world.last_grasp_below_tool.at(obj), k == 0 ? 0.008 : 0.014, 1e-9) << k;
    // 5 mm into the pocket, and 6 mm more for a higher grasp (the pocket is 15 mm deep).
    EXPECT_NEAR(f.world.box_release_bottoms.at(k), f.world.box_top_z - (k == 0 ? 0.005 : 0.011),
                1e-9)
        << k;
  }
  for (int i = 0; i < 3; ++i) EXPECT_LT(f.world.PositionError(i, i), 1e-6) << i;

  Fixture off;
  blocked_below(off, release_tool_z + 0.006);
  ParamSet p;
  p.Set("max_grasp_raise_m", "0");
  off.Run("improved", 1, p);
  for (const auto& [obj, below] : off.world.last_grasp_below_tool) EXPECT_NEAR(below, 0.008, 1e-9);
}

// improved: the parts are placed in the order of how far they will stand out of the plate
// (perceived height less the matched pocket's depth), lowest first; paper keeps the random one.
// Object 0 is the tallest but its pocket the deepest: it stands out least.
TEST(KittingTask, ThePartsThatWillStandLowestArePlacedFirst) {
  auto heights = [](Fixture& f) {
    const double h[3] = {0.04, 0.02, 0.03}, depth[3] = {0.035, 0.01, 0.015};
    for (int i = 0; i < 3; ++i) {
      f.world.objects[i].height = h[i];
      f.world.pockets[i].depth = depth[i];  // stands out 5, 10 and 15 mm
    }
  };
  Fixture f;
  heights(f);
  const TaskReport r = f.Run("improved");
  EXPECT_EQ(r.order, (std::vector<int>{0, 1, 2}));
  for (int i = 0; i < 3; ++i) EXPECT_LT(f.world.PositionError(i, i), 1e-6) << i;
  // By height alone it would be 1, 2, 0. Without the key the order is the random one.
  bool random_differs = false;
  for (uint64_t seed : {1, 2, 3, 4}) {
    Fixture g;
    heights(g);
    EXPECT_EQ(g.Run("improved", seed).order, (std::vector<int>{0, 1, 2})) << seed;
    ParamSet p;
    p.Set("place_lowest_first", "false");
    Fixture h, paper;
    heights(h);
    heights(paper);
    const std::vector<int> random = paper.Run("paper", seed).order;
    EXPECT_EQ(h.Run("improved", seed, p).order, random) << seed;
    random_differs |= random != std::vector<int>{0, 1, 2};
  }
  EXPECT_TRUE(random_differs);
}

// improved: a part whose grasp descent no plan reaches while another part lies on the table
// (its neighbours stand where the fingers would be) is tried again after the others
// (defer_blocked_picks), and placed; without that it is a planner failure.
TEST(KittingTask, APickBlockedByItsNeighboursIsTriedAgainAfterThem) {
  auto block = [](Fixture& f) {
    f.motion.line_blocked = [&f](const Pose& X_WF) {
      const Pose X_WT = X_WF * f.cell.X_FT;
      bool others = false;
      for (const std::string& n : f.motion.current_obstacles)
        others |= n == "object_0" || n == "object_2";
      return others && (X_WT.translation().head<2>() - f.world.objects[1].xy).norm() < 0.005 &&
             X_WT.translation().z() < 0.02;
    };
  };
  // A seed whose random order does not try object 1 last (then nothing blocks it).
  uint64_t seed = 1;
  while (Fixture().Run("improved", seed).order.back() == 1) ++seed;
  Fixture off;
  block(off);
  ParamSet p;
  p.Set("defer_blocked_picks", "false");
  const TaskReport r_off = off.Run("improved", seed, p);
  for (const AttemptReport& a : r_off.attempts) {
    EXPECT_EQ(a.status, a.object == 1 ? AttemptStatus::kPlanner : AttemptStatus::kPlaced)
        << a.object;
    if (a.object == 1) {
      EXPECT_EQ(a.stage, "descend_object");
    }
  }

  Fixture f;
  block(f);
  const TaskReport r = f.Run("improved", seed);
  ASSERT_EQ(r.attempts.size(), 3u);
  for (const AttemptReport& a : r.attempts) EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.object;
  EXPECT_EQ(r.attempts.back().object, 1);  // after the others
  EXPECT_EQ(r.attempts.back().retries, 1);
  for (size_t k = 0; k < r.attempts.size(); ++k) EXPECT_EQ(r.attempts[k].order, int(k));
  ASSERT_EQ(r.order.size(), 4u);  // object 1 tried twice
  EXPECT_EQ(std::count(r.order.begin(), r.order.end(), 1), 2);
  for (int i = 0; i < 3; ++i) EXPECT_LT(f.world.PositionError(i, i), 1e-6) << i;
}

// improved: the hand's status after the lift says the part fell out; the task looks for it where
// it was and tries again (max_pick_retries); without retries the attempt is a lost grasp at the
// lift, and paper (no check_hold) carries the empty hand on and "places" nothing.
TEST(KittingTask, APartDroppedOnTheWayIsFoundAndTriedAgain) {
  Fixture f;
  f.world.drop_after_closing = {{1, 2}};  // object 1's final grasp (one measuring grasp before)
  const TaskReport r = f.Run("improved");
  for (const AttemptReport& a : r.attempts) {
    EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.object << " " << a.stage;
    EXPECT_EQ(a.retries, a.object == 1 ? 1 : 0) << a.object;
    EXPECT_EQ(a.grasps, a.object == 1 ? 4 : 2) << a.object;
  }
  for (int i = 0; i < 3; ++i) EXPECT_LT(f.world.PositionError(i, i), 1e-6) << i;

  Fixture once;
  once.world.drop_after_closing = {{1, 2}};
  ParamSet no_retry;
  no_retry.Set("max_pick_retries", "0");
  for (const AttemptReport& a : once.Run("improved", 1, no_retry).attempts) {
    if (a.object != 1) continue;
    EXPECT_EQ(a.status, AttemptStatus::kGraspLost);
    EXPECT_EQ(a.stage, "lift");
    EXPECT_EQ(a.retries, 0);
  }
  EXPECT_GT(once.world.PositionError(1, 1), 0.05);

  Fixture paper;
  paper.world.drop_after_closing = {{1, 2}};
  for (const AttemptReport& a : paper.Run("paper").attempts) {
    EXPECT_EQ(a.status, AttemptStatus::kPlaced);  // it does not know
  }
  EXPECT_GT(paper.world.PositionError(1, 1), 0.05);
}

// improved: a close look that does not find the object (the arm's own links in the wrist
// camera's view) is made again with the hand turned a quarter turn, then the other way.
TEST(KittingTask, AHiddenObjectIsLookedAtAgainWithTheHandTurned) {
  Fixture f;
  f.perception.hidden = 1;
  f.perception.hide_looks = 2;
  for (const AttemptReport& a : f.Run("improved").attempts)
    EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.object << " " << a.stage;
  ASSERT_EQ(f.perception.hidden_yaws.size(), 2u);
  EXPECT_NEAR(
      std::abs(std::remainder(f.perception.hidden_yaws[1] - f.perception.hidden_yaws[0], 2 * M_PI)),
      M_PI / 2, 1e-6);

  Fixture hidden;  // hidden from all three looks: not seen, and the others still placed
  hidden.perception.hidden = 1;
  hidden.perception.hide_looks = 3;
  for (const AttemptReport& a : hidden.Run("improved").attempts) {
    EXPECT_EQ(a.status, a.object == 1 ? AttemptStatus::kNotSeen : AttemptStatus::kPlaced);
  }
  EXPECT_EQ(hidden.perception.hidden_yaws.size(), 3u);

  Fixture paper;  // no second look
  paper.perception.hidden = 1;
  paper.perception.hide_looks = 1;
  for (const AttemptReport& a : paper.Run("paper").attempts)
    EXPECT_EQ(a.status, a.object == 1 ? AttemptStatus::kNotSeen : AttemptStatus::kPlaced);
}

TEST(KittingTask, APlannerFailureEndsOneAttemptOnlyAndReplanningRecovers) {
  {
    Fixture f;
    f.motion.fail_plan_calls = {5};  // a free move during the first attempt
    const TaskReport r = f.Run("paper");
    int planner = 0, placed = 0;
    for (const AttemptReport& a : r.attempts) {
      planner += a.status == AttemptStatus::kPlanner;
      placed += a.status == AttemptStatus::kPlaced;
      if (a.status == AttemptStatus::kPlanner) {
        EXPECT_EQ(a.planner, PlanOutcome::kNoPath);
        EXPECT_EQ(a.message, "scripted failure");
      }
    }
    EXPECT_EQ(planner, 1);
    EXPECT_EQ(placed, 2);
  }
  {
    Fixture f;
    f.motion.fail_plan_calls = {5};
    f.motion.fail_check_calls = {7};  // a later free move's re-check
    const TaskReport r = f.Run("improved");
    int replans = 0;
    for (const AttemptReport& a : r.attempts) {
      EXPECT_EQ(a.status, AttemptStatus::kPlaced) << a.stage;
      replans += a.replans;
    }
    EXPECT_EQ(replans, 2);
    EXPECT_GT(f.motion.check_calls, 0);
  }
}

TEST(KittingTask, ALostGraspIsReported) {
  Fixture f;
  f.world.never_grasp = {1};
  const TaskReport r = f.Run("paper");
  for (const AttemptReport& a : r.attempts) {
    if (a.object == 1) {
      EXPECT_EQ(a.status, AttemptStatus::kGraspLost);
    } else {
      EXPECT_EQ(a.status, AttemptStatus::kPlaced);
    }
  }
}

TEST(KittingTask, ClosedLoopCorrectsABadRelease) {
  for (const std::string strategy : {"paper", "improved"}) {
    Fixture f;
    f.world.release_error[{0, 1}] = Eigen::Vector2d(0.0025, 0.0);
    const TaskReport r = f.Run(strategy);
    const AttemptReport* a0 = nullptr;
    for (const auto& a : r.attempts) {
      if (a.object == 0) a0 = &a;
    }
    ASSERT_NE(a0, nullptr);
    if (strategy == "paper") {
      EXPECT_EQ(a0->corrections, 0);
      EXPECT_NEAR(f.world.PositionError(0, 0), 0.0025, 1e-9);
    } else {
      EXPECT_EQ(a0->corrections, 1);
      EXPECT_LT(f.world.PositionError(0, 0), 1e-6);
      EXPECT_LT(f.world.objects[0].z, f.world.box_top_z);
    }
  }
}

TEST(KittingTask, TheOrderComesFromTheRngAlone) {
  std::vector<std::vector<int>> orders;
  for (uint64_t seed : {1, 1, 2, 3, 4}) {
    Fixture f;
    orders.push_back(f.Run("paper", seed).order);
  }
  EXPECT_EQ(orders[0], orders[1]);
  bool differs = false;
  for (size_t k = 2; k < orders.size(); ++k) differs |= orders[k] != orders[0];
  EXPECT_TRUE(differs);
}

TEST(KittingTask, AnObjectWithoutAHoleIsSkipped) {
  Fixture f;
  f.world.pockets.pop_back();
  const TaskReport r = f.Run("paper");
  int no_hole = 0;
  for (const auto& a : r.attempts) no_hole += a.status == AttemptStatus::kNoHole;
  EXPECT_EQ(no_hole, 1);
}


// The observer is told the task's own matches once, after the overviews and before any attempt.
TEST(KittingTask, TheObserverIsToldTheMatchesBeforeTheFirstAttempt) {
  struct Recorder : TaskObserver {
    std::vector<TaskReport> matched;
    int attempts_before = -1, attempts = 0;
    void OnMatched(const TaskReport& overviews) override {
      matched.push_back(overviews);
      attempts_before = attempts;
    }
    void OnAttempt(const AttemptReport&) override { ++attempts; }
  } recorder;
  Fixture f;
  const StrategyParams p = StrategyParams::FromParamSet("paper", {});
  KittingTask task(f.cell, p, f.Hw(), f.perception, f.motion);
  Rng rng(1);
  const TaskReport r = task.Run(rng, &recorder);
  ASSERT_EQ(recorder.matched.size(), 1u);
  EXPECT_EQ(recorder.attempts_before, 0);
  EXPECT_EQ(recorder.matched[0].matches, r.matches);
  ASSERT_EQ(recorder.matched[0].objects.size(), r.objects.size());
  for (size_t i = 0; i < r.objects.size(); ++i)
    EXPECT_EQ(recorder.matched[0].objects[i].id, r.objects[i].id);
  EXPECT_TRUE(recorder.matched[0].attempts.empty());
}

}  // namespace
}  // namespace kittwin::task
