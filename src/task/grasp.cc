#include "task/grasp.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/log.h"
#include "task/measured_limits.h"
#include "task/task_geometry.h"

namespace kittwin::task {

GraspParams GraspParams::Read(const ParamSet& p, bool improved) {
  GraspParams s;
  if (improved) {
    s.regrasp_until_settled = true;
    s.max_grasps = 4;
    // The derived threshold and drift (-1) are opt-in: with both, 9 iterations of paper_cell
    // placed 54/63 against 61/63 (docs/experiments.md, 2026-12-21).
    s.grasp_drift_fraction = 0.5;
    s.max_grasp_raise_m = -1;    // as high as the hold allows
    s.raised_grasp_hold_m = -1;  // half of finger A's pad
  }
  s.regrasp_until_settled = p.Bool("regrasp_until_settled", s.regrasp_until_settled);
  s.regrasp_threshold_m = p.Double("regrasp_threshold_m", s.regrasp_threshold_m, -1.0, 0.05);
  s.max_grasps = p.Int("max_grasps", s.max_grasps, 1, 10);
  s.grasp_drift_fraction = p.Double("grasp_drift_fraction", s.grasp_drift_fraction, -1.0, 1.0);
  s.max_grasp_raise_m = p.Double("max_grasp_raise_m", s.max_grasp_raise_m, -1.0, 0.05);
  s.raised_grasp_hold_m = p.Double("raised_grasp_hold_m", s.raised_grasp_hold_m, -1.0, 0.1);
  if (!s.regrasp_until_settled && p.Has("max_grasps") && s.max_grasps != 2) {
    // Without the improvement the paper's two grasps are the rule: max_grasps only bounds the loop.
    throw InputError(p.context() + ": key 'max_grasps' needs regrasp_until_settled: true");
  }
  return s;
}

namespace {
constexpr double kMaxDriftTurn = 0.26;  // rad: a larger turn between two looks is not a drift
}  // namespace

// What the measuring grasps' looks have seen so far.
struct Grasping::Looked {
  Eigen::Vector2d seen_xy;        // the centroid at the last look
  std::optional<Blob> prev_look;  // the last look after a grasp (the first look does not count)
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();  // the final grasp's expected move
  Eigen::Vector2d moved = Eigen::Vector2d::Zero();  // the last grasp's move (none: zero)
  bool settled = false;  // the last release moved it less than the threshold
};

Grasping::Grasping(const TaskPorts& ports, Obstacles& obstacles, Moves& moves, Hand& hand,
                   Looks& looks, const GraspParams& p)
    : ports_(ports), obstacles_(obstacles), moves_(moves), hand_(hand), looks_(looks), p_(p) {}

Hold Grasping::Begin(int obj, const Blob& b, double look_yaw) {
  // Heights of the tool point: the fingertips (the hand's reaches beyond it) stay
  // approach_height_m over a part's top above it, and fingertip_clearance_m over the surface the
  // part stands on when grasping.
  Hold h;
  h.object = obj;
  h.xy = b.centroid_W;
  const std::optional<double> axis = ports_.perception.PrincipalAngle(b);
  h.yaw = GraspYaw(axis, hand_.params().closing_axis, look_yaw);
  hand_.UseModeFor(obj, b, axis);
  h.height = std::max(0.002, b.step_m);
  h.top_z = b.top_z_W;
  h.support_z = b.top_z_W - b.step_m;  // the table around it, as seen
  h.last = b;
  return h;
}

Move Grasping::DescendAndClose(Hold& h, const Blob& target, bool* held, AttemptReport& a) {
  const int before = hand_.opening();
  hand_.ChooseOpening(h.object, target, h.support_z, h.xy, &h.yaw);
  if (hand_.opening() != before) hand_.Open();
  h.grasp_z = hand_.GraspToolZ(h.support_z);
  const Pose& X_FT = ports_.cell.X_FT;
  if (Move m =
          moves_.Free(FlangeForTool({h.xy.x(), h.xy.y(), hand_.AboveToolZ(h.top_z)}, h.yaw, X_FT),
                      &a, "approach_object");
      m != Move::kOk) {
    return m;
  }
  if (Move m = moves_.Line(FlangeForTool({h.xy.x(), h.xy.y(), h.grasp_z}, h.yaw, X_FT), &a,
                           "descend_object");
      m != Move::kOk) {
    return m;
  }
  *held = hand_.Close();
  ++a.grasps;
  ports_.Event(TaskEvent::kGraspClosed, a);
  return Move::kOk;
}

bool Grasping::Measure(Hold& h, const Pose& X_look, AttemptReport& a) {
  // Every grasp is made from the same pose: the part settles where that grasp's closing puts
  // it, and a release that no longer moves it (improved: less than regrasp_threshold_m since the
  // previous look; paper: after one) shows where the final grasp from that pose will hold it.
  // (Centring the next grasp on the part instead would start a new closing slip that no look
  // measures.)
  const int final_at = p_.regrasp_until_settled ? p_.max_grasps : 2;
  hand_.Open();
  Looked l;
  l.seen_xy = h.last.centroid_W;
  while (true) {
    bool held = false;
    if (DescendAndClose(h, h.last, &held, a) != Move::kOk) return false;
    hand_.Open();
    if (moves_.Line(
            FlangeForTool({h.xy.x(), h.xy.y(), hand_.AboveToolZ(h.top_z)}, h.yaw, ports_.cell.X_FT),
            &a, "lift_empty") != Move::kOk) {
      return false;
    }
    std::optional<Blob> again;
    if (!looks_.From(X_look, "look_again", "look_again", Looks::Feature::kObject, h.xy, a, &again))
      return false;
    ports_.Event(TaskEvent::kFirstReleaseDone, a);
    if (!again) {
      a.status = AttemptStatus::kNotSeen;
      a.stage = "look_again";
      return false;
    }
    Update(h, *again, l, a);
    if (!p_.regrasp_until_settled || l.settled || a.grasps + 1 >= final_at) break;
  }
  if (l.drift.norm() > 0 || h.drift_turn != 0.0) {
    KITTWIN_LOG(kDebug, "object " << h.object << " still moves with each grasp: the final one is "
                                  << "expected to move it " << l.drift.norm() * 1000 << " mm more, "
                                  << "turn it " << h.drift_turn * 180 / M_PI << " deg");
  }
  h.shift += l.drift;
  return true;
}

void Grasping::Update(Hold& h, const Blob& again, Looked& l, AttemptReport& a) {
  const Eigen::Vector2d moved = again.centroid_W - l.seen_xy;  // by this grasp and release
  a.slip_measured_W = moved;
  const double threshold = p_.regrasp_threshold_m >= 0
                               ? p_.regrasp_threshold_m
                               : SettledShift(looks_.PixelFootprint(again.top_z_W));
  l.settled = moved.norm() <= threshold;
  // grasp_drift_fraction: a part that each closing still moves (the loop ends unsettled) is
  // expected to move on by this fraction of the last grasp's move, and to turn by as much, in the
  // final closing. The first look is before any grasp and does not count.
  l.drift.setZero();
  h.drift_turn = 0.0;
  const double fraction = p_.grasp_drift_fraction >= 0 ? p_.grasp_drift_fraction
                          : l.prev_look                 ? DriftFraction(moved, l.moved)
                                                        : 0.0;
  if (p_.regrasp_until_settled && fraction > 0 && l.prev_look && !l.settled) {
    l.drift = fraction * moved;
    // Two views of the same part a few degrees apart: ICP from the identity (a larger answer
    // is a symmetry of its outline, not a turn).
    const double turned = ports_.perception.HoleRotation(*l.prev_look, again, false);
    if (std::abs(turned) < kMaxDriftTurn) h.drift_turn = fraction * turned;
  }
  l.moved = moved;
  l.prev_look = again;
  l.seen_xy = again.centroid_W;
  h.shift = again.centroid_W - h.xy;
  h.last = again;
  h.top_z = again.top_z_W;
  h.support_z = again.top_z_W - again.step_m;
  KITTWIN_LOG(kDebug, "look again: object " << h.object << " at " << again.centroid_W.transpose());
  KITTWIN_LOG(kDebug, "release moved object " << h.object << " by " << moved.norm() * 1000
                                              << " mm; it is " << h.shift.norm() * 1000
                                              << " mm from the grasp centre");
}

void Grasping::RaiseForRelease(Hold& h, const Blob& hole, double release_gap_m,
                               double max_raise_m) {
  // The final grasp, from the same pose as the last one; the part's centroid is `shift` away
  // from the tool point. Where the release over the pocket would have to be raised (its closed
  // fingers meet a placed part lower down; the part would then fall onto the rim), the part is
  // grasped that much higher instead, so that it is let go low.
  if (!(p_.max_grasp_raise_m != 0 && obstacles_.placed_are_obstacles() &&
        !obstacles_.placed().empty() && hand_.last_contact() >= 0)) {
    return;
  }
  const double rot = looks_.Rotation(h.last, hole) - h.drift_turn;
  const double yaw_p = h.yaw + rot;
  const Eigen::Vector2d xy = hole.centroid_W - CarriedOffset(h.shift, h.yaw, yaw_p);
  const double z =
      hole.top_z_W + release_gap_m + hand_.GraspToolZ(h.support_z) - (h.top_z - h.height);
  const double need = hand_.PredictReleaseRaise(xy, yaw_p, z, max_raise_m);
  const double hold = p_.raised_grasp_hold_m >= 0 ? p_.raised_grasp_hold_m : hand_.RaisedGraspHold();
  const double room = h.top_z - h.support_z - hand_.params().fingertip_clearance_m - hold;
  const double cap = p_.max_grasp_raise_m > 0 ? p_.max_grasp_raise_m : need;
  const double raise = std::clamp(std::min(need, cap), 0.0, std::max(0.0, room));
  if (need > 0) {
    KITTWIN_LOG(kDebug, "object " << h.object << ": its release would be raised " << need * 1000
                                  << " mm beside the placed parts; grasped " << raise * 1000
                                  << " mm higher");
  }
  h.support_z += raise;
}

bool Grasping::Final(Hold& h, AttemptReport& a) {
  const Pose& X_FT = ports_.cell.X_FT;
  bool held = false;
  if (DescendAndClose(h, h.last, &held, a) != Move::kOk) return false;
  if (!held) {
    a.status = AttemptStatus::kGraspLost;
    a.stage = "grasp";
    hand_.Open();
    moves_.Line(FlangeForTool({h.xy.x(), h.xy.y(), hand_.AboveToolZ(h.top_z)}, h.yaw, X_FT), &a,
                "lift_empty");
    if (a.status == AttemptStatus::kPlanner || a.status == AttemptStatus::kArmStopped) {
      a.status = AttemptStatus::kGraspLost;  // the grasp was the first failure
    }
    return false;
  }
  ports_.Event(TaskEvent::kFinalGraspClosed, a);
  const PerceivedObstacle held_obs{"held", h.last.outline_W, ports_.cell.table_top_z(), h.top_z};
  ports_.motion.SetHeld(held_obs, ports_.X_WF());
  obstacles_.Picked(h.object);  // no longer an obstacle where it lay
  obstacles_.Set(-1);
  const double transit_z = std::max(moves_.TransitZ(), hand_.AboveToolZ(h.top_z));
  if (moves_.Line(FlangeForTool({h.xy.x(), h.xy.y(), transit_z}, h.yaw, X_FT), &a, "lift") !=
      Move::kOk) {
    return false;
  }
  return hand_.StillHolding(a, "lift");
}

}  // namespace kittwin::task
