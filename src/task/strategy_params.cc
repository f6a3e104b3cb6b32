#include "task/strategy_params.h"

#include <cmath>

#include "common/error.h"

namespace kittwin::task {

namespace {
// A free-text value (ParamSet has typed reads only: the value itself is the one allowed choice).
std::string Text(const ParamSet& p, const std::string& key, const std::string& fallback) {
  if (!p.Has(key)) return p.Choice(key, fallback, {fallback});
  return p.Choice(key, fallback, {p.values().at(key)});
}
}  // namespace

namespace {
// Bare keys, then "<strategy>.key" on top (prefixes of the other strategy are left out).
ParamSet EffectiveSection(const std::string& strategy, const ParamSet& section) {
  ParamSet out(section.context());
  for (const auto& [k, v] : section.values()) {
    if (k.rfind("paper.", 0) != 0 && k.rfind("improved.", 0) != 0) out.Set(k, v);
  }
  const std::string prefix = strategy + ".";
  for (const auto& [k, v] : section.values()) {
    if (k.rfind(prefix, 0) == 0) out.Set(k.substr(prefix.size()), v, "as " + k);
  }
  return out;
}
}  // namespace

StrategyParams StrategyParams::FromParamSet(const std::string& strategy, const ParamSet& section) {
  if (strategy != "paper" && strategy != "improved") {
    throw InputError("option --strategy: value '" + strategy + "' must be paper or improved");
  }
  // Both strategies' keys are checked, whichever runs, so a typo never waits for the other one.
  const std::string other = strategy == "paper" ? "improved" : "paper";
  for (const auto& [k, v] : section.values()) {
    if (k.rfind(other + ".", 0) == 0) {
      Build(other, EffectiveSection(other, section));
      break;
    }
  }
  return Build(strategy, EffectiveSection(strategy, section));
}

StrategyParams StrategyParams::Build(const std::string& strategy, const ParamSet& p) {
  StrategyParams s;
  if (strategy == "improved") {
    s.escape_up = true;
    s.global_matching = true;
    s.robust_icp = true;
    s.regrasp_until_settled = true;
    s.max_grasps = 4;
    s.grasp_drift_fraction = 0.5;
    s.check_trajectories = true;
    s.max_replans = 4;
    s.closed_loop_place = true;
    s.placed_as_obstacles = true;
    s.max_release_raise_m = 0.012;
    s.box_release_margin = 25;
    s.max_regrasp_raise_m = 0.012;
    s.release_past_placed = true;
    s.insert_depth_m = 0.005;
    s.max_grasp_raise_m = 0.012;
    s.place_lowest_first = true;
    s.check_hold = true;
    s.max_relooks = 2;
    s.max_pick_retries = 2;
    s.defer_blocked_picks = true;
    s.max_place_corrections = 4;
    s.preshape_fingers = true;
    s.preshape_turn_step_rad = 15 * M_PI / 180;
    s.preshape_max_turn_rad = 30 * M_PI / 180;
    s.pinch_below_width_m = 0.05;
  } else if (strategy != "paper") {
    throw InputError("option --strategy: value '" + strategy + "' must be paper or improved");
  }
  s.name = strategy;
  s.global_matching = p.Bool("global_matching", s.global_matching);
  s.robust_icp = p.Bool("robust_icp", s.robust_icp);
  s.regrasp_until_settled = p.Bool("regrasp_until_settled", s.regrasp_until_settled);
  s.regrasp_threshold_m = p.Double("regrasp_threshold_m", s.regrasp_threshold_m, 0.0, 0.05);
  s.max_grasps = p.Int("max_grasps", s.max_grasps, 1, 10);
  s.grasp_drift_fraction = p.Double("grasp_drift_fraction", s.grasp_drift_fraction, 0.0, 1.0);
  s.check_trajectories = p.Bool("check_trajectories", s.check_trajectories);
  s.max_replans = p.Int("max_replans", s.max_replans, 0, 50);
  s.closed_loop_place = p.Bool("closed_loop_place", s.closed_loop_place);
  s.placed_as_obstacles = p.Bool("placed_as_obstacles", s.placed_as_obstacles);
  s.placed_margin_m = p.Double("placed_margin_m", s.placed_margin_m, -1.0, 0.05);
  s.max_release_raise_m = p.Double("max_release_raise_m", s.max_release_raise_m, 0.0, 0.05);
  s.max_place_corrections = p.Int("max_place_corrections", s.max_place_corrections, 0, 10);
  s.preshape_fingers = p.Bool("preshape_fingers", s.preshape_fingers);
  s.approach_position = p.Int("approach_position", s.approach_position, 0, 254);
  s.preshape_step = p.Int("preshape_step", s.preshape_step, 1, 255);
  s.preshape_turn_step_rad =
      p.Double("preshape_turn_step_rad", s.preshape_turn_step_rad, 0.0, M_PI / 2);
  s.preshape_max_turn_rad =
      p.Double("preshape_max_turn_rad", s.preshape_max_turn_rad, 0.0, M_PI / 2);
  s.release_margin = p.Int("release_margin", s.release_margin, 0, 255);
  s.box_release_margin = p.Int("box_release_margin", s.box_release_margin, 0, 255);
  s.max_regrasp_raise_m = p.Double("max_regrasp_raise_m", s.max_regrasp_raise_m, 0.0, 0.05);
  s.release_past_placed = p.Bool("release_past_placed", s.release_past_placed);
  s.insert_depth_m = p.Double("insert_depth_m", s.insert_depth_m, 0.0, 0.05);
  s.max_grasp_raise_m = p.Double("max_grasp_raise_m", s.max_grasp_raise_m, 0.0, 0.05);
  s.raised_grasp_hold_m = p.Double("raised_grasp_hold_m", s.raised_grasp_hold_m, 0.0, 0.1);
  s.place_lowest_first = p.Bool("place_lowest_first", s.place_lowest_first);
  s.check_hold = p.Bool("check_hold", s.check_hold);
  s.max_relooks = p.Int("max_relooks", s.max_relooks, 0, 2);
  s.max_pick_retries = p.Int("max_pick_retries", s.max_pick_retries, 0, 10);
  s.defer_blocked_picks = p.Bool("defer_blocked_picks", s.defer_blocked_picks);
  s.escape_up = p.Bool("escape_up", s.escape_up);
  s.seated_check = p.Bool("seated_check", s.seated_check);
  s.seated_margin_m = p.Double("seated_margin_m", s.seated_margin_m, 0.0, 0.05);
  s.place_tolerance_m = p.Double("place_tolerance_m", s.place_tolerance_m, 0.0, 0.05);
  s.place_angle_tolerance_rad =
      p.Double("place_angle_tolerance_rad", s.place_angle_tolerance_rad, 0.0, 1.0);
  s.close_look_height_m = p.Double("close_look_height_m", s.close_look_height_m, 0.2, 2.0);
  s.overview_height_m = p.Double("overview_height_m", s.overview_height_m, 0.2, 3.0);
  s.transit_height_m = p.Double("transit_height_m", s.transit_height_m, 0.05, 1.5);
  s.approach_height_m = p.Double("approach_height_m", s.approach_height_m, 0.005, 0.5);
  s.fingertip_clearance_m = p.Double("fingertip_clearance_m", s.fingertip_clearance_m, 0.0, 0.1);
  s.release_gap_m = p.Double("release_gap_m", s.release_gap_m, -0.05, 0.1);
  s.search_radius_m = p.Double("search_radius_m", s.search_radius_m, 0.001, 0.5);
  s.parts_view = Text(p, "parts_view", s.parts_view);
  s.box_view = Text(p, "box_view", s.box_view);
  s.gripper_mode = p.Choice("gripper_mode", s.gripper_mode, {"basic", "pinch", "wide"});
  s.pinch_below_width_m = p.Double("pinch_below_width_m", s.pinch_below_width_m, 0.0, 0.5);
  s.mode_change_s = p.Double("mode_change_s", s.mode_change_s, 0.0, 10.0);
  s.grip_speed = p.Int("grip_speed", s.grip_speed, 0, 255);
  s.grip_force = p.Int("grip_force", s.grip_force, 0, 255);
  s.open_position = p.Int("open_position", s.open_position, 0, 255);
  s.close_position = p.Int("close_position", s.close_position, 0, 255);
  s.settle_s = p.Double("settle_s", s.settle_s, 0.0, 10.0);
  s.closing_axis = p.Choice("closing_axis", s.closing_axis, {"x", "y"});
  if (!s.regrasp_until_settled && p.Has("max_grasps") && s.max_grasps != 2) {
    // Without the improvement the paper's two grasps are the rule: max_grasps only bounds the loop.
    throw InputError(p.context() + ": key 'max_grasps' needs regrasp_until_settled: true");
  }
  if (s.insert_depth_m > 0 && s.insert_depth_m > s.fingertip_clearance_m - 0.002 + 1e-12) {
    throw InputError(p.context() + ": key 'insert_depth_m' (" +
                     std::to_string(s.insert_depth_m * 1000) +
                     " mm) must leave the fingertips 2 mm over the plate: at most "
                     "fingertip_clearance_m - 2 mm");
  }
  p.RejectUnknown();
  return s;
}

}  // namespace kittwin::task
