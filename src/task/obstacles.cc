#include "task/obstacles.h"

#include <algorithm>
#include <string>

#include "geometry/polygon_ops.h"
#include "task/task_geometry.h"

namespace kittwin::task {

ObstacleParams ObstacleParams::Read(const ParamSet& p, bool improved) {
  ObstacleParams s;
  if (improved) s.placed_as_obstacles = true;
  s.placed_as_obstacles = p.Bool("placed_as_obstacles", s.placed_as_obstacles);
  s.placed_margin_m = p.Double("placed_margin_m", s.placed_margin_m, -1.0, 0.05);
  return s;
}

Obstacles::Obstacles(const TaskPorts& ports, const TaskReport& report, const ObstacleParams& p)
    : ports_(ports), report_(report), p_(p) {}

void Obstacles::StartRun() {
  picked_.assign(report_.objects.size(), false);
  placed_.clear();
}

void Obstacles::Set(int skip_object, std::optional<PerceivedObstacle> extra) {
  skip_ = skip_object;
  extra_ = extra;
  const double table_z = ports_.cell.table_top_z();
  std::vector<PerceivedObstacle> obs;
  if (extra) obs.push_back(*extra);
  if (p_.placed_as_obstacles && !hide_placed_)
    obs.insert(obs.end(), placed_.begin(), placed_.end());
  for (size_t i = 0; i < report_.objects.size(); ++i) {
    if (static_cast<int>(i) == skip_object || picked_[i]) continue;
    const Blob& b = report_.objects[i];
    obs.push_back({"object_" + std::to_string(i), b.outline_W, table_z, b.top_z_W});
  }
  if (!report_.holes.empty()) {
    std::vector<Eigen::Vector2d> pts;
    double top = table_z;
    for (const Blob& h : report_.holes) {
      pts.insert(pts.end(), h.outline_W.begin(), h.outline_W.end());
      top = std::max(top, h.top_z_W);
    }
    // The plate itself is not seen, only its pockets: its hull grown by a wall's width.
    obs.push_back({"box", geometry::GrowMitred(geometry::ConvexHull(pts), 0.015), table_z, top});
  }
  ports_.motion.SetObstacles(obs);
}

void Obstacles::Restore() { Set(skip_, extra_); }

void Obstacles::HidePlaced(bool hide) {
  hide_placed_ = hide;
  Restore();
}

}  // namespace kittwin::task
