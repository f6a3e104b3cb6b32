// Joint-space motion planning with OMPL over a CollisionScene: RRTConnect by default (the planner
// a parameter), path simplification, a dense re-check (every 1 degree) of the final path, and
// the paper's future-work trajectory check (reject absurdly long paths, retry with a new seed).
// Deterministic: OMPL's global seed is set once per process before first use and every random
// stream of a query is seeded from the query's seed; attempts are bounded by a count of validity
// checks, never by wall-clock time. Expected outcomes are a PlanStatus, not exceptions; bad
// parameters throw InputError naming the key.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/params.h"
#include "common/pose.h"
#include "planning/collision_scene.h"
#include "robot/joint_trajectory.h"
#include "robot/ur10_kinematics.h"

namespace kittwin::planning {

enum class PlanStatus { kSolved, kNoPath, kInvalidStart, kInvalidGoal, kIkFailed };
const char* ToString(PlanStatus status);

/// Named, declared planner parameters (the scene's `planning:` section).
struct PlannerParams {
  std::string planner = "RRTConnect";  // RRTConnect, RRT, KPIECE1, BKPIECE1, LBKPIECE1, SBL, EST, PRM
  int max_checks = 100000;             // validity checks per attempt (the termination bound)
  bool simplify = true;
  int simplify_max_checks = 20000;     // validity checks the simplifier may spend
  double range_rad = 1.0;              // planner step (rad, L2; 0 = OMPL's default, 20% of extent)
  double resolution_rad = 0.02;        // motion check step during planning (L2 in joint space)
  double max_path_length_factor = 3.0; // 0 = off; else reject length > factor * straight + 1 rad
  int retries = 3;                     // extra attempts (new seeds) after a failed/rejected one
  double bounds_window_rad = 3.141592653589793;  // search within [min(s,g)-w, max(s,g)+w] of limits
  int ik_goals = 1;                    // PlanToPose: how many valid IK solutions (nearest first)
  bool ik_fallback = true;             // PlanToPose: on failure, once more with every valid IK goal

  /// Reads the keys above from `params` (declared: planner, max_checks, simplify,
  /// simplify_max_checks, range, resolution, max_path_length_factor, retries, bounds_window,
  /// ik_goals, ik_fallback). Does not call RejectUnknown (the section's owner does).
  static PlannerParams FromParams(const ParamSet& params);
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<robot::JointVector> path;  // start ... goal (waypoints; straight between them)
  int attempts = 0;                      // 1 + retries used
  int retries = 0;                       // attempts after the first
  int rejected_long = 0;                 // attempts whose path was absurdly long
  int rejected_dense = 0;                // attempts whose path failed the dense re-check
  int64_t checks = 0;                    // validity checks spent (all attempts)
  double length_rad = 0.0;               // L2 length of the path in joint space
  std::string message;                   // a line for the log when not solved
};

class Planner {
 public:
  /// `scene` must outlive the planner. Throws InputError for an unknown planner name.
  Planner(CollisionScene* scene, const PlannerParams& params = PlannerParams());

  /// Plans start -> goal. `seed` derives every random stream of this query.
  PlanResult Plan(const robot::JointVector& start, const robot::JointVector& goal, uint64_t seed);

  /// Plans to a flange pose in W: the ik_goals valid IK solutions nearest the start are the
  /// goals (then, if that fails and ik_fallback, all valid ones; those attempts count as
  /// retries); kIkFailed if there is no IK solution at all, kInvalidGoal if every one collides.
  PlanResult PlanToPose(const robot::JointVector& start, const Pose& X_WF,
                        const robot::Ur10Kinematics& kinematics, uint64_t seed);

  const PlannerParams& params() const { return params_; }

  /// Sets OMPL's process-wide seed once, before any OMPL random number is drawn. Called by the
  /// Planner constructor; idempotent.
  static void EnsureOmplSeeded();

 private:
  PlanResult PlanToGoals(const robot::JointVector& start,
                         const std::vector<robot::JointVector>& goals, uint64_t seed);
  CollisionScene* scene_;
  PlannerParams params_;
};

/// The L2 length of a joint-space path (rad).
double PathLength(const std::vector<robot::JointVector>& path);

}  // namespace kittwin::planning
