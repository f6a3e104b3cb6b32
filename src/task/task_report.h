// What the kitting task reports: how each attempt ended and what it measured (the benchmark
// scores it), and the moments an observer (the benchmark, a viewer) may look at. Positions are
// W xy (m), angles about W z (rad), times on the task's clock (s).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "common/depth_frame.h"
#include "task/motion.h"
#include "task/perception.h"

namespace kittwin::task {

/// How an attempt ended, from the task's point of view.
enum class AttemptStatus {
  kPlaced,      // released over the hole (whether it went in is for the scorer)
  kNoHole,      // matching gave this object no hole
  kNotSeen,     // the close look did not find the object or the hole again
  kPlanner,     // a plan failed (planner outcome in the report)
  kGraspLost,   // the fingers closed on nothing
  kArmStopped,  // the arm did not finish a motion
};
const char* ToString(AttemptStatus status);

struct AttemptReport {
  int order = 0;    // position in the order (random; improved: lowest first, place_lowest_first)
  int object = -1;  // index into TaskReport::objects (the overview)
  Eigen::Vector2d object_centroid_W = Eigen::Vector2d::Zero();  // overview measurement
  int hole = -1;  // index into TaskReport::holes, -1 none
  Eigen::Vector2d hole_centroid_W = Eigen::Vector2d::Zero();
  AttemptStatus status = AttemptStatus::kPlaced;
  PlanOutcome planner = PlanOutcome::kSolved;  // the failing plan's outcome, else kSolved
  std::string stage;                           // the step that ended it early, or "done"
  std::string message;
  int plans = 0, replans = 0;  // plans made; extra ones after a failed plan or check
  int grasps = 0;              // closings of the gripper on this object
  int corrections = 0;         // closed-loop re-placements
  int retries = 0;             // attempts made again after the part was lost on the way
  std::optional<Eigen::Vector2d> slip_measured_W;  // centroid shift of the last release, W xy
  double place_rotation_rad = 0;                   // ICP rotation applied
  Eigen::Vector2d place_target_W = Eigen::Vector2d::Zero();  // where the tool released
  Eigen::Vector2d place_aim_W = Eigen::Vector2d::Zero();     // where the part's centroid was aimed
  double t_start_s = 0, t_end_s = 0;                         // clock time
};

struct TaskReport {
  std::vector<Blob> objects, holes;  // the overviews
  std::vector<int> matches;          // hole per object
  std::vector<int> order;            // objects in the order tried (a deferred one twice)
  std::vector<AttemptReport> attempts;
};

/// Moments the benchmark (or a viewer) may want to look at; the task does not depend on them.
enum class TaskEvent {
  kOverviewsDone,
  kBeforeFirstGrasp,  // above the object, before the fingers first touch it
  kFirstReleaseDone,  // released after a grasp, arm back at the look pose
  kGraspClosed,       // after every closing of the fingers on the part
  kFinalGraspClosed,  // holding the part for the transfer
  kBeforeRelease,     // over the hole at the release height, still holding the part
  kReleased,          // released over the hole
};

class TaskObserver {
 public:
  virtual ~TaskObserver() = default;
  virtual void OnFrame(const std::string& /*step*/, const PosedFrame& /*frame*/) {}
  virtual void OnEvent(TaskEvent /*event*/, const AttemptReport& /*attempt*/) {}
  /// After the overviews and the matching, just before kOverviewsDone: `overviews` holds the
  /// objects and holes seen and the hole the task chose for each object (no attempts yet).
  virtual void OnMatched(const TaskReport& /*overviews*/) {}
  /// After each attempt, before the next begins.
  virtual void OnAttempt(const AttemptReport& /*attempt*/) {}
};

}  // namespace kittwin::task
