// The arm's moves of the task: free moves (sampled plans, re-checked and re-planned with new seeds
// when check_trajectories is on), straight tool lines, and the escape straight up from a start the
// perceived scene blocks. Poses are flange poses in W (m, rad). A failed plan or an arm stop is a
// Move status, and the attempt's report says at which stage; nothing here throws.
#pragma once

#include <string>

#include "common/params.h"
#include "common/rng.h"
#include "task/obstacles.h"
#include "task/task_ports.h"

namespace kittwin::task {

struct MoveParams {
  bool check_trajectories = false;  // re-check every plan, re-plan with new seeds on failure
  int max_replans = 0;
  bool escape_up = false;          // a start in collision: straight up first (Moves::Escape)
  double transit_height_m = 0.30;  // tool point above the table top between stations
  /// Declared keys: check_trajectories, max_replans, escape_up, transit_height_m. `improved`:
  /// that strategy's defaults (the re-check with 4 re-plans, the escape).
  static MoveParams Read(const ParamSet& p, bool improved);
};

enum class Move { kOk, kPlanner, kArm };

class Moves {
 public:
  Moves(const TaskPorts& ports, Obstacles& obstacles, const MoveParams& p);

  /// The planner's seeds of a run, from `rng`'s "planner" stream.
  void Seed(const Rng& rng) { planner_rng_ = rng.Derive("planner"); }
  /// A free move to the flange pose X_WF; a failure marks the attempt at `stage`.
  Move Free(const Pose& X_WF, AttemptReport* a, const std::string& stage);
  /// A straight tool line to X_WF (a lift from a start the scene blocks: the scene set aside).
  Move Line(const Pose& X_WF, AttemptReport* a, const std::string& stage);
  Move Execute(const MotionPlan& plan, AttemptReport* a, const std::string& stage);
  /// The tool's yaw about W z now.
  double CurrentYaw() const;
  /// The tool point's height between stations (W z).
  double TransitZ() const { return ports_.cell.table_top_z() + p_.transit_height_m; }

 private:
  /// When the perceived scene says the hand's current pose collides: straight up to the transit
  /// height with the scene set aside (the way it came down). False when that is not possible.
  bool Escape(AttemptReport* a);
  /// A straight line with the perceived scene set aside for it (then restored).
  MotionPlan PlanLineSceneAside(const robot::JointVector& q, const Pose& X_WF);

  const TaskPorts& ports_;
  Obstacles& obstacles_;
  const MoveParams& p_;
  Rng planner_rng_{0};
};

}  // namespace kittwin::task
