#include "task/hand.h"

#include <cmath>

namespace kittwin::task {

HandParams HandParams::Read(const ParamSet& p, bool improved) {
  HandParams s;
  if (improved) {
    s.box_release_margin = 25;
    s.preshape_fingers = true;
    s.preshape_turn_step_rad = 15 * M_PI / 180;
    s.preshape_max_turn_rad = 30 * M_PI / 180;
    s.pinch_below_width_m = 0.05;
    s.check_hold = true;
  }
  s.preshape_fingers = p.Bool("preshape_fingers", s.preshape_fingers);
  s.approach_position = p.Int("approach_position", s.approach_position, 0, 254);
  s.preshape_step = p.Int("preshape_step", s.preshape_step, 1, 255);
  s.preshape_turn_step_rad =
      p.Double("preshape_turn_step_rad", s.preshape_turn_step_rad, 0.0, M_PI / 2);
  s.preshape_max_turn_rad =
      p.Double("preshape_max_turn_rad", s.preshape_max_turn_rad, 0.0, M_PI / 2);
  s.release_margin = p.Int("release_margin", s.release_margin, 0, 255);
  s.box_release_margin = p.Int("box_release_margin", s.box_release_margin, 0, 255);
  s.check_hold = p.Bool("check_hold", s.check_hold);
  s.approach_height_m = p.Double("approach_height_m", s.approach_height_m, 0.005, 0.5);
  s.fingertip_clearance_m = p.Double("fingertip_clearance_m", s.fingertip_clearance_m, 0.0, 0.1);
  s.gripper_mode = p.Choice("gripper_mode", s.gripper_mode, {"basic", "pinch", "wide"});
  s.pinch_below_width_m = p.Double("pinch_below_width_m", s.pinch_below_width_m, 0.0, 0.5);
  s.mode_change_s = p.Double("mode_change_s", s.mode_change_s, 0.0, 10.0);
  s.grip_speed = p.Int("grip_speed", s.grip_speed, 0, 255);
  s.grip_force = p.Int("grip_force", s.grip_force, 0, 255);
  s.open_position = p.Int("open_position", s.open_position, 0, 255);
  s.close_position = p.Int("close_position", s.close_position, 0, 255);
  s.settle_s = p.Double("settle_s", s.settle_s, 0.0, 10.0);
  s.closing_axis = p.Choice("closing_axis", s.closing_axis, {"x", "y"});
  return s;
}

}  // namespace kittwin::task
