// The kitting strategy's switches and settings (the scene's `strategy:` section, keys as the
// field names). `paper` is the published strategy; `improved` turns on every improvement, and
// each one can be switched alone in the scene or with --set strategy.<key>=<value>; keys under
// `paper:` / `improved:` apply to that strategy only.
// FromParamSet throws InputError naming the key for a bad value or an unknown key.
#pragma once

#include <string>

#include "common/params.h"

namespace kittwin::task {

struct StrategyParams {
  std::string name = "paper";
  // --- the improvements (paper: all off) ---
  bool global_matching = false;        // Hungarian assignment instead of greedy
  bool robust_icp = false;             // ICP with a sweep of starts instead of none
  bool regrasp_until_settled = false;  // grasp again until the measured shift < threshold
  double regrasp_threshold_m = 0.0015;
  int max_grasps = 2;               // grasps before the final one counts (paper: exactly 2)
  // A part the last measuring grasp still moved (more than the threshold) is expected to move
  // on by this fraction of that move, and turn by as much, in the final grasp (0: off).
  double grasp_drift_fraction = 0.0;
  bool check_trajectories = false;  // re-check every plan, re-plan with new seeds on failure
  int max_replans = 0;
  bool closed_loop_place = false;  // look at the placed part and correct it
  int max_place_corrections = 0;
  bool placed_as_obstacles = false;  // what stands out of the box where parts went is an obstacle
  double placed_margin_m = -1;       //   grown by this (< 0: planning.obstacle_margin_m)
  double max_release_raise_m = 0.0;  // when the fingers would meet one: release higher, up to this
  double max_regrasp_raise_m = 0.0;  //   and a correction's grasp higher over the plate, up to this
  bool release_past_placed = false;  //   no height clears them: descend past them all the same
  // Before the final grasp, the release over the pocket is predicted (the hole's overview, the
  // rotation and the last grasp's closing): where its closed fingers would meet a placed part,
  // the part is grasped higher by what the release would be raised, up to this, and never with
  // the fingertips less than raised_grasp_hold_m under its top: the release then stays low.
  double max_grasp_raise_m = 0.0;
  double raised_grasp_hold_m = 0.015;
  // The parts in the order of how far they will stand out of the plate (perceived height less
  // the matched pocket's depth), lowest first, instead of the random order.
  bool place_lowest_first = false;
  // After the descent over the pocket, lower the part this far below the plate top before
  // letting go (the fingers checked against the placed parts only; less where they would meet
  // one): the pocket's walls then hold it while the fingers open. At most
  // fingertip_clearance_m - 2 mm, so that the fingertips stay over the plate.
  double insert_depth_m = 0.0;
  int max_relooks = 0;       // close look found nothing: look again with the hand turned 90 degrees
  bool check_hold = false;   // after the lift and the hole's look: do the fingers still hold it?
  int max_pick_retries = 0;  // a part lost on the way: look where it was and try it again
  // No plan reaches a part before the hand touches it (its neighbours on the table stand where
  // every grasp's fingers would be): try it again once, after the others.
  bool defer_blocked_picks = false;
  bool preshape_fingers = false;  // open the hand only as wide as the perceived scene allows:
  int approach_position = 150;    //   the widest of open_position, +preshape_step, ... up to
  int release_margin = 60;        // a release opens this many counts beyond the contact
  int box_release_margin = 60;    //   (over its pocket, with placed_as_obstacles: this many)
  int preshape_step = 15;         //   approach_position whose grasp pose is collision-free with
                                  //   the target part itself an obstacle (else open_position)
  double preshape_turn_step_rad = 0.0;  // no opening clears: turn the grasp off the axis by
  double preshape_max_turn_rad = 0.0;   //   this step, up to this (improved: 15, 30 degrees)
  bool escape_up = false;          // a start in collision: straight up first (KittingTask::Escape)
  bool seated_check = true;        // closed loop: a part whose top is sunk is in
  double seated_margin_m = 0.002;  //   (sunk by the pocket depth less this margin)
  double place_tolerance_m = 0.0012;  // closed loop: centroid offset that triggers a correction
  double place_angle_tolerance_rad = 0.03;  // closed loop: rotation that triggers a correction
  // --- geometry of the moves ---
  double close_look_height_m = 0.66;     // camera above the table top for close looks
  double overview_height_m = 0.95;       // camera above the table top when no view is named
  double transit_height_m = 0.30;        // tool point above the table top between stations
  double approach_height_m = 0.04;       // fingertips above an object's top before descending
  double fingertip_clearance_m = 0.008;  // fingertips above the surface a part stands on when
                                         //   grasping (the fingers' lowest point over the closing)
  double release_gap_m = 0.003;          // part bottom above the box top when released
  double search_radius_m = 0.04;         // a close look accepts the blob nearest the expected point
  std::string parts_view = "parts_overview";
  std::string box_view = "box_overview";
  // --- gripper ---
  std::string gripper_mode = "basic";  // basic | pinch | wide
  // A part seen narrower than this across its principal axis is grasped in pinch mode, the
  // others in gripper_mode (0: always gripper_mode; improved: 50 mm). In basic mode a small part
  // touches only the inner edges of fingers B and C and turns in the hand when the wrist turns.
  double pinch_below_width_m = 0.0;
  double mode_change_s = 1.0;  // wait after a mode change (the scissor axis moves)
  int grip_speed = 128, grip_force = 60, open_position = 0, close_position = 255;
  double settle_s = 0.3;           // wait after the fingers stop
  std::string closing_axis = "x";  // flange axis along which the fingers close (x: finger A)

  /// Defaults of `strategy` ("paper" or "improved"; InputError otherwise) overridden by the
  /// section's bare keys, then by its "<strategy>.key" keys (a nested `paper:` or `improved:`
  /// map in the scene), then RejectUnknown().
  static StrategyParams FromParamSet(const std::string& strategy, const ParamSet& section);

 private:
  static StrategyParams Build(const std::string& strategy, const ParamSet& effective);
};

}  // namespace kittwin::task
