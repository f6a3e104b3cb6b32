// The perceived scene as the planner's obstacles: the parts still on the table, the box (the hull
// of its pockets) and, with placed_as_obstacles, what stands out of the box where earlier attempts
// put their parts. Outlines in W xy, heights in W z (m).
#pragma once

#include <optional>
#include <vector>

#include "common/params.h"
#include "task/task_ports.h"

namespace kittwin::task {

struct ObstacleParams {
  bool placed_as_obstacles = false;  // what stands out of the box where parts went is an obstacle
  double placed_margin_m = -1;       //   grown by this (< 0: planning.obstacle_margin_m)
  /// Declared keys: placed_as_obstacles, placed_margin_m. `improved`: the placed parts count.
  static ObstacleParams Read(const ParamSet& p, bool improved);
};

class Obstacles {
 public:
  /// `report`: the overviews whose objects and holes are the obstacles (outlives this).
  Obstacles(const TaskPorts& ports, const TaskReport& report, const ObstacleParams& p);

  /// A new run: no part picked, none placed.
  void StartRun();
  /// The planner's scene: every object still on the table but `skip_object`, `extra`, the box,
  /// and (placed_as_obstacles, not hidden) the placed parts.
  void Set(int skip_object, std::optional<PerceivedObstacle> extra = std::nullopt);
  /// Set() again with its last arguments (after a step that changed the planner's scene).
  void Restore();
  /// The placed parts left out of (or back into) the scene: a descent past them.
  void HidePlaced(bool hide);
  void Picked(int object) { picked_[object] = true; }  // no longer where it lay
  void Dropped(int object) { picked_[object] = false; }
  /// What stands out of the box where a part went.
  void AddPlaced(const PerceivedObstacle& placed) { placed_.push_back(placed); }
  const std::vector<PerceivedObstacle>& placed() const { return placed_; }
  bool placed_are_obstacles() const { return p_.placed_as_obstacles; }
  const ObstacleParams& params() const { return p_; }

 private:
  const TaskPorts& ports_;
  const TaskReport& report_;
  const ObstacleParams& p_;
  std::vector<bool> picked_;
  // What the camera saw standing out of the box where earlier attempts put their parts (a part
  // taller than its pocket is deep stands proud of the plate): obstacles for the later attempts,
  // whose open fingers would otherwise knock it out of its pocket.
  std::vector<PerceivedObstacle> placed_;
  bool hide_placed_ = false;
  int skip_ = -1;  // the last Set() arguments
  std::optional<PerceivedObstacle> extra_;
};

}  // namespace kittwin::task
