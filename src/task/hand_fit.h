// What the improved strategy derives from the hand's own geometry (its pads, robot::FingerPadsOf)
// and a part as perceived, where a fixed threshold would be sized on one part set: the grasp
// mode, and how much of a pad must stay on a part grasped higher. Metres, frame T of the tool
// point (x: finger A's side, the closing axis; y: fingers B and C apart); nothing throws.
#pragma once

#include "robot/gripper_geometry.h"

namespace kittwin::task {

/// The pads' layout that decides a grasp mode.
struct PadLayout {
  double bc_centre_span_m = 0;  // basic mode: the centres of B's and C's pads apart (along y)
  double pinch_opening_m = 0;   // pinch mode, opened: finger A's pad face to B's and C's (along x)
};

/// From the pads in basic mode and in pinch mode at the hand's widest opening.
PadLayout PadLayoutOf(const robot::FingerPads& basic, const robot::FingerPads& pinch_open);

/// Pinch for a part `length_along_m` long along its principal axis (the direction B and C stand
/// apart in) and `width_across_m` across it (the closing direction): in basic mode B and C bear
/// on it with at least half of each pad only when it reaches across their centres
/// (length >= bc_centre_span_m); a shorter part is pinched when its width fits between the
/// pinch mode's opened pads. Basic otherwise.
bool PinchFor(const PadLayout& pads, double width_across_m, double length_along_m);

/// How far under a part's top the fingertips must stay in a raised grasp: half the length of
/// finger A's pad along the tool axis (z), so that at least half of it bears on the part.
double RaisedGraspHold(const robot::FingerPads& pads);

}  // namespace kittwin::task
