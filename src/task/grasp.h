// The grasp: every grasp from the same pose, released and looked at again until a release no
// longer moves the part (improved: regrasp_until_settled; paper: two grasps), the drift a part
// that still moves is expected to make in the final grasp, and the final grasp raised where its
// release over the pocket would otherwise have to be. Positions in W (m), turns about W z (rad).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "common/params.h"
#include "task/hand.h"
#include "task/look.h"
#include "task/moves.h"
#include "task/obstacles.h"
#include "task/task_ports.h"

namespace kittwin::task {

struct GraspParams {
  bool regrasp_until_settled = false;  // grasp again until the measured shift < threshold
  double regrasp_threshold_m = 0.0015;
  int max_grasps = 2;  // grasps before the final one counts (paper: exactly 2)
  // regrasp_threshold_m < 0: the smallest move two close looks tell apart
  // (measured_limits.h SettledShift of the pixel's footprint at the part's top).
  // A part the last measuring grasp still moved (more than the threshold) is expected to move
  // on by this fraction of that move, and turn by as much, in the final grasp (0: off; < 0:
  // the ratio of its last two moves, measured_limits.h DriftFraction).
  double grasp_drift_fraction = 0.0;
  // Before the final grasp, the release over the pocket is predicted (the hole's overview, the
  // rotation and the last grasp's closing): where its closed fingers would meet a placed part,
  // the part is grasped higher by what the release would be raised, up to this, and never with
  // the fingertips less than raised_grasp_hold_m under its top: the release then stays low.
  // max_grasp_raise_m < 0 (improved): no cap but that hold (the part's perceived height bounds
  // it); raised_grasp_hold_m < 0 (improved): half of finger A's pad (hand_fit.h RaisedGraspHold).
  double max_grasp_raise_m = 0.0;
  double raised_grasp_hold_m = 0.015;
  /// Declared keys: the field names; InputError for max_grasps other than 2 without
  /// regrasp_until_settled. `improved`: up to 4 grasps, drift 0.5, raised as the pads allow.
  static GraspParams Read(const ParamSet& p, bool improved);
};

/// The part as the grasps find it: where the tool point grasps it, the heights its last look
/// saw, and where its centroid stands from the tool point. The place's corrections update it.
struct Hold {
  int object = -1;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();     // the tool point's xy in every grasp
  double yaw = 0.0;                                 // the tool's yaw in every grasp
  double height = 0.0;                              // the part's height, as first seen
  double top_z = 0.0, support_z = 0.0;              // its top and the surface it stands on (W z)
  double grasp_z = 0.0;                             // the tool point's height in the last grasp
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();  // centroid - tool point (W), with the drift
  Blob last;                                        // the last look at it
  double drift_turn = 0.0;  // the turn the final grasp is expected to give it (rad)
};

class Grasping {
 public:
  Grasping(const TaskPorts& ports, Obstacles& obstacles, Moves& moves, Hand& hand, Looks& looks,
           const GraspParams& p);

  /// The grasp of what the close look saw: across its principal axis (the mode set for it).
  Hold Begin(int obj, const Blob& seen, double look_yaw);
  /// The measuring grasps from the same pose, each released and looked at again from X_look;
  /// false when the attempt ended.
  bool Measure(Hold& h, const Pose& X_look, AttemptReport& a);
  /// The final grasp raised (max_grasp_raise_m) where its release over `hole` (release_gap_m
  /// over its top) would have to be raised to clear the placed parts (up to max_raise_m,
  /// Placing::ReleaseRaiseCap).
  void RaiseForRelease(Hold& h, const Blob& hole, double release_gap_m, double max_raise_m);
  /// The final grasp and the lift to the transit height; false when the attempt ended.
  bool Final(Hold& h, AttemptReport& a);
  /// Approach, descend and close on `target` from h's pose (preshaped); *held: the fingers hold.
  Move DescendAndClose(Hold& h, const Blob& target, bool* held, AttemptReport& a);

 private:
  struct Looked;
  void Update(Hold& h, const Blob& again, Looked& l, AttemptReport& a);

  const TaskPorts& ports_;
  Obstacles& obstacles_;
  Moves& moves_;
  Hand& hand_;
  Looks& looks_;
  const GraspParams& p_;
};

}  // namespace kittwin::task
