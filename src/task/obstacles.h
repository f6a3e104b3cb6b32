// The perceived scene as the planner's obstacles: the parts still on the table, the box (the hull
// of its pockets) and, with placed_as_obstacles, what stands out of the box where earlier attempts
// put their parts. Outlines in W xy, heights in W z (m).
#pragma once

#include "common/params.h"

namespace kittwin::task {

struct ObstacleParams {
  bool placed_as_obstacles = false;  // what stands out of the box where parts went is an obstacle
  double placed_margin_m = -1;       //   grown by this (< 0: planning.obstacle_margin_m)
  /// Declared keys: placed_as_obstacles, placed_margin_m. `improved`: the placed parts count.
  static ObstacleParams Read(const ParamSet& p, bool improved);
};

}  // namespace kittwin::task
