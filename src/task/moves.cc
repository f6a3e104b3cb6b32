#include "task/moves.h"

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

}  // namespace kittwin::task
