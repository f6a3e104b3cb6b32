// The hand: how wide it opens (preshape: only as wide as the perceived scene allows), its modes
// (pinch for a narrow part), closing on a part, and where a release opens to (release_margin
// beyond the contact; box_release_margin over its pocket). Finger positions are counts (0 open
// .. 255 closed); heights in W z (m).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "common/params.h"
#include "hw/gripper.h"
#include "task/hand_fit.h"
#include "task/obstacles.h"
#include "task/task_ports.h"

namespace kittwin::task {

struct HandParams {
  std::string gripper_mode = "basic";  // basic | pinch | wide
  // A part seen narrower than this across its principal axis is grasped in pinch mode, the
  // others in gripper_mode (0: always gripper_mode). In basic mode a small part touches only the
  // inner edges of fingers B and C and turns in the hand when the wrist turns. < 0 (improved):
  // from the pads and the part's extents as perceived (hand_fit.h PinchFor).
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
  /// Declared keys: the field names. `improved`: preshape with turns, pinch from the pads, the
  /// narrow box release (25 counts), check_hold.
  static HandParams Read(const ParamSet& p, bool improved);
};

class Hand {
 public:
  Hand(const TaskPorts& ports, Obstacles& obstacles, const HandParams& p);

  /// The finger position the hand opens to from now on, and the reaches that go with it.
  void SetOpening(int position);
  /// Preshape (improved): the widest opening, and finger A's side (*yaw or *yaw + pi), whose
  /// grasp and approach poses above `target` are free with the target itself an obstacle.
  /// True when an opening (and finger side) clears the perceived scene (or preshape is off).
  bool ChooseOpening(int obj, const Blob& target, double support_z, const Eigen::Vector2d& xy,
                     double* yaw);
  /// Opens the hand. `in_box`: letting go of a part over its pocket, where the parts placed
  /// before stand close around and the fingers' sweep (not only where they end) may reach them:
  /// only box_release_margin counts beyond the contact, when placed_as_obstacles is on.
  void Open(bool in_box = false);
  /// Closes on the part; true when at least two fingers report contact.
  bool Close();
  /// Switches the gripper (and the planner's model of it) to `mode` unless it is in it: the
  /// scissor axis moves with the hand open, mode_change_s of waiting.
  void UseMode(hw::GripperMode mode);
  hw::GripperMode BaseMode() const;
  /// pinch for a part seen narrower than pinch_below_width_m across its axis (when that is on),
  /// or (< 0) where PinchFor says so for the pads of open_position (none known: gripper_mode).
  void UseModeFor(int obj, const Blob& b, std::optional<double> axis);
  /// After a narrow release in the box the nearly closed fingers hang in the wrist camera's
  /// view of a close look at a small part: open the hand again first (where that is free).
  void ReopenAfterNarrowRelease();
  /// Where a release over a pocket opens to: box_release_margin counts beyond the contact.
  int BoxReleasePosition() const;
  /// How much higher than the tool point z a release at (xy, yaw) would have to let go for its
  /// fingers, at the last grasp's closing opened to the box release, to clear the placed parts:
  /// 0, 2 mm, ... up to `max` (more than `max` when none clears).
  double PredictReleaseRaise(const Eigen::Vector2d& xy, double yaw, double z, double max);
  /// Half of finger A's pad along the tool axis at the last contact (hand_fit.h
  /// RaisedGraspHold); infinite (no raised grasp) when the motion port has no gripper model.
  double RaisedGraspHold();
  /// With check_hold: true if at least two fingers report contact (gDT 2); else the attempt is
  /// marked grasp lost at `stage` and false returned.
  bool StillHolding(AttemptReport& a, const std::string& stage);
  /// Tool point height that keeps the open fingertips approach_height_m over a top at top_z.
  double AboveToolZ(double top_z) const;
  /// Tool point height of a grasp: the closing fingertips fingertip_clearance_m over support_z.
  double GraspToolZ(double support_z) const;

  int opening() const { return opening_; }
  double reach_close() const { return reach_close_; }
  int contact_position() const { return contact_position_; }  // the last close's, until opened
  int last_contact() const { return last_contact_; }          //   the same, kept after
  const HandParams& params() const { return p_; }

 private:
  void Command(int position);  // moves the fingers there and waits for them to settle
  std::optional<PadLayout> Pads();  // the pads' layout at open_position, once (none: no model)

  const TaskPorts& ports_;
  Obstacles& obstacles_;
  const HandParams& p_;
  double reach_open_ = 0.0, reach_close_ = 0.0;  // fingers beyond the tool point (Motion)
  int opening_ = 0;                              // finger position the hand opens to
  std::optional<hw::GripperMode> mode_;          // the gripper's mode, once set
  int contact_position_ = -1;                    // where the last close stopped (counts)
  int last_contact_ = -1;                        //   the same, kept after the release
  bool narrow_release_ = false;                  // the hand was last opened only just free
  int hand_position_ = 0;                        // where Open() last put the fingers (counts)
  std::optional<PadLayout> pads_;                // Pads(), once known
};

}  // namespace kittwin::task
