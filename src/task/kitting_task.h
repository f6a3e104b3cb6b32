// The kitting strategy of Rofalis et al. 2016 (section 3) and its improved variant, written only
// against the hardware interfaces (hw::Arm, Gripper, RgbdCamera, Clock), a Perception and a
// Motion port and the CellDescription: it never sees ground truth, so the same code drives the
// real cell. Run() reports what the task measured per attempt; the benchmark scores it. Expected
// failures (no path, lost grasp, arm stop) end an attempt with a status; devices gone throw.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "common/rng.h"
#include "task/grasp.h"
#include "task/hand.h"
#include "task/look.h"
#include "task/moves.h"
#include "task/obstacles.h"
#include "task/place.h"
#include "task/strategy_params.h"
#include "task/task_ports.h"
#include "task/task_report.h"

namespace kittwin::task {

class KittingTask {
 public:
  /// Everything passed must outlive the task.
  KittingTask(const CellDescription& cell, const StrategyParams& params, TaskHardware hw,
              Perception& perception, Motion& motion);
  KittingTask(const KittingTask&) = delete;  // its units hold references to its members
  KittingTask& operator=(const KittingTask&) = delete;

  /// The whole strategy once: overviews, matching, every object in a random order from `rng`
  /// (with place_lowest_first sorted by how far it will stand out of the plate).
  TaskReport Run(Rng& rng, TaskObserver* observer = nullptr);

 private:
  /// One object's attempt, tried again (max_pick_retries) when it was lost on the way.
  /// `deferred`: the plans of its first try when it was put off (defer_blocked_picks).
  AttemptReport TryObject(int object, const std::optional<std::pair<int, int>>& deferred);
  /// One attempt: the close look, the measuring grasps, the final grasp, the carry and place.
  void Attempt(int object, AttemptReport& a);

  StrategyParams p_;
  TaskPorts ports_;
  TaskReport report_;
  Obstacles obstacles_;
  Moves moves_;
  Hand hand_;
  Looks looks_;
  Grasping grasping_;
  Placing placing_;
};

}  // namespace kittwin::task
