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
  // When the fingers would meet a placed part: release higher, up to max_release_raise_m (0: the
  // descent does not count the placed parts; < 0, improved: up to the tallest placed part's top
  // over the plate, where nothing is left to meet), and a correction's grasp higher over the
  // plate, up to max_regrasp_raise_m (< 0, improved: no cap but the part's own height, which
  // must leave two fingertip clearances under its top).
  double max_release_raise_m = 0.0;
  double max_regrasp_raise_m = 0.0;
  bool release_past_placed = false;  //   no height clears them: descend past them all the same
  // After the descent over the pocket, lower the part this far below the plate top before
  // letting go (the fingers checked against the placed parts only; less where they would meet
  // one): the pocket's walls then hold it while the fingers open. At most
  // fingertip_clearance_m - 2 mm, so that the fingertips stay over the plate. < 0 (improved):
  // fingertip_clearance_m - release_gap_m (at least 2 mm), which leaves the fingertips as high
  // over the plate as a release's gap leaves a part's bottom (5 mm in the paper cell).
  double insert_depth_m = 0.0;
  bool seated_check = true;           // closed loop: a part whose top is sunk is in
  double seated_margin_m = 0.002;     //   (sunk by the pocket depth less this margin)
  // Closed loop: the centroid offset and the rotation beyond which a part that is not seated is
  // corrected. < 0 (improved): half the box's clearance per side, and the turn that moves the
  // hole outline's farthest point that much (measured_limits.h PlaceShiftTolerance,
  // PlaceTurnTolerance).
  double place_tolerance_m = 0.0012;
  double place_angle_tolerance_rad = 0.03;
  double release_gap_m = 0.003;             // part bottom above the box top when released
  /// Declared keys: the field names; InputError for an insert_depth_m deeper than the hand's
  /// fingertip_clearance_m - 2 mm. `improved`: the closed loop with 4 corrections, releases
  /// higher or past the placed parts, into the pocket, each limit derived (< 0).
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
/// ICP's turn of `seen` onto `hole` (rad); `expected_gap_m`: the box's clearance per side (for
/// the derived tolerances).
PlaceVerdict JudgePlace(const Blob& seen, const Blob& hole, double height, double rotation,
                        const PlaceParams& p, double expected_gap_m);

class Placing {
 public:
  Placing(const TaskPorts& ports, Obstacles& obstacles, Moves& moves, Hand& hand, Looks& looks,
          Grasping& grasping, const PlaceParams& p);

  /// The held part to its hole (a close look for the hole, ICP for the turn, the grasp's shift
  /// carried along), released there, then with closed_loop_place looked at and corrected. The
  /// attempt ends kPlaced at "done", or where a step failed.
  void Carry(Hold& h, const Blob& overview_hole, AttemptReport& a);
  /// How much higher than planned a release over `hole` may let go (max_release_raise_m, or
  /// derived from the parts placed so far).
  double ReleaseRaiseCap(const Blob& hole) const;

 private:
  enum class Loop { kAgain, kDone, kEnded };
  /// Approach over (xy, yaw), descend to the tool point height z, insert, open, retreat.
  Move Release(const Blob& hole, double yaw, const Eigen::Vector2d& xy, double z, AttemptReport& a);
  /// The descent to z, let go higher (max_release_raise_m) or past the placed parts
  /// (release_past_placed) where the fingers would meet one.
  MotionPlan PlanDescent(const Blob& hole, const Eigen::Vector2d& xy, double yaw, double z,
                         AttemptReport& a);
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
