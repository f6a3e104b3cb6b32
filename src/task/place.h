// The place: the descent over the pocket (released higher, or past the placed parts, where its
// fingers would meet one), the insertion into the pocket, the release, and the closed loop that
// looks at the placed part and corrects it when it is neither seated nor within tolerance.
// Positions in W (m), turns about W z (rad).
#pragma once

#include "common/params.h"
#include "task/hand.h"

namespace kittwin::task {

struct PlaceParams {
  bool closed_loop_place = false;  // look at the placed part and correct it
  int max_place_corrections = 0;
  double max_release_raise_m = 0.0;  // when the fingers would meet one: release higher, up to this
  double max_regrasp_raise_m = 0.0;  //   and a correction's grasp higher over the plate, up to this
  bool release_past_placed = false;  //   no height clears them: descend past them all the same
  // After the descent over the pocket, lower the part this far below the plate top before
  // letting go (the fingers checked against the placed parts only; less where they would meet
  // one): the pocket's walls then hold it while the fingers open. At most
  // fingertip_clearance_m - 2 mm, so that the fingertips stay over the plate.
  double insert_depth_m = 0.0;
  bool seated_check = true;           // closed loop: a part whose top is sunk is in
  double seated_margin_m = 0.002;     //   (sunk by the pocket depth less this margin)
  double place_tolerance_m = 0.0012;  // closed loop: centroid offset that triggers a correction
  double place_angle_tolerance_rad = 0.03;  // closed loop: rotation that triggers a correction
  double release_gap_m = 0.003;             // part bottom above the box top when released
  /// Declared keys: the field names; InputError for an insert_depth_m deeper than the hand's
  /// fingertip_clearance_m - 2 mm. `improved`: the closed loop with 4 corrections, releases up to
  /// 12 mm higher or past the placed parts, 5 mm into the pocket.
  static PlaceParams Read(const ParamSet& p, bool improved, const HandParams& hand);
};

}  // namespace kittwin::task
