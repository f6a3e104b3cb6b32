// The arm's moves of the task: free moves (sampled plans, re-checked and re-planned with new seeds
// when check_trajectories is on), straight tool lines, and the escape straight up from a start the
// perceived scene blocks. Poses are flange poses in W (m, rad). A failed plan or an arm stop is a
// Move status, and the attempt's report says at which stage; nothing here throws.
#pragma once

#include "common/params.h"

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

}  // namespace kittwin::task
