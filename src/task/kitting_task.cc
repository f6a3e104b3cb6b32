#include "task/kitting_task.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "common/error.h"
#include "common/log.h"
#include "task/task_geometry.h"

namespace kittwin::task {

namespace {
constexpr double kReleaseRaiseStep = 0.004;  // m, steps of a higher release (max_release_raise_m)
constexpr double kMaxDriftTurn = 0.26;       // rad: a larger turn between two looks is not a drift
}  // namespace

const char* ToString(PlanOutcome o) {
  switch (o) {
    case PlanOutcome::kSolved:
      return "solved";
    case PlanOutcome::kNoPath:
      return "no_path";
    case PlanOutcome::kInvalidStart:
      return "invalid_start";
    case PlanOutcome::kInvalidGoal:
      return "invalid_goal";
    case PlanOutcome::kIkFailed:
      return "ik_failed";
  }
  return "no_path";
}

const char* ToString(AttemptStatus s) {
  switch (s) {
    case AttemptStatus::kPlaced:
      return "placed";
    case AttemptStatus::kNoHole:
      return "no_hole";
    case AttemptStatus::kNotSeen:
      return "not_seen";
    case AttemptStatus::kPlanner:
      return "planner";
    case AttemptStatus::kGraspLost:
      return "grasp_lost";
    case AttemptStatus::kArmStopped:
      return "arm_stopped";
  }
  return "placed";
}

KittingTask::KittingTask(const CellDescription& cell, const StrategyParams& params, TaskHardware hw,
                         Perception& perception, Motion& motion)
    : cell_(cell), p_(params), hw_(hw), perception_(perception), motion_(motion) {
  KITTWIN_DEMAND(hw_.arm && hw_.gripper && hw_.camera && hw_.clock);
}

double KittingTask::AboveToolZ(double top_z) const {
  return top_z + reach_open_ + p_.hand.approach_height_m;
}

double KittingTask::GraspToolZ(double support_z) const {
  return support_z + reach_close_ + p_.hand.fingertip_clearance_m;
}

double KittingTask::CurrentYaw() {
  const Eigen::Matrix3d R = cell_.X_WR.linear() * hw_.arm->GetState().X_BF.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

PosedFrame KittingTask::Look(const std::string& step) {
  PosedFrame pf;
  pf.frame = hw_.camera->Capture();
  pf.X_WC = cell_.X_WR * hw_.arm->GetState().X_BF * cell_.X_FC;
  if (observer_) observer_->OnFrame(step, pf);
  return pf;
}

std::optional<Blob> KittingTask::Nearest(const std::vector<Blob>& blobs,
                                         const Eigen::Vector2d& p) const {
  std::optional<Blob> best;
  double best_d = p_.look.search_radius_m;
  for (const Blob& b : blobs) {
    const double d = (b.centroid_W - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = b;
    }
  }
  return best;
}

KittingTask::Move KittingTask::Execute(const MotionPlan& plan, AttemptReport* a,
                                       const std::string& stage) {
  if (plan.trajectory.empty()) return Move::kOk;
  const hw::MotionResult r = hw_.arm->Execute(plan.trajectory);
  if (r.ok()) return Move::kOk;
  a->status = AttemptStatus::kArmStopped;
  a->stage = stage;
  a->message = std::string(hw::ToString(r.status)) + ": " + r.message;
  return Move::kArm;
}

bool KittingTask::Escape(AttemptReport* a) {
  // The hand stands where it came down (or where a release left it) and the perceived scene
  // says it touches something: a part pushed against the fingers, an opening wider than the
  // model allows. Going back up the line it came down is safe; the scene is set aside for that
  // line only, then restored.
  const Pose X_WF = cell_.X_WR * hw_.arm->GetState().X_BF;
  const Pose X_WT = X_WF * cell_.X_FT;
  const double up_z =
      std::max(X_WT.translation().z(), cell_.table_top_z() + p_.moves.transit_height_m);
  if (up_z - X_WT.translation().z() < 1e-3) return false;
  const Eigen::Vector3d p(X_WT.translation().x(), X_WT.translation().y(), up_z);
  const MotionPlan plan =
      PlanLineSceneAside(hw_.arm->GetState().q, FlangeForTool(p, CurrentYaw(), cell_.X_FT));
  ++a->plans;
  if (!plan.ok()) return false;
  KITTWIN_LOG(kDebug, "escape: the start was in collision; straight up "
                          << (up_z - X_WT.translation().z()) * 1000 << " mm");
  return Execute(plan, a, "escape") == Move::kOk;
}

MotionPlan KittingTask::PlanLineSceneAside(const robot::JointVector& q, const Pose& X_WF) {
  const int skip = obstacle_skip_;
  const std::optional<PerceivedObstacle> extra = obstacle_extra_;
  motion_.SetObstacles({});
  MotionPlan plan = motion_.PlanLine(q, X_WF);
  SetObstacles(skip, extra);
  return plan;
}

KittingTask::Move KittingTask::MoveFree(const Pose& X_WF, AttemptReport* a,
                                        const std::string& stage) {
  robot::JointVector q = hw_.arm->GetState().q;
  const int tries = 1 + (p_.moves.check_trajectories ? p_.moves.max_replans : 0);
  MotionPlan last;
  bool escaped = false;
  for (int k = 0; k < tries; ++k) {
    MotionPlan plan = motion_.PlanTo(q, X_WF, planner_rng_.Next());
    ++a->plans;
    if (k > 0) ++a->replans;
    if (plan.outcome == PlanOutcome::kInvalidStart && p_.moves.escape_up && !escaped) {
      escaped = true;
      if (Escape(a)) {
        q = hw_.arm->GetState().q;
        plan = motion_.PlanTo(q, X_WF, planner_rng_.Next());
        ++a->plans;
      }
    }
    if (plan.ok() && p_.moves.check_trajectories && !motion_.Check(plan.trajectory)) {
      plan.outcome = PlanOutcome::kNoPath;
      plan.message = "the trajectory failed the re-check";
    }
    if (plan.ok()) return Execute(plan, a, stage);
    last = plan;
  }
  a->status = AttemptStatus::kPlanner;
  a->planner = last.outcome;
  a->stage = stage;
  a->message = last.message;
  return Move::kPlanner;
}

KittingTask::Move KittingTask::MoveLine(const Pose& X_WF, AttemptReport* a,
                                        const std::string& stage) {
  const robot::JointVector q = hw_.arm->GetState().q;
  // A line is checked densely as it is made; the re-check is for sampled plans (MoveFree).
  MotionPlan plan = motion_.PlanLine(q, X_WF);
  ++a->plans;
  if (plan.outcome == PlanOutcome::kInvalidStart && p_.moves.escape_up) {
    // Going up from a start in collision (lifting off a part): the same escape, if it is up.
    const Pose X_now = cell_.X_WR * hw_.arm->GetState().X_BF;
    const Eigen::Vector3d d = X_WF.translation() - X_now.translation();
    if (d.z() > 0 && d.head<2>().norm() < 1e-3) {
      plan = PlanLineSceneAside(q, X_WF);
      ++a->plans;
    }
  }
  if (!plan.ok()) {
    a->status = AttemptStatus::kPlanner;
    a->planner = plan.outcome;
    a->stage = stage;
    a->message = plan.message;
    return Move::kPlanner;
  }
  return Execute(plan, a, stage);
}

bool KittingTask::Close() {
  hw_.gripper->Command(static_cast<uint8_t>(p_.hand.close_position),
                       static_cast<uint8_t>(p_.hand.grip_speed),
                       static_cast<uint8_t>(p_.hand.grip_force));
  hw_.gripper->WaitForMotion(3.0);
  if (p_.hand.settle_s > 0) hw_.clock->Sleep(p_.hand.settle_s);
  const hw::GripperStatus st = hw_.gripper->GetStatus();
  KITTWIN_LOG(kDebug, "closed from " << opening_ << ": gSTA " << int(st.gSTA) << " gDT "
                                     << int(st.gDT[0]) << int(st.gDT[1]) << int(st.gDT[2])
                                     << " gPO " << int(st.gPO[0]) << " " << int(st.gPO[1]) << " "
                                     << int(st.gPO[2]));
  contact_position_ = std::min({st.gPO[0], st.gPO[1], st.gPO[2]});
  last_contact_ = contact_position_;
  return st.FingersInContact() >= 2;
}

double KittingTask::PredictReleaseRaise(const Eigen::Vector2d& xy, double yaw, double z,
                                        double max) {
  // Only the placed parts: the descent's other obstacles (the box, the table's parts) are far
  // from a hand over its pocket, and the part it will hold is by design inside its outline.
  motion_.SetObstacles(in_box_);
  motion_.SetFingerPosition(
      std::max(p_.hand.open_position, last_contact_ - p_.hand.box_release_margin));
  double raise = 0.0;
  for (; raise <= max + 1e-9; raise += 0.002) {
    if (motion_.IsFree(FlangeForTool({xy.x(), xy.y(), z + raise}, yaw, cell_.X_FT))) break;
  }
  motion_.SetFingerPosition(hand_position_);  // where the last Open() left the fingers
  SetObstacles(obstacle_skip_, obstacle_extra_);
  return raise;
}

KittingTask::Move KittingTask::Insert(const Eigen::Vector2d& xy, double yaw, double plate_z,
                                      double extra_m, double depth_m, AttemptReport* a) {
  // Into the pocket before letting go: its walls then hold the part while the fingers open
  // (they open one after another and push it across by millimetres, onto the rim when it is let
  // go over the plate). The part and the plate are by design where it goes, so the box and the
  // held part are left out; the fingers, still closed on the part, are checked against the
  // parts placed around it as they are (no margin), and go less deep where they would meet one.
  std::vector<PerceivedObstacle> placed = in_box_;
  for (PerceivedObstacle& o : placed) o.margin_m = 0.0;
  motion_.SetObstacles(placed);
  if (contact_position_ >= 0) motion_.SetFingerPosition(contact_position_);
  const robot::JointVector q = hw_.arm->GetState().q;
  const double now_z = (cell_.X_WR * hw_.arm->GetState().X_BF * cell_.X_FT).translation().z();
  MotionPlan in;
  const double deepest = std::max(p_.place.insert_depth_m, depth_m - 0.002);
  double in_z = plate_z - std::min(p_.place.insert_depth_m + std::max(0.0, extra_m), deepest);
  for (; in_z < now_z - 1e-3; in_z += 0.002) {
    ++a->plans;
    in = motion_.PlanLine(q, FlangeForTool({xy.x(), xy.y(), in_z}, yaw, cell_.X_FT));
    if (in.ok()) break;
  }
  SetObstacles(obstacle_skip_, obstacle_extra_);
  if (!in.ok()) return Move::kOk;  // let go where it is
  KITTWIN_LOG(kDebug, "insert: " << (now_z - in_z) * 1000 << " mm down, the part "
                                 << (plate_z - in_z) * 1000 << " mm into its pocket");
  return Execute(in, a, "insert");
}

bool KittingTask::StillHolding(AttemptReport& a, const std::string& stage) {
  if (!p_.hand.check_hold) return true;
  const hw::GripperStatus st = hw_.gripper->GetStatus();
  if (st.FingersInContact() >= 2) return true;
  KITTWIN_LOG(kDebug, "after " << stage << ": gDT " << int(st.gDT[0]) << int(st.gDT[1])
                               << int(st.gDT[2]) << " gPO " << int(st.gPO[0]) << " "
                               << int(st.gPO[1]) << " " << int(st.gPO[2])
                               << ": the part is not in the hand");
  a.status = AttemptStatus::kGraspLost;
  a.stage = stage;
  a.message = "the fingers closed past the part: it is not in the hand";
  return false;
}

int KittingTask::BoxReleasePosition() const {
  return std::max(p_.hand.open_position, contact_position_ - p_.hand.box_release_margin);
}

void KittingTask::SetOpening(int position) {
  opening_ = position;
  reach_open_ = motion_.FingerReach(position, position);
  reach_close_ = motion_.FingerReach(position, p_.hand.close_position);
  motion_.SetFingerPosition(position);
}

bool KittingTask::ChooseOpening(int obj, const Blob& target, double support_z,
                                const Eigen::Vector2d& xy, double* yaw) {
  if (!p_.hand.preshape_fingers) {
    SetOpening(p_.hand.open_position);
    return true;
  }
  // The target is an obstacle too: an opening whose fingers would touch it is too narrow.
  SetObstacles(obj, PerceivedObstacle{"target", target.outline_W, support_z, target.top_z_W});
  // Finger A on either side of the part, across its principal axis; when no opening clears the
  // neighbours that way, turned from it by preshape_turn_step_rad, 2 steps, ... up to
  // preshape_max_turn_rad (a grasp a little off the axis is better than none).
  std::vector<double> turns = {0.0};
  if (p_.hand.preshape_turn_step_rad > 0) {
    for (double t = p_.hand.preshape_turn_step_rad; t <= p_.hand.preshape_max_turn_rad + 1e-9;
         t += p_.hand.preshape_turn_step_rad) {
      turns.push_back(t);
      turns.push_back(-t);
    }
  }
  const double axis_yaw = *yaw;
  int chosen = -1;
  double chosen_turn = 0.0;
  for (double turn : turns) {
    const double yaws[2] = {axis_yaw + turn, axis_yaw + turn + M_PI};
    for (int p = p_.hand.open_position;
         p <= std::max(p_.hand.open_position, p_.hand.approach_position) && chosen < 0;
         p += p_.hand.preshape_step) {
      SetOpening(p);
      for (double y : yaws) {
        if (motion_.IsFree(FlangeForTool({xy.x(), xy.y(), GraspToolZ(support_z)}, y, cell_.X_FT)) &&
            motion_.IsFree(
                FlangeForTool({xy.x(), xy.y(), AboveToolZ(target.top_z_W)}, y, cell_.X_FT))) {
          chosen = p;
          chosen_turn = turn;
          *yaw = y;
          break;
        }
      }
    }
    if (chosen >= 0) break;
  }
  SetObstacles(obj);
  KITTWIN_LOG(kDebug, "preshape for object " << obj << ": " << chosen << ", turned "
                                             << chosen_turn * 180 / M_PI
                                             << " deg off the principal axis");
  // Nothing fits: open wide and let the planner say why.
  SetOpening(chosen >= 0 ? chosen : p_.hand.open_position);
  return chosen >= 0;
}

void KittingTask::Open(bool in_box) {
  // Letting go: at least release_margin counts wider than where the fingers stopped on the
  // part, so that lifting does not drag it along; never narrower than the chosen opening.
  // Where the planner's model says the wider fingers would meet a neighbour, open less.
  int open = opening_;
  if (contact_position_ >= 0) {
    const Pose X_WF = cell_.X_WR * hw_.arm->GetState().X_BF;
    const bool narrow = in_box && p_.obstacles.placed_as_obstacles;
    const int just_free =
        narrow ? BoxReleasePosition()
               : std::max(p_.hand.open_position, contact_position_ - p_.hand.release_margin);
    const int widest = narrow ? just_free : std::min(open, just_free);
    narrow_release_ = narrow_release_ || narrow;
    open = widest;  // nothing free: the widest, and the next move's start check says why
    bool free = false;
    for (int o = widest; o <= contact_position_ - p_.hand.release_margin / 3; o += 10) {
      motion_.SetFingerPosition(o);
      if (motion_.IsFree(X_WF)) {
        open = o;
        free = true;
        break;
      }
    }
    KITTWIN_LOG(kDebug, "open to " << open << " (contact at " << contact_position_ << ", "
                                   << (free ? "clear" : "nothing clears") << ")");
    contact_position_ = -1;
  }
  motion_.SetFingerPosition(open);
  hand_position_ = open;
  hw_.gripper->Command(static_cast<uint8_t>(open), static_cast<uint8_t>(p_.hand.grip_speed),
                       static_cast<uint8_t>(p_.hand.grip_force));
  hw_.gripper->WaitForMotion(3.0);
  if (p_.hand.settle_s > 0) hw_.clock->Sleep(p_.hand.settle_s);
}

void KittingTask::SetObstacles(int skip_object, std::optional<PerceivedObstacle> extra) {
  obstacle_skip_ = skip_object;
  obstacle_extra_ = extra;
  const double table_z = cell_.table_top_z();
  std::vector<PerceivedObstacle> obs;
  if (extra) obs.push_back(*extra);
  if (p_.obstacles.placed_as_obstacles && !hide_in_box_)
    obs.insert(obs.end(), in_box_.begin(), in_box_.end());
  for (size_t i = 0; i < report_.objects.size(); ++i) {
    if (static_cast<int>(i) == skip_object || placed_[i]) continue;
    const Blob& b = report_.objects[i];
    obs.push_back({"object_" + std::to_string(i), b.outline_W, table_z, b.top_z_W});
  }
  if (!report_.holes.empty()) {
    std::vector<Eigen::Vector2d> pts;
    double top = table_z;
    for (const Blob& h : report_.holes) {
      pts.insert(pts.end(), h.outline_W.begin(), h.outline_W.end());
      top = std::max(top, h.top_z_W);
    }
    // The plate itself is not seen, only its pockets: its hull grown by a wall's width.
    obs.push_back({"box", Grow(ConvexHull(pts), 0.015), table_z, top});
  }
  motion_.SetObstacles(obs);
}

hw::GripperMode KittingTask::BaseMode() const {
  return p_.hand.gripper_mode == "pinch"  ? hw::GripperMode::kPinch
         : p_.hand.gripper_mode == "wide" ? hw::GripperMode::kWide
                                          : hw::GripperMode::kBasic;
}

void KittingTask::UseMode(hw::GripperMode mode) {
  if (mode_ == mode) return;
  const bool first = !mode_.has_value();
  mode_ = mode;
  hw_.gripper->SetMode(mode);
  motion_.SetFingerMode(static_cast<robot::GripperMode>(mode));
  SetOpening(opening_);  // the reaches of the same opening in the new mode
  if (!first && p_.hand.mode_change_s > 0) hw_.clock->Sleep(p_.hand.mode_change_s);
}

void KittingTask::Attempt(int obj, AttemptReport& a) {
  const double table_z = cell_.table_top_z();
  if (a.hole < 0) {
    a.status = AttemptStatus::kNoHole;
    a.stage = "match";
    return;
  }
  const Blob overview_hole = report_.holes[a.hole];
  const double look_yaw = CurrentYaw();
  // After a narrow release in the box the nearly closed fingers hang in the wrist camera's view
  // of a close look at a small part: open the hand again first.
  // (Not where the planner's model says the opening fingers would meet the arm's own forearm.)
  if (narrow_release_) {
    narrow_release_ = false;
    motion_.SetFingerPosition(opening_);
    if (motion_.IsFree(cell_.X_WR * hw_.arm->GetState().X_BF)) {
      Open();
    } else {
      motion_.SetFingerPosition(hand_position_);
    }
  }

  // 1. Close look above the object (the camera straight above its centroid). Where the arm's
  // own links hide it from the wrist camera, look again with the hand turned a quarter turn
  // either way (max_relooks), which moves the forearm out of the view.
  SetObstacles(obj);
  Pose X_look;
  std::optional<Blob> b;
  for (int k = 0; k <= p_.look.max_relooks && !b; ++k) {
    const double yaw = look_yaw + (k == 0 ? 0.0 : (k % 2 == 1 ? 1 : -1) * M_PI / 2);
    X_look = FlangeForCamera(
        {a.object_centroid_W.x(), a.object_centroid_W.y(), table_z + p_.look.close_look_height_m},
        yaw, cell_.X_FC);
    if (MoveFree(X_look, &a, "look_object") != Move::kOk) return;
    const std::vector<Blob> close = perception_.Objects(Look("close_object"));
    b = Nearest(close, a.object_centroid_W);
    for (const Blob& c : close) {
      KITTWIN_LOG(kDebug, "close look at object " << obj << " (" << a.object_centroid_W.transpose()
                                                  << "): blob at " << c.centroid_W.transpose()
                                                  << " top " << c.top_z_W);
    }
    if (!b && k < p_.look.max_relooks) {
      KITTWIN_LOG(kDebug, "object " << obj << " not seen; looking again turned");
    }
  }
  if (!b) {
    a.status = AttemptStatus::kNotSeen;
    a.stage = "look_object";
    return;
  }

  // 2. Grasp across the principal axis, release, look again from the same pose; repeat until
  // the last release moved the part less than the threshold (improved) or once (paper).
  // Heights of the tool point: the fingertips (reach_open_ / reach_close_ beyond it) stay
  // approach_height_m over a part's top above it, and fingertip_clearance_m over the surface the
  // part stands on when grasping.
  Eigen::Vector2d grasp_xy = b->centroid_W;
  const std::optional<double> axis = perception_.PrincipalAngle(*b);
  double yaw_g = GraspYaw(axis, p_.hand.closing_axis, look_yaw);
  // The grasp's mode: pinch for a part seen narrower than pinch_below_width_m across its axis.
  if (p_.hand.pinch_below_width_m > 0) {
    const double width = WidthAcross(b->outline_W, axis.value_or(0.0));
    const bool pinch = !b->outline_W.empty() && width < p_.hand.pinch_below_width_m;
    KITTWIN_LOG(kDebug, "object " << obj << " is " << width * 1e3 << " mm across its axis: "
                                  << (pinch ? "pinch" : p_.hand.gripper_mode) << " mode");
    UseMode(pinch ? hw::GripperMode::kPinch : BaseMode());
  }
  const double height = std::max(0.002, b->step_m);
  double top_z = b->top_z_W;
  double support_z = b->top_z_W - b->step_m;  // the table around it, as seen
  double grasp_z = 0.0;                       // the tool point's height in the last grasp
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  Blob last = *b;
  const int final_at = p_.grasp.regrasp_until_settled ? p_.grasp.max_grasps : 2;
  if (observer_) observer_->OnEvent(TaskEvent::kBeforeFirstGrasp, a);
  auto descend_and_close = [&](const Blob& target, bool* held) -> Move {
    const int before = opening_;
    ChooseOpening(obj, target, support_z, grasp_xy, &yaw_g);
    if (opening_ != before) Open();
    grasp_z = GraspToolZ(support_z);
    if (Move m = MoveFree(
            FlangeForTool({grasp_xy.x(), grasp_xy.y(), AboveToolZ(top_z)}, yaw_g, cell_.X_FT), &a,
            "approach_object");
        m != Move::kOk) {
      return m;
    }
    if (Move m = MoveLine(FlangeForTool({grasp_xy.x(), grasp_xy.y(), grasp_z}, yaw_g, cell_.X_FT),
                          &a, "descend_object");
        m != Move::kOk) {
      return m;
    }
    *held = Close();
    ++a.grasps;
    if (observer_) observer_->OnEvent(TaskEvent::kGraspClosed, a);
    return Move::kOk;
  };
  Open();
  // Every grasp is made from the same pose: the part settles where that grasp's closing puts
  // it, and a release that no longer moves it (improved: less than regrasp_threshold_m since the
  // previous look; paper: after one) shows where the final grasp from that pose will hold it.
  // (Centring the next grasp on the part instead would start a new closing slip that no look
  // measures.)
  Eigen::Vector2d seen_xy = b->centroid_W;
  // grasp_drift_fraction: a part that each closing still moves (the loop ends unsettled) is
  // expected to move on by this fraction of the last grasp's move, and to turn by as much, in the
  // final closing. The first look is before any grasp and does not count.
  std::optional<Blob> prev_look;
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
  double drift_turn = 0.0;
  while (true) {
    bool held = false;
    if (descend_and_close(last, &held) != Move::kOk) return;
    Open();
    if (MoveLine(FlangeForTool({grasp_xy.x(), grasp_xy.y(), AboveToolZ(top_z)}, yaw_g, cell_.X_FT),
                 &a, "lift_empty") != Move::kOk) {
      return;
    }
    if (MoveFree(X_look, &a, "look_again") != Move::kOk) return;
    std::optional<Blob> again = Nearest(perception_.Objects(Look("look_again")), grasp_xy);
    if (observer_) observer_->OnEvent(TaskEvent::kFirstReleaseDone, a);
    if (!again) {
      a.status = AttemptStatus::kNotSeen;
      a.stage = "look_again";
      return;
    }
    const Eigen::Vector2d moved = again->centroid_W - seen_xy;  // by this grasp and release
    a.slip_measured_W = moved;
    const bool settled = moved.norm() <= p_.grasp.regrasp_threshold_m;
    drift.setZero();
    drift_turn = 0.0;
    if (p_.grasp.regrasp_until_settled && p_.grasp.grasp_drift_fraction > 0 && prev_look &&
        !settled) {
      drift = p_.grasp.grasp_drift_fraction * moved;
      // Two views of the same part a few degrees apart: ICP from the identity (a larger answer
      // is a symmetry of its outline, not a turn).
      const double turned = perception_.HoleRotation(*prev_look, *again, false);
      if (std::abs(turned) < kMaxDriftTurn) drift_turn = p_.grasp.grasp_drift_fraction * turned;
    }
    prev_look = *again;
    seen_xy = again->centroid_W;
    shift = again->centroid_W - grasp_xy;
    last = *again;
    top_z = again->top_z_W;
    support_z = again->top_z_W - again->step_m;
    KITTWIN_LOG(kDebug, "look again: object " << obj << " at " << again->centroid_W.transpose());
    KITTWIN_LOG(kDebug, "release moved object " << obj << " by " << moved.norm() * 1000
                                                << " mm; it is " << shift.norm() * 1000
                                                << " mm from the grasp centre");
    if (!p_.grasp.regrasp_until_settled || settled || a.grasps + 1 >= final_at) {
      break;
    }
  }

  if (drift.norm() > 0 || drift_turn != 0.0) {
    KITTWIN_LOG(kDebug, "object " << obj << " still moves with each grasp: the final one is "
                                  << "expected to move it " << drift.norm() * 1000 << " mm more, "
                                  << "turn it " << drift_turn * 180 / M_PI << " deg");
  }
  shift += drift;
  // 3. The final grasp, from the same pose as the last one; the part's centroid is `shift` away
  // from the tool point. Where the release over the pocket would have to be raised (its closed
  // fingers meet a placed part lower down; the part would then fall onto the rim), the part is
  // grasped that much higher instead (max_grasp_raise_m), so that it is let go low.
  if (p_.grasp.max_grasp_raise_m > 0 && p_.obstacles.placed_as_obstacles && !in_box_.empty() &&
      last_contact_ >= 0) {
    const double rot =
        perception_.HoleRotation(last, overview_hole, p_.look.robust_icp) - drift_turn;
    const double yaw_p = yaw_g + rot;
    const Eigen::Vector2d xy = overview_hole.centroid_W - CarriedOffset(shift, yaw_g, yaw_p);
    const double z =
        overview_hole.top_z_W + p_.place.release_gap_m + GraspToolZ(support_z) - (top_z - height);
    const double need = PredictReleaseRaise(xy, yaw_p, z, p_.place.max_release_raise_m);
    const double room =
        top_z - support_z - p_.hand.fingertip_clearance_m - p_.grasp.raised_grasp_hold_m;
    const double raise =
        std::clamp(std::min(need, p_.grasp.max_grasp_raise_m), 0.0, std::max(0.0, room));
    if (need > 0) {
      KITTWIN_LOG(kDebug, "object " << obj << ": its release would be raised " << need * 1000
                                    << " mm beside the placed parts; grasped " << raise * 1000
                                    << " mm higher");
    }
    support_z += raise;
  }
  bool held = false;
  if (descend_and_close(last, &held) != Move::kOk) return;
  if (!held) {
    a.status = AttemptStatus::kGraspLost;
    a.stage = "grasp";
    Open();
    MoveLine(FlangeForTool({grasp_xy.x(), grasp_xy.y(), AboveToolZ(top_z)}, yaw_g, cell_.X_FT), &a,
             "lift_empty");
    if (a.status == AttemptStatus::kPlanner || a.status == AttemptStatus::kArmStopped) {
      a.status = AttemptStatus::kGraspLost;  // the grasp was the first failure
    }
    return;
  }
  if (observer_) observer_->OnEvent(TaskEvent::kFinalGraspClosed, a);
  {
    PerceivedObstacle held_obs{"held", last.outline_W, table_z, top_z};
    motion_.SetHeld(held_obs, cell_.X_WR * hw_.arm->GetState().X_BF);
  }
  placed_[obj] = true;  // no longer an obstacle where it lay
  SetObstacles(-1);
  const double transit_z = std::max(table_z + p_.moves.transit_height_m, AboveToolZ(top_z));
  if (MoveLine(FlangeForTool({grasp_xy.x(), grasp_xy.y(), transit_z}, yaw_g, cell_.X_FT), &a,
               "lift") != Move::kOk) {
    return;
  }
  if (!StillHolding(a, "lift")) return;

  // 4. Close look above the matched hole, ICP for the rotation, the shift carried along.
  const Pose X_hole_look =
      FlangeForCamera({overview_hole.centroid_W.x(), overview_hole.centroid_W.y(),
                       table_z + p_.look.close_look_height_m},
                      yaw_g, cell_.X_FC);
  if (MoveFree(X_hole_look, &a, "look_hole") != Move::kOk) return;
  Blob hole = overview_hole;
  if (std::optional<Blob> h =
          Nearest(perception_.Holes(Look("close_hole")), overview_hole.centroid_W)) {
    hole = *h;
  }
  if (!StillHolding(a, "carry")) return;
  const double rotation = perception_.HoleRotation(last, hole, p_.look.robust_icp) - drift_turn;
  a.place_rotation_rad = rotation;
  KITTWIN_LOG(kDebug, "ICP: object " << obj << " turns " << rotation * 180 / M_PI << " deg");
  const double yaw_p = yaw_g + rotation;
  const Eigen::Vector2d carried = CarriedOffset(shift, yaw_g, yaw_p);
  Eigen::Vector2d target = hole.centroid_W - carried;
  a.place_aim_W = hole.centroid_W;
  const double tool_above_bottom = grasp_z - (last.top_z_W - height);
  double release_z = hole.top_z_W + p_.place.release_gap_m + tool_above_bottom;

  // 5. Place, release, retreat; with the closed loop, look at the result and correct it.
  auto place = [&](double yaw, const Eigen::Vector2d& xy, double z) -> Move {
    a.place_target_W = xy;
    // The planner's hand, which kept the opening it grasped from, is as open as the release
    // will be: the fingers must clear the parts placed around the pocket there.
    if (p_.obstacles.placed_as_obstacles && contact_position_ >= 0) {
      motion_.SetFingerPosition(BoxReleasePosition());
    }
    if (Move m = MoveFree(
            FlangeForTool({xy.x(), xy.y(), z + p_.hand.approach_height_m}, yaw, cell_.X_FT), &a,
            "approach_hole");
        m != Move::kOk) {
      return m;
    }
    // Next to a part that stands proud of the plate the fingers around this one may not reach
    // the release height: let go higher, by up to max_release_raise_m, rather than hit it.
    // (max_release_raise_m 0: the descent itself does not count the placed parts; the closed
    // fingers wrap the held part, and the release's narrow opening keeps clear of them.)
    const robot::JointVector q = hw_.arm->GetState().q;
    auto plan_down = [&](double raise) {
      ++a.plans;
      return motion_.PlanLine(q, FlangeForTool({xy.x(), xy.y(), z + raise}, yaw, cell_.X_FT));
    };
    // The descent with the placed parts left out of the planner's scene.
    auto plan_past_placed = [&] {
      hide_in_box_ = true;
      SetObstacles(obstacle_skip_, obstacle_extra_);
      MotionPlan m = plan_down(0.0);
      hide_in_box_ = false;
      SetObstacles(obstacle_skip_, obstacle_extra_);
      return m;
    };
    MotionPlan down;
    if (p_.place.max_release_raise_m <= 0 && !in_box_.empty()) {
      down = plan_past_placed();
    } else {
      for (double raise = 0.0;; raise += kReleaseRaiseStep) {
        down = plan_down(raise);
        if (down.ok() || in_box_.empty() ||
            raise + kReleaseRaiseStep > p_.place.max_release_raise_m + 1e-9)
          break;
        KITTWIN_LOG(kDebug, "descend to " << (z + raise) << " m: " << down.message
                                          << "; letting go higher");
      }
      // No height clears the placed parts (they are perceived with the planner's margin, and
      // the closed fingers wrap the held part): descend past them rather than give up.
      if (!down.ok() && !in_box_.empty() && p_.place.release_past_placed) {
        KITTWIN_LOG(kDebug, "descend to " << z << " m: no height up to "
                                          << p_.place.max_release_raise_m
                                          << " m clears the placed parts; past them");
        down = plan_past_placed();
      }
    }
    if (!down.ok()) {
      a.status = AttemptStatus::kPlanner;
      a.planner = down.outcome;
      a.stage = "descend_hole";
      a.message = down.message;
      return Move::kPlanner;
    }
    if (Move m = Execute(down, &a, "descend_hole"); m != Move::kOk) return m;
    // Let go of it in the planner's scene first: Open() looks for the widest opening whose
    // fingers clear the neighbours, and the part (by design touching the box) is not a finger.
    motion_.SetHeld(std::nullopt, Pose::Identity());
    if (p_.place.insert_depth_m > 0) {
      // How much higher than fingertip_clearance_m over its bottom the fingers hold the part.
      const double extra =
          z - hole.top_z_W - p_.place.release_gap_m - reach_close_ - p_.hand.fingertip_clearance_m;
      if (Move m = Insert(xy, yaw, z - p_.place.release_gap_m, extra, std::abs(hole.step_m), &a);
          m != Move::kOk) {
        return m;
      }
    }
    if (observer_) observer_->OnEvent(TaskEvent::kBeforeRelease, a);
    Open(/*in_box=*/true);
    if (observer_) observer_->OnEvent(TaskEvent::kReleased, a);
    return MoveLine(FlangeForTool({xy.x(), xy.y(), z + p_.hand.approach_height_m}, yaw, cell_.X_FT),
                    &a, "retreat");
  };
  if (place(yaw_p, target, release_z) != Move::kOk) return;
  // Where the part stands now, as far as the camera knows: the last check's blob, else the
  // hole's outline up to the top a part of this height would have in it.
  std::optional<PerceivedObstacle> in_box;
  auto stands = [&](const std::vector<Eigen::Vector2d>& outline, double z_min, double z_max) {
    in_box = PerceivedObstacle{"placed_" + std::to_string(obj), outline, z_min, z_max,
                               p_.obstacles.placed_margin_m};
  };
  auto in_its_hole = [&] {
    const double proud_z = hole.top_z_W - std::abs(hole.step_m) + height;
    if (proud_z > hole.top_z_W) stands(hole.outline_W, hole.top_z_W, proud_z);
  };
  in_its_hole();

  if (p_.place.closed_loop_place) {
    double yaw = yaw_p;
    for (int c = 0; c < p_.place.max_place_corrections; ++c) {
      if (MoveFree(FlangeForCamera({hole.centroid_W.x(), hole.centroid_W.y(),
                                    table_z + p_.look.close_look_height_m},
                                   yaw, cell_.X_FC),
                   &a, "check_place") != Move::kOk) {
        return;
      }
      std::optional<Blob> seen = Nearest(perception_.Objects(Look("check_place")), hole.centroid_W);
      in_box.reset();
      if (seen) stands(seen->outline_W, hole.top_z_W - std::abs(hole.step_m), seen->top_z_W);
      if (!seen) {
        KITTWIN_LOG(kDebug, "check place of object " << obj << ": nothing seen at the hole");
        break;  // nothing stands out of the pocket
      }
      const Eigen::Vector2d err = hole.centroid_W - seen->centroid_W;
      const double rot = perception_.HoleRotation(*seen, hole, p_.look.robust_icp);
      // Seated: its top is sunk by the whole pocket depth, within seated_margin_m, below where
      // it would stand on the plate. The depth says so more surely than the outline of a part
      // inside its own pocket's rim (its centroid reads ~2 mm off even when it is in). A part
      // tipped into the pocket with one edge on the rim is sunk by only part of the depth.
      const double sunk = hole.top_z_W + height - seen->top_z_W;
      const bool seated =
          p_.place.seated_check && sunk > std::abs(hole.step_m) - p_.place.seated_margin_m;
      KITTWIN_LOG(kDebug, "check place of object " << obj << ": off by " << err.norm() * 1000
                                                   << " mm, turned " << rot * 180 / M_PI
                                                   << " deg, sunk " << sunk * 1000 << " mm");
      if (seated) break;
      if (err.norm() <= p_.place.place_tolerance_m &&
          std::abs(rot) <= p_.place.place_angle_tolerance_rad)
        break;
      // Pick it up where it is (centred on what the camera sees) and put it down again.
      ++a.corrections;
      grasp_xy = seen->centroid_W;
      top_z = seen->top_z_W;
      support_z = seen->top_z_W - seen->step_m;  // the plate around the pocket
      yaw_g = GraspYaw(perception_.PrincipalAngle(*seen), p_.hand.closing_axis, yaw);
      // The parts placed before stand around it: grasp it higher where the fingers would meet
      // them, or leave it where it is rather than knock them out of their pockets.
      if (p_.obstacles.placed_as_obstacles && !in_box_.empty()) {
        const double base_z = support_z;
        bool clear = false;
        for (double raise = 0.0; raise <= p_.place.max_regrasp_raise_m + 1e-9;
             raise += kReleaseRaiseStep) {
          support_z = base_z + raise;
          double yaw_try = yaw_g;
          if (support_z + 2 * p_.hand.fingertip_clearance_m > top_z) break;  // too little to hold
          if (ChooseOpening(obj, *seen, support_z, grasp_xy, &yaw_try)) {
            clear = true;
            break;
          }
        }
        if (!clear) {
          KITTWIN_LOG(kDebug, "correction of object " << obj << ": no grasp clears the parts "
                                                      << "placed around it; left as it is");
          support_z = base_z;
          SetObstacles(-1);
          break;
        }
      }
      bool again = false;
      if (descend_and_close(*seen, &again) != Move::kOk) return;
      if (!again) {
        Open();
        break;
      }
      in_box.reset();  // in the hand again
      const double above_bottom = grasp_z - (seen->top_z_W - height);
      if (MoveLine(FlangeForTool({grasp_xy.x(), grasp_xy.y(),
                                  std::max(table_z + p_.moves.transit_height_m, AboveToolZ(top_z))},
                                 yaw_g, cell_.X_FT),
                   &a, "lift_correction") != Move::kOk) {
        return;
      }
      yaw = yaw_g + rot;
      if (place(yaw, hole.centroid_W, hole.top_z_W + p_.place.release_gap_m + above_bottom) !=
          Move::kOk) {
        return;
      }
      in_its_hole();
    }
  }
  if (in_box) in_box_.push_back(*in_box);
  a.status = AttemptStatus::kPlaced;
  a.stage = "done";
}

TaskReport KittingTask::Run(Rng& rng, TaskObserver* observer) {
  observer_ = observer;
  report_ = TaskReport{};
  planner_rng_ = rng.Derive("planner");
  const double table_z = cell_.table_top_z();
  SetOpening(p_.hand.open_position);

  if (!hw_.gripper->GetStatus().gACT && !hw_.gripper->Activate(5.0)) {
    throw RuntimeFailure("the gripper did not activate");
  }
  UseMode(BaseMode());
  Open();

  // Overviews of the parts' area and of the box's area.
  auto overview = [&](const std::string& view, const AreaXY& area, const std::string& step,
                      AttemptReport* a) -> std::optional<PosedFrame> {
    Pose X_WF;
    if (auto it = cell_.views.find(view); it != cell_.views.end()) {
      X_WF = it->second * cell_.X_FC.inverse();
    } else {
      X_WF = FlangeForCamera(
          {area.center().x(), area.center().y(), table_z + p_.look.overview_height_m}, CurrentYaw(),
          cell_.X_FC);
    }
    if (MoveFree(X_WF, a, step) != Move::kOk) return std::nullopt;
    return Look(step);
  };
  AttemptReport setup;
  std::optional<PosedFrame> parts =
      overview(p_.look.parts_view, cell_.parts_area, "parts_overview", &setup);
  if (parts) report_.objects = perception_.Objects(*parts);
  std::optional<PosedFrame> box =
      overview(p_.look.box_view, cell_.box_area, "box_overview", &setup);
  if (box) report_.holes = perception_.Holes(*box);
  if (!parts || !box) {
    KITTWIN_LOG(kWarn, "overview failed: " << setup.stage << ": " << setup.message);
  }
  report_.matches = perception_.Match(report_.objects, report_.holes, p_.order.global_matching);
  report_.matches.resize(report_.objects.size(), -1);
  placed_.assign(report_.objects.size(), false);
  in_box_.clear();
  if (observer_) observer_->OnEvent(TaskEvent::kOverviewsDone, setup);

  // Every object in a random order (improved: then sorted, place_lowest_first).
  std::vector<int> order(report_.objects.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  Rng order_rng = rng.Derive("order");
  for (size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[order_rng.UniformInt(0, static_cast<int64_t>(i) - 1)]);
  }
  // place_lowest_first: the parts that will stand out of the plate the least are placed first
  // (the perceived height less the matched pocket's depth), so that the fingers of a release
  // meet fewer tall neighbours.
  if (p_.order.place_lowest_first) {
    auto proud = [&](int obj) {
      const Blob& b = report_.objects[obj];
      const int h = report_.matches[obj];
      return b.step_m - (h >= 0 ? std::abs(report_.holes[h].step_m) : 0.0);
    };
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return proud(x) < proud(y); });
  }
  // defer_blocked_picks: the plans of an object's first try, once it was put off
  std::vector<std::optional<std::pair<int, int>>> deferred(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    AttemptReport a;
    a.order = static_cast<int>(report_.attempts.size());
    a.object = order[k];
    if (deferred[a.object]) {
      std::tie(a.plans, a.replans) = *deferred[a.object];
      a.retries = 1;
    }
    a.object_centroid_W = report_.objects[a.object].centroid_W;
    a.hole = report_.matches[a.object];
    if (a.hole >= 0) a.hole_centroid_W = report_.holes[a.hole].centroid_W;
    a.t_start_s = hw_.clock->Now();
    Attempt(a.object, a);
    // Dropped on the way (the hand's status says so): look for it where it was and try again.
    for (int r = 0; r < p_.order.max_pick_retries && a.status == AttemptStatus::kGraspLost &&
                    (a.stage == "lift" || a.stage == "carry");
         ++r) {
      KITTWIN_LOG(kInfo, "object " << a.object << " was lost at " << a.stage << "; trying again");
      motion_.SetHeld(std::nullopt, Pose::Identity());
      Open();
      placed_[a.object] = false;
      ++a.retries;
      a.status = AttemptStatus::kPlaced;
      a.stage.clear();
      a.message.clear();
      Attempt(a.object, a);
    }
    // No plan reached the part before the hand touched it (a neighbour on the table stands where
    // every grasp's fingers would be): try it again after the others, which may have cleared it.
    if (p_.order.defer_blocked_picks && a.status == AttemptStatus::kPlanner && a.grasps == 0 &&
        !deferred[a.object] && k + 1 < order.size()) {
      KITTWIN_LOG(kInfo, "object " << a.object << ": " << a.stage << " failed (" << a.message
                                   << "); trying it again after the others");
      deferred[a.object] = std::pair{a.plans, a.replans};
      order.push_back(a.object);
      continue;
    }
    if (a.status != AttemptStatus::kPlaced) {
      // Whatever happened, do not carry a part on to the next one.
      motion_.SetHeld(std::nullopt, Pose::Identity());
      if (a.grasps > 0) Open();
    }
    a.t_end_s = hw_.clock->Now();
    report_.attempts.push_back(a);
    if (observer_) observer_->OnAttempt(a);
  }
  report_.order = order;
  observer_ = nullptr;
  return report_;
}

}  // namespace kittwin::task
