#include "task/place.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"
#include "common/log.h"
#include "task/measured_limits.h"
#include "task/task_geometry.h"

namespace kittwin::task {

PlaceParams PlaceParams::Read(const ParamSet& p, bool improved, const HandParams& hand) {
  PlaceParams s;
  if (improved) {
    s.closed_loop_place = true;
    s.max_release_raise_m = -1;  // up to the tallest placed part
    s.max_regrasp_raise_m = -1;  // up to what the part's height allows
    s.release_past_placed = true;
    s.insert_depth_m = -1;  // the fingertips a release gap over the plate
    s.place_tolerance_m = -1;          // half the box's clearance
    s.place_angle_tolerance_rad = -1;  // the turn that moves the farthest corner that much
    s.max_place_corrections = 4;
  }
  s.closed_loop_place = p.Bool("closed_loop_place", s.closed_loop_place);
  s.max_place_corrections = p.Int("max_place_corrections", s.max_place_corrections, 0, 10);
  s.max_release_raise_m = p.Double("max_release_raise_m", s.max_release_raise_m, -1.0, 0.05);
  s.max_regrasp_raise_m = p.Double("max_regrasp_raise_m", s.max_regrasp_raise_m, -1.0, 0.05);
  s.release_past_placed = p.Bool("release_past_placed", s.release_past_placed);
  s.insert_depth_m = p.Double("insert_depth_m", s.insert_depth_m, -1.0, 0.05);
  s.seated_check = p.Bool("seated_check", s.seated_check);
  s.seated_margin_m = p.Double("seated_margin_m", s.seated_margin_m, 0.0, 0.05);
  s.place_tolerance_m = p.Double("place_tolerance_m", s.place_tolerance_m, -1.0, 0.05);
  s.place_angle_tolerance_rad =
      p.Double("place_angle_tolerance_rad", s.place_angle_tolerance_rad, -1.0, 1.0);
  s.release_gap_m = p.Double("release_gap_m", s.release_gap_m, -0.05, 0.1);
  if (s.insert_depth_m < 0) {
    s.insert_depth_m = std::max(0.0, hand.fingertip_clearance_m - std::max(s.release_gap_m, 0.002));
  }
  if (s.insert_depth_m > 0 && s.insert_depth_m > hand.fingertip_clearance_m - 0.002 + 1e-12) {
    throw InputError(p.context() + ": key 'insert_depth_m' (" +
                     std::to_string(s.insert_depth_m * 1000) +
                     " mm) must leave the fingertips 2 mm over the plate: at most "
                     "fingertip_clearance_m - 2 mm");
  }
  return s;
}

namespace {
constexpr double kReleaseRaiseStep = 0.004;  // m, steps of a higher release (max_release_raise_m)
}  // namespace

PlaceVerdict JudgePlace(const Blob& seen, const Blob& hole, double height, double rotation,
                        const PlaceParams& p, double expected_gap_m) {
  PlaceVerdict v;
  v.offset_W = hole.centroid_W - seen.centroid_W;
  // Seated: its top is sunk by the whole pocket depth, within seated_margin_m, below where
  // it would stand on the plate. The depth says so more surely than the outline of a part
  // inside its own pocket's rim (its centroid reads ~2 mm off even when it is in). A part
  // tipped into the pocket with one edge on the rim is sunk by only part of the depth.
  v.sunk_m = hole.top_z_W + height - seen.top_z_W;
  v.seated = p.seated_check && v.sunk_m > std::abs(hole.step_m) - p.seated_margin_m;
  const double shift_tol =
      p.place_tolerance_m >= 0 ? p.place_tolerance_m : PlaceShiftTolerance(expected_gap_m);
  const double turn_tol = p.place_angle_tolerance_rad >= 0
                              ? p.place_angle_tolerance_rad
                              : PlaceTurnTolerance(shift_tol, hole.outline_W, hole.centroid_W);
  v.within_tolerance = v.offset_W.norm() <= shift_tol && std::abs(rotation) <= turn_tol;
  return v;
}

Placing::Placing(const TaskPorts& ports, Obstacles& obstacles, Moves& moves, Hand& hand,
                 Looks& looks, Grasping& grasping, const PlaceParams& p)
    : ports_(ports),
      obstacles_(obstacles),
      moves_(moves),
      hand_(hand),
      looks_(looks),
      grasping_(grasping),
      p_(p) {}

void Placing::Carry(Hold& h, const Blob& overview_hole, AttemptReport& a) {
  std::optional<Blob> seen_hole;
  if (!looks_.From(looks_.Above(overview_hole.centroid_W, h.yaw), "look_hole", "close_hole",
                   Looks::Feature::kHole, overview_hole.centroid_W, a, &seen_hole)) {
    return;
  }
  const Blob hole = seen_hole ? *seen_hole : overview_hole;
  if (!hand_.StillHolding(a, "carry")) return;
  const double rotation = looks_.Rotation(h.last, hole) - h.drift_turn;
  a.place_rotation_rad = rotation;
  KITTWIN_LOG(kDebug, "ICP: object " << h.object << " turns " << rotation * 180 / M_PI << " deg");
  const double yaw_p = h.yaw + rotation;
  const Eigen::Vector2d carried = CarriedOffset(h.shift, h.yaw, yaw_p);
  const Eigen::Vector2d target = hole.centroid_W - carried;
  a.place_aim_W = hole.centroid_W;
  const double tool_above_bottom = h.grasp_z - (h.last.top_z_W - h.height);
  const double release_z = hole.top_z_W + p_.release_gap_m + tool_above_bottom;
  if (Release(hole, yaw_p, target, release_z, a) != Move::kOk) return;
  // Where the part stands now, as far as the camera knows: the last check's blob, else the
  // hole's outline up to the top a part of this height would have in it.
  std::optional<PerceivedObstacle> in_box = InItsHole(h.object, hole, h.height);
  if (p_.closed_loop_place) {
    double yaw = yaw_p;
    for (int c = 0; c < p_.max_place_corrections; ++c) {
      const Loop r = Correct(h, hole, &yaw, a, &in_box);
      if (r == Loop::kEnded) return;
      if (r == Loop::kDone) break;
    }
  }
  if (in_box) obstacles_.AddPlaced(*in_box);
  a.status = AttemptStatus::kPlaced;
  a.stage = "done";
}

Move Placing::Release(const Blob& hole, double yaw, const Eigen::Vector2d& xy, double z,
                      AttemptReport& a) {
  const Pose& X_FT = ports_.cell.X_FT;
  const double approach_z = z + hand_.params().approach_height_m;
  a.place_target_W = xy;
  // The planner's hand, which kept the opening it grasped from, is as open as the release
  // will be: the fingers must clear the parts placed around the pocket there.
  if (obstacles_.placed_are_obstacles() && hand_.contact_position() >= 0) {
    ports_.motion.SetFingerPosition(hand_.BoxReleasePosition());
  }
  if (Move m =
          moves_.Free(FlangeForTool({xy.x(), xy.y(), approach_z}, yaw, X_FT), &a, "approach_hole");
      m != Move::kOk) {
    return m;
  }
  const MotionPlan down = PlanDescent(hole, xy, yaw, z, a);
  if (!down.ok()) {
    a.status = AttemptStatus::kPlanner;
    a.planner = down.outcome;
    a.stage = "descend_hole";
    a.message = down.message;
    return Move::kPlanner;
  }
  if (Move m = moves_.Execute(down, &a, "descend_hole"); m != Move::kOk) return m;
  // Let go of it in the planner's scene first: Open() looks for the widest opening whose
  // fingers clear the neighbours, and the part (by design touching the box) is not a finger.
  ports_.motion.SetHeld(std::nullopt, Pose::Identity());
  if (p_.insert_depth_m > 0) {
    // How much higher than fingertip_clearance_m over its bottom the fingers hold the part.
    const double extra = z - hole.top_z_W - p_.release_gap_m - hand_.reach_close() -
                         hand_.params().fingertip_clearance_m;
    if (Move m = Insert(xy, yaw, z - p_.release_gap_m, extra, std::abs(hole.step_m), a);
        m != Move::kOk) {
      return m;
    }
  }
  ports_.Event(TaskEvent::kBeforeRelease, a);
  hand_.Open(/*in_box=*/true);
  ports_.Event(TaskEvent::kReleased, a);
  return moves_.Line(FlangeForTool({xy.x(), xy.y(), approach_z}, yaw, X_FT), &a, "retreat");
}

MotionPlan Placing::PlanDown(const robot::JointVector& q, const Eigen::Vector2d& xy, double yaw,
                             double z, AttemptReport& a) {
  ++a.plans;
  return ports_.motion.PlanLine(q, FlangeForTool({xy.x(), xy.y(), z}, yaw, ports_.cell.X_FT));
}

MotionPlan Placing::PlanPastPlaced(const robot::JointVector& q, const Eigen::Vector2d& xy,
                                   double yaw, double z, AttemptReport& a) {
  obstacles_.HidePlaced(true);
  MotionPlan m = PlanDown(q, xy, yaw, z + 0.0, a);
  obstacles_.HidePlaced(false);
  return m;
}

double Placing::ReleaseRaiseCap(const Blob& hole) const {
  if (p_.max_release_raise_m >= 0) return p_.max_release_raise_m;
  // Raised by the tallest placed part's height over the plate, the fingertips (before the raise
  // a release gap and a fingertip clearance over the plate) clear them all by more than the
  // planner's margin: higher would meet nothing more.
  double cap = 0.0;
  for (const PerceivedObstacle& o : obstacles_.placed()) {
    cap = std::max(cap, o.z_max_m - hole.top_z_W);
  }
  return cap;
}

MotionPlan Placing::PlanDescent(const Blob& hole, const Eigen::Vector2d& xy, double yaw, double z,
                                AttemptReport& a) {
  // Next to a part that stands proud of the plate the fingers around this one may not reach
  // the release height: let go higher, by up to max_release_raise_m, rather than hit it.
  // (max_release_raise_m 0: the descent itself does not count the placed parts; the closed
  // fingers wrap the held part, and the release's narrow opening keeps clear of them.)
  const robot::JointVector q = ports_.hw.arm->GetState().q;
  const bool none_placed = obstacles_.placed().empty();
  if (p_.max_release_raise_m == 0 && !none_placed) return PlanPastPlaced(q, xy, yaw, z, a);
  const double cap = ReleaseRaiseCap(hole);
  MotionPlan down;
  for (double raise = 0.0;; raise += kReleaseRaiseStep) {
    down = PlanDown(q, xy, yaw, z + raise, a);
    if (down.ok() || none_placed || raise + kReleaseRaiseStep > cap + 1e-9) break;
    KITTWIN_LOG(kDebug,
                "descend to " << (z + raise) << " m: " << down.message << "; letting go higher");
  }
  // No height clears the placed parts (they are perceived with the planner's margin, and
  // the closed fingers wrap the held part): descend past them rather than give up.
  if (!down.ok() && !none_placed && p_.release_past_placed) {
    KITTWIN_LOG(kDebug, "descend to " << z << " m: no height up to " << cap
                                      << " m clears the placed parts; past them");
    down = PlanPastPlaced(q, xy, yaw, z, a);
  }
  return down;
}

Move Placing::Insert(const Eigen::Vector2d& xy, double yaw, double plate_z, double extra_m,
                     double depth_m, AttemptReport& a) {
  // Into the pocket before letting go: its walls then hold the part while the fingers open
  // (they open one after another and push it across by millimetres, onto the rim when it is let
  // go over the plate). The part and the plate are by design where it goes, so the box and the
  // held part are left out; the fingers, still closed on the part, are checked against the
  // parts placed around it as they are (no margin), and go less deep where they would meet one.
  std::vector<PerceivedObstacle> placed = obstacles_.placed();
  for (PerceivedObstacle& o : placed) o.margin_m = 0.0;
  ports_.motion.SetObstacles(placed);
  if (hand_.contact_position() >= 0) ports_.motion.SetFingerPosition(hand_.contact_position());
  const robot::JointVector q = ports_.hw.arm->GetState().q;
  const double now_z = (ports_.X_WF() * ports_.cell.X_FT).translation().z();
  MotionPlan in;
  const double deepest = std::max(p_.insert_depth_m, depth_m - 0.002);
  double in_z = plate_z - std::min(p_.insert_depth_m + std::max(0.0, extra_m), deepest);
  for (; in_z < now_z - 1e-3; in_z += 0.002) {
    ++a.plans;
    in = ports_.motion.PlanLine(q, FlangeForTool({xy.x(), xy.y(), in_z}, yaw, ports_.cell.X_FT));
    if (in.ok()) break;
  }
  obstacles_.Restore();
  if (!in.ok()) return Move::kOk;  // let go where it is
  KITTWIN_LOG(kDebug, "insert: " << (now_z - in_z) * 1000 << " mm down, the part "
                                 << (plate_z - in_z) * 1000 << " mm into its pocket");
  return moves_.Execute(in, &a, "insert");
}

Placing::Loop Placing::Correct(Hold& h, const Blob& hole, double* yaw, AttemptReport& a,
                               std::optional<PerceivedObstacle>* in_box) {
  const int obj = h.object;
  std::optional<Blob> seen;
  if (!looks_.From(looks_.Above(hole.centroid_W, *yaw), "check_place", "check_place",
                   Looks::Feature::kObject, hole.centroid_W, a, &seen)) {
    return Loop::kEnded;
  }
  in_box->reset();
  if (!seen) {
    KITTWIN_LOG(kDebug, "check place of object " << obj << ": nothing seen at the hole");
    return Loop::kDone;  // nothing stands out of the pocket
  }
  *in_box = Standing(obj, seen->outline_W, hole.top_z_W - std::abs(hole.step_m), seen->top_z_W);
  const double rot = looks_.Rotation(*seen, hole);
  const PlaceVerdict v = JudgePlace(*seen, hole, h.height, rot, p_, ports_.cell.expected_gap_m);
  KITTWIN_LOG(kDebug, "check place of object " << obj << ": off by " << v.offset_W.norm() * 1000
                                               << " mm, turned " << rot * 180 / M_PI
                                               << " deg, sunk " << v.sunk_m * 1000 << " mm");
  if (v.in()) return Loop::kDone;
  // Pick it up where it is (centred on what the camera sees) and put it down again.
  ++a.corrections;
  h.xy = seen->centroid_W;
  h.top_z = seen->top_z_W;
  h.support_z = seen->top_z_W - seen->step_m;  // the plate around the pocket
  h.yaw = GraspYaw(ports_.perception.PrincipalAngle(*seen), hand_.params().closing_axis, *yaw);
  if (!ClearRegrasp(h, *seen)) return Loop::kDone;
  bool again = false;
  if (grasping_.DescendAndClose(h, *seen, &again, a) != Move::kOk) return Loop::kEnded;
  if (!again) {
    hand_.Open();
    return Loop::kDone;
  }
  in_box->reset();  // in the hand again
  const double above_bottom = h.grasp_z - (seen->top_z_W - h.height);
  const double lift_z = std::max(moves_.TransitZ(), hand_.AboveToolZ(h.top_z));
  if (moves_.Line(FlangeForTool({h.xy.x(), h.xy.y(), lift_z}, h.yaw, ports_.cell.X_FT), &a,
                  "lift_correction") != Move::kOk) {
    return Loop::kEnded;
  }
  *yaw = h.yaw + rot;
  if (Release(hole, *yaw, hole.centroid_W, hole.top_z_W + p_.release_gap_m + above_bottom, a) !=
      Move::kOk) {
    return Loop::kEnded;
  }
  *in_box = InItsHole(obj, hole, h.height);
  return Loop::kAgain;
}

bool Placing::ClearRegrasp(Hold& h, const Blob& seen) {
  // Grasp it higher where the fingers would meet the parts placed around it, or leave it where
  // it is rather than knock them out of their pockets.
  if (!obstacles_.placed_are_obstacles() || obstacles_.placed().empty()) return true;
  const double base_z = h.support_z;
  const double cap = p_.max_regrasp_raise_m >= 0 ? p_.max_regrasp_raise_m
                                                 : std::numeric_limits<double>::infinity();
  for (double raise = 0.0; raise <= cap + 1e-9; raise += kReleaseRaiseStep) {
    h.support_z = base_z + raise;
    double yaw_try = h.yaw;
    if (h.support_z + 2 * hand_.params().fingertip_clearance_m > h.top_z) break;  // too little
    if (hand_.ChooseOpening(h.object, seen, h.support_z, h.xy, &yaw_try)) return true;
  }
  KITTWIN_LOG(kDebug, "correction of object " << h.object << ": no grasp clears the parts "
                                              << "placed around it; left as it is");
  h.support_z = base_z;
  obstacles_.Set(-1);
  return false;
}

std::optional<PerceivedObstacle> Placing::Standing(int obj,
                                                   const std::vector<Eigen::Vector2d>& outline,
                                                   double z_min, double z_max) const {
  return PerceivedObstacle{"placed_" + std::to_string(obj), outline, z_min, z_max,
                           obstacles_.params().placed_margin_m};
}

std::optional<PerceivedObstacle> Placing::InItsHole(int obj, const Blob& hole,
                                                    double height) const {
  const double proud_z = hole.top_z_W - std::abs(hole.step_m) + height;
  if (proud_z > hole.top_z_W) return Standing(obj, hole.outline_W, hole.top_z_W, proud_z);
  return std::nullopt;
}

}  // namespace kittwin::task
