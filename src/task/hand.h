// The hand: how wide it opens (preshape: only as wide as the perceived scene allows), its modes
// (pinch for a narrow part), closing on a part, and where a release opens to (release_margin
// beyond the contact; box_release_margin over its pocket). Finger positions are counts (0 open
// .. 255 closed); heights in W z (m).
#pragma once

#include <string>

#include "common/params.h"

namespace kittwin::task {

struct HandParams {
  std::string gripper_mode = "basic";  // basic | pinch | wide
  // A part seen narrower than this across its principal axis is grasped in pinch mode, the
  // others in gripper_mode (0: always gripper_mode; improved: 50 mm). In basic mode a small part
  // touches only the inner edges of fingers B and C and turns in the hand when the wrist turns.
  double pinch_below_width_m = 0.0;
  double mode_change_s = 1.0;  // wait after a mode change (the scissor axis moves)
  int grip_speed = 128, grip_force = 60, open_position = 0, close_position = 255;
  double settle_s = 0.3;           // wait after the fingers stop
  std::string closing_axis = "x";  // flange axis along which the fingers close (x: finger A)
  // Preshape: open the hand only as wide as the perceived scene allows: the widest of
  // open_position, +preshape_step, ... up to approach_position whose grasp pose is collision-free
  // with the target part itself an obstacle (else open_position). No opening clears: turn the
  // grasp off the axis by preshape_turn_step_rad, up to preshape_max_turn_rad (improved: 15, 30
  // degrees).
  bool preshape_fingers = false;
  int approach_position = 150;
  int preshape_step = 15;
  double preshape_turn_step_rad = 0.0;
  double preshape_max_turn_rad = 0.0;
  int release_margin = 60;               // a release opens this many counts beyond the contact
  int box_release_margin = 60;           // over its pocket, with placed_as_obstacles: this many
  double approach_height_m = 0.04;       // fingertips above an object's top before descending
  double fingertip_clearance_m = 0.008;  // fingertips above the surface a part stands on when
                                         //   grasping (the fingers' lowest point over the closing)
  bool check_hold = false;  // after the lift and the hole's look: do the fingers still hold it?
  /// Declared keys: the field names. `improved`: preshape with turns, pinch below 50 mm, the
  /// narrow box release (25 counts), check_hold.
  static HandParams Read(const ParamSet& p, bool improved);
};

}  // namespace kittwin::task
