#include "task/moves.h"

#include <algorithm>
#include <cmath>

#include "common/log.h"
#include "task/task_geometry.h"

namespace kittwin::task {

MoveParams MoveParams::Read(const ParamSet& p, bool improved) {
  MoveParams s;
  if (improved) {
    s.escape_up = true;
    s.check_trajectories = true;
    s.max_replans = 4;
  }
  s.check_trajectories = p.Bool("check_trajectories", s.check_trajectories);
  s.max_replans = p.Int("max_replans", s.max_replans, 0, 50);
  s.escape_up = p.Bool("escape_up", s.escape_up);
  s.transit_height_m = p.Double("transit_height_m", s.transit_height_m, 0.05, 1.5);
  return s;
}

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

Moves::Moves(const TaskPorts& ports, Obstacles& obstacles, const MoveParams& p)
    : ports_(ports), obstacles_(obstacles), p_(p) {}

double Moves::CurrentYaw() const {
  const Eigen::Matrix3d R = ports_.cell.X_WR.linear() * ports_.hw.arm->GetState().X_BF.linear();
  return Yaw(R);
}

Move Moves::Execute(const MotionPlan& plan, AttemptReport* a, const std::string& stage) {
  if (plan.trajectory.empty()) return Move::kOk;
  const hw::MotionResult r = ports_.hw.arm->Execute(plan.trajectory);
  if (r.ok()) return Move::kOk;
  a->status = AttemptStatus::kArmStopped;
  a->stage = stage;
  a->message = std::string(hw::ToString(r.status)) + ": " + r.message;
  return Move::kArm;
}

bool Moves::Escape(AttemptReport* a) {
  // The hand stands where it came down (or where a release left it) and the perceived scene
  // says it touches something: a part pushed against the fingers, an opening wider than the
  // model allows. Going back up the line it came down is safe; the scene is set aside for that
  // line only, then restored.
  const Pose X_WF = ports_.X_WF();
  const Pose X_WT = X_WF * ports_.cell.X_FT;
  const double up_z =
      std::max(X_WT.translation().z(), ports_.cell.table_top_z() + p_.transit_height_m);
  if (up_z - X_WT.translation().z() < 1e-3) return false;
  const Eigen::Vector3d p(X_WT.translation().x(), X_WT.translation().y(), up_z);
  const MotionPlan plan = PlanLineSceneAside(ports_.hw.arm->GetState().q,
                                             FlangeForTool(p, CurrentYaw(), ports_.cell.X_FT));
  ++a->plans;
  if (!plan.ok()) return false;
  KITTWIN_LOG(kDebug, "escape: the start was in collision; straight up "
                          << (up_z - X_WT.translation().z()) * 1000 << " mm");
  return Execute(plan, a, "escape") == Move::kOk;
}

MotionPlan Moves::PlanLineSceneAside(const robot::JointVector& q, const Pose& X_WF) {
  ports_.motion.SetObstacles({});
  MotionPlan plan = ports_.motion.PlanLine(q, X_WF);
  obstacles_.Restore();
  return plan;
}

Move Moves::Free(const Pose& X_WF, AttemptReport* a, const std::string& stage) {
  robot::JointVector q = ports_.hw.arm->GetState().q;
  const int tries = 1 + (p_.check_trajectories ? p_.max_replans : 0);
  MotionPlan last;
  bool escaped = false;
  for (int k = 0; k < tries; ++k) {
    MotionPlan plan = ports_.motion.PlanTo(q, X_WF, planner_rng_.Next());
    ++a->plans;
    if (k > 0) ++a->replans;
    if (plan.outcome == PlanOutcome::kInvalidStart && p_.escape_up && !escaped) {
      escaped = true;
      if (Escape(a)) {
        q = ports_.hw.arm->GetState().q;
        plan = ports_.motion.PlanTo(q, X_WF, planner_rng_.Next());
        ++a->plans;
      }
    }
    if (plan.ok() && p_.check_trajectories && !ports_.motion.Check(plan.trajectory)) {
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

Move Moves::Line(const Pose& X_WF, AttemptReport* a, const std::string& stage) {
  const robot::JointVector q = ports_.hw.arm->GetState().q;
  // A line is checked densely as it is made; the re-check is for sampled plans (Free).
  MotionPlan plan = ports_.motion.PlanLine(q, X_WF);
  ++a->plans;
  if (plan.outcome == PlanOutcome::kInvalidStart && p_.escape_up) {
    // Going up from a start in collision (lifting off a part): the same escape, if it is up.
    const Pose X_now = ports_.X_WF();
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

}  // namespace kittwin::task
