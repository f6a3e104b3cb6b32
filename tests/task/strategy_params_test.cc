#include "task/strategy_params.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace kittwin::task {
namespace {

TEST(StrategyParams, PaperHasEveryImprovementOff) {
  const StrategyParams p = StrategyParams::FromParamSet("paper", ParamSet("s"));
  EXPECT_EQ(p.name, "paper");
  EXPECT_FALSE(p.order.global_matching);
  EXPECT_FALSE(p.look.robust_icp);
  EXPECT_FALSE(p.grasp.regrasp_until_settled);
  EXPECT_FALSE(p.moves.check_trajectories);
  EXPECT_FALSE(p.place.closed_loop_place);
  EXPECT_EQ(p.grasp.max_grasps, 2);
  EXPECT_EQ(p.moves.max_replans, 0);
  EXPECT_FALSE(p.obstacles.placed_as_obstacles);
  EXPECT_FALSE(p.hand.check_hold);
  EXPECT_EQ(p.order.max_pick_retries, 0);
  EXPECT_EQ(p.place.max_release_raise_m, 0.0);
  EXPECT_FALSE(p.place.release_past_placed);
  EXPECT_EQ(p.place.insert_depth_m, 0.0);
  EXPECT_EQ(p.hand.box_release_margin, p.hand.release_margin);
}

TEST(StrategyParams, ImprovedHasEveryImprovementOnAndEachSwitchesAlone) {
  StrategyParams p = StrategyParams::FromParamSet("improved", ParamSet("s"));
  EXPECT_TRUE(p.order.global_matching && p.look.robust_icp && p.grasp.regrasp_until_settled &&
              p.moves.check_trajectories && p.place.closed_loop_place &&
              p.obstacles.placed_as_obstacles && p.hand.check_hold && p.place.release_past_placed);
  EXPECT_GT(p.order.max_pick_retries, 0);
  // Derived: the fingertips as high over the plate as a release's gap (5 mm in), the
  // tolerances from the box's clearance; the box release narrower than a release.
  EXPECT_NEAR(p.place.insert_depth_m, p.hand.fingertip_clearance_m - p.place.release_gap_m, 1e-12);
  EXPECT_LT(p.hand.box_release_margin, p.hand.release_margin);
  EXPECT_LT(p.place.place_tolerance_m, 0.0);
  EXPECT_LT(p.place.place_angle_tolerance_rad, 0.0);
  ParamSet only_icp("scene.yaml: strategy");
  only_icp.Set("robust_icp", "true");
  p = StrategyParams::FromParamSet("paper", only_icp);
  EXPECT_TRUE(p.look.robust_icp);
  EXPECT_FALSE(p.order.global_matching);
  ParamSet no_loop("s");
  no_loop.Set("closed_loop_place", "false");
  no_loop.Set("close_look_height_m", "0.7");
  p = StrategyParams::FromParamSet("improved", no_loop);
  EXPECT_FALSE(p.place.closed_loop_place);
  EXPECT_DOUBLE_EQ(p.look.close_look_height_m, 0.7);
  ParamSet view("s");
  view.Set("parts_view", "parts_top");
  EXPECT_EQ(StrategyParams::FromParamSet("paper", view).look.parts_view, "parts_top");
}

// FromParamSet(strategy, p) throws an InputError whose message names `key`.
void ExpectErrorNaming(const std::string& strategy, const ParamSet& p, const std::string& key) {
  try {
    StrategyParams::FromParamSet(strategy, p);
    ADD_FAILURE() << "no InputError for " << key;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(StrategyParams, BadInputNamesTheKey) {
  ParamSet typo("scene.yaml: strategy");
  typo.Set("robust_icq", "true");
  ExpectErrorNaming("paper", typo, "robust_icq");
  ParamSet range("s");
  range.Set("grip_force", "300");
  EXPECT_THROW(StrategyParams::FromParamSet("paper", range), InputError);
  ParamSet mode("s");
  mode.Set("gripper_mode", "scissors");
  EXPECT_THROW(StrategyParams::FromParamSet("paper", mode), InputError);
  EXPECT_THROW(StrategyParams::FromParamSet("clever", ParamSet("s")), InputError);
  ParamSet grasps("s");
  grasps.Set("max_grasps", "3");
  EXPECT_THROW(StrategyParams::FromParamSet("paper", grasps), InputError);
  ParamSet deep("scene.yaml: strategy");  // the fingertips would reach the plate
  deep.Set("insert_depth_m", "0.007");
  ExpectErrorNaming("improved", deep, "insert_depth_m");
  deep.Set("fingertip_clearance_m", "0.01");
  EXPECT_DOUBLE_EQ(StrategyParams::FromParamSet("improved", deep).place.insert_depth_m, 0.007);
}


// improved derives these from the hand's pads and the looks (-1); paper keeps them fixed or off;
// a set value overrides the derived one, and one below -1 is bad input naming its key.
TEST(StrategyParams, ImprovedDerivesWhatThePartsSizedAndASetValueStillOverrides) {
  const StrategyParams paper = StrategyParams::FromParamSet("paper", ParamSet("s"));
  EXPECT_EQ(paper.hand.pinch_below_width_m, 0.0);
  EXPECT_EQ(paper.grasp.grasp_drift_fraction, 0.0);
  EXPECT_EQ(paper.grasp.max_grasp_raise_m, 0.0);
  const StrategyParams improved = StrategyParams::FromParamSet("improved", ParamSet("s"));
  EXPECT_LT(improved.hand.pinch_below_width_m, 0.0);
  EXPECT_DOUBLE_EQ(improved.grasp.regrasp_threshold_m, 0.0015);  // derived (-1) only when set
  EXPECT_DOUBLE_EQ(improved.grasp.grasp_drift_fraction, 0.5);
  EXPECT_LT(improved.grasp.max_grasp_raise_m, 0.0);
  EXPECT_LT(improved.grasp.raised_grasp_hold_m, 0.0);
  ParamSet set("s");
  set.Set("pinch_below_width_m", "0.05");
  set.Set("regrasp_threshold_m", "-1");
  set.Set("grasp_drift_fraction", "-1");
  set.Set("max_grasp_raise_m", "0.012");
  set.Set("raised_grasp_hold_m", "0.015");
  const StrategyParams fixed = StrategyParams::FromParamSet("improved", set);
  EXPECT_DOUBLE_EQ(fixed.hand.pinch_below_width_m, 0.05);
  EXPECT_DOUBLE_EQ(fixed.grasp.regrasp_threshold_m, -1);
  EXPECT_DOUBLE_EQ(fixed.grasp.grasp_drift_fraction, -1);
  EXPECT_DOUBLE_EQ(fixed.grasp.max_grasp_raise_m, 0.012);
  EXPECT_DOUBLE_EQ(fixed.grasp.raised_grasp_hold_m, 0.015);
  for (const char* key : {"pinch_below_width_m", "regrasp_threshold_m", "grasp_drift_fraction",
                          "max_grasp_raise_m", "raised_grasp_hold_m"}) {
    ParamSet bad("scene.yaml: strategy");
    bad.Set(key, "-2");
    ExpectErrorNaming("improved", bad, key);
  }
}

}  // namespace
}  // namespace kittwin::task

namespace kittwin::task {
namespace {

TEST(StrategyParams, KeysUnderAStrategysNameApplyToItAlone) {
  ParamSet p("scene.yaml: strategy");
  p.Set("paper.global_matching", "false");
  p.Set("improved.max_replans", "7");
  p.Set("close_look_height_m", "0.62");
  const StrategyParams paper = StrategyParams::FromParamSet("paper", p);
  const StrategyParams improved = StrategyParams::FromParamSet("improved", p);
  EXPECT_FALSE(paper.order.global_matching);
  EXPECT_TRUE(improved.order.global_matching);
  EXPECT_EQ(improved.moves.max_replans, 7);
  EXPECT_EQ(paper.moves.max_replans, 0);
  EXPECT_DOUBLE_EQ(paper.look.close_look_height_m, 0.62);
  EXPECT_DOUBLE_EQ(improved.look.close_look_height_m, 0.62);
  ParamSet typo("s");
  typo.Set("improved.robust_icq", "true");
  EXPECT_THROW(StrategyParams::FromParamSet("paper", typo), InputError);  // checked anyway
}

}  // namespace
}  // namespace kittwin::task
