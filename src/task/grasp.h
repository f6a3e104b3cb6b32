// The grasp: every grasp from the same pose, released and looked at again until a release no
// longer moves the part (improved: regrasp_until_settled; paper: two grasps), the drift a part
// that still moves is expected to make in the final grasp, and the final grasp raised where its
// release over the pocket would otherwise have to be. Positions in W (m), turns about W z (rad).
#pragma once

#include "common/params.h"

namespace kittwin::task {

struct GraspParams {
  bool regrasp_until_settled = false;  // grasp again until the measured shift < threshold
  double regrasp_threshold_m = 0.0015;
  int max_grasps = 2;  // grasps before the final one counts (paper: exactly 2)
  // A part the last measuring grasp still moved (more than the threshold) is expected to move
  // on by this fraction of that move, and turn by as much, in the final grasp (0: off).
  double grasp_drift_fraction = 0.0;
  // Before the final grasp, the release over the pocket is predicted (the hole's overview, the
  // rotation and the last grasp's closing): where its closed fingers would meet a placed part,
  // the part is grasped higher by what the release would be raised, up to this, and never with
  // the fingertips less than raised_grasp_hold_m under its top: the release then stays low.
  double max_grasp_raise_m = 0.0;
  double raised_grasp_hold_m = 0.015;
  /// Declared keys: the field names; InputError for max_grasps other than 2 without
  /// regrasp_until_settled. `improved`: up to 4 grasps, drift 0.5, raised by up to 12 mm.
  static GraspParams Read(const ParamSet& p, bool improved);
};

}  // namespace kittwin::task
