// The place: the descent over the pocket (released higher, or past the placed parts, where its
// fingers would meet one), the insertion into the pocket, the release, and the closed loop that
// looks at the placed part and corrects it when it is neither seated nor within tolerance.
// Positions in W (m), turns about W z (rad).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/params.h"
#include "task/grasp.h"
#include "task/hand.h"
#include "task/look.h"
#include "task/moves.h"
#include "task/obstacles.h"
#include "task/task_ports.h"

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

/// What the closed loop's look says of a placed part: how far its centroid is off the hole's,
/// how far its top is sunk below where it would stand on the plate, and so whether it is in.
struct PlaceVerdict {
  Eigen::Vector2d offset_W = Eigen::Vector2d::Zero();  // hole centroid - part centroid
  double sunk_m = 0.0;
  bool seated = false;            // sunk by the pocket depth within seated_margin_m (seated_check)
  bool within_tolerance = false;  // offset and rotation within place_(angle_)tolerance
  bool in() const { return seated || within_tolerance; }  // else: pick it up and place it again
};
/// `seen`: the part as the check look saw it; `height`: its height as first seen; `rotation`:
/// ICP's turn of `seen` onto `hole` (rad).
PlaceVerdict JudgePlace(const Blob& seen, const Blob& hole, double height, double rotation,
                        const PlaceParams& p);

class Placing {
 public:
  Placing(const TaskPorts& ports, Obstacles& obstacles, Moves& moves, Hand& hand, Looks& looks,
          Grasping& grasping, const PlaceParams& p);

  /// The held part to its hole (a close look for the hole, ICP for the turn, the grasp's shift
  /// carried along), released there, then with closed_loop_place looked at and corrected. The
  /// attempt ends kPlaced at "done", or where a step failed.
  void Carry(Hold& h, const Blob& overview_hole, AttemptReport& a);

 private:
  enum class Loop { kAgain, kDone, kEnded };
  /// Approach over (xy, yaw), descend to the tool point height z, insert, open, retreat.
  Move Release(const Blob& hole, double yaw, const Eigen::Vector2d& xy, double z, AttemptReport& a);
  /// The descent to z, let go higher (max_release_raise_m) or past the placed parts
  /// (release_past_placed) where the fingers would meet one.
  MotionPlan PlanDescent(const Eigen::Vector2d& xy, double yaw, double z, AttemptReport& a);
  MotionPlan PlanDown(const robot::JointVector& q, const Eigen::Vector2d& xy, double yaw, double z,
                      AttemptReport& a);
  MotionPlan PlanPastPlaced(const robot::JointVector& q, const Eigen::Vector2d& xy, double yaw,
                            double z, AttemptReport& a);
  /// insert_depth_m: the held part, over its pocket with its bottom at plate_z (the plate top),
  /// lowered into it by up to that depth, less where the fingers would meet a placed part.
  /// `extra_m`: how much higher than fingertip_clearance_m over the part's bottom the fingers
  /// hold it (a raised grasp): that much deeper, within the pocket's `depth_m`.
  Move Insert(const Eigen::Vector2d& xy, double yaw, double plate_z, double extra_m, double depth_m,
              AttemptReport& a);
  /// One round of the closed loop: look at the hole, judge, and pick the part up and place it
  /// again where it is not in. *yaw: the tool's yaw of the last release; *in_box: what stands.
  Loop Correct(Hold& h, const Blob& hole, double* yaw, AttemptReport& a,
               std::optional<PerceivedObstacle>* in_box);
  /// The parts placed before stand around it: a correction's grasp raised (max_regrasp_raise_m)
  /// until its fingers clear them; false (the part left as it is) when none does.
  bool ClearRegrasp(Hold& h, const Blob& seen);
  /// What stands out of the box where the part went, as an obstacle for the later attempts.
  std::optional<PerceivedObstacle> Standing(int obj, const std::vector<Eigen::Vector2d>& outline,
                                            double z_min, double z_max) const;
  /// The hole's outline up to the top a part of this height would have in it (none when it
  /// would not stand out of the plate).
  std::optional<PerceivedObstacle> InItsHole(int obj, const Blob& hole, double height) const;

  const TaskPorts& ports_;
  Obstacles& obstacles_;
  Moves& moves_;
  Hand& hand_;
  Looks& looks_;
  Grasping& grasping_;
  const PlaceParams& p_;
};

}  // namespace kittwin::task
