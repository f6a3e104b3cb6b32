#include "task/obstacles.h"

namespace kittwin::task {

ObstacleParams ObstacleParams::Read(const ParamSet& p, bool improved) {
  ObstacleParams s;
  if (improved) s.placed_as_obstacles = true;
  s.placed_as_obstacles = p.Bool("placed_as_obstacles", s.placed_as_obstacles);
  s.placed_margin_m = p.Double("placed_margin_m", s.placed_margin_m, -1.0, 0.05);
  return s;
}

}  // namespace kittwin::task
