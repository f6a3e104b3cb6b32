#include "bench/scene_check.h"

#include <cmath>
#include <sstream>

#include "bench/cell_from_scene.h"
#include "common/error.h"
#include "common/rng.h"
#include "physics/world.h"
#include "robot/urdf_loader.h"
#include "scene/layout.h"
#include "task/planning_motion.h"
#include "task/strategy_params.h"
#include "task/task_geometry.h"
#include "task/vision_perception.h"

namespace kittwin::bench {
namespace {

std::string Num(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

std::string Where(const scene::Scene& s, const std::string& key) {
  return s.file.string() + ": " + key;
}

int MovableJoints(const robot::RobotModel& m) {
  int n = 0;
  for (const robot::Joint& j : m.joints) n += j.type != robot::Joint::Type::kFixed ? 1 : 0;
  return n;
}

// The arm must be a 6-joint arm ending in a flange; the gripper must carry the tool point.
void CheckRobots(const scene::Scene& s) {
  const robot::RobotModel arm = robot::LoadUrdf(s.arm_urdf);
  const int joints = MovableJoints(arm);
  if (joints != 6 || (!arm.FindLink("flange") && !arm.FindLink("tool0"))) {
    throw InputError(Where(s, "robot.arm_urdf") + ": value '" + s.arm_urdf.string() +
                     "' is not a 6-joint arm ending in a 'flange' or 'tool0' link (it has " +
                     std::to_string(joints) + " movable joints; the gripper's URDF given here?)");
  }
  const robot::RobotModel gripper = robot::LoadUrdf(s.gripper_urdf);
  if (!gripper.FindLink("tool_point")) {
    throw InputError(Where(s, "robot.gripper_urdf") + ": value '" + s.gripper_urdf.string() +
                     "' has no 'tool_point' link: not the gripper (the arm's URDF given here?)");
  }
}

// Where the overview of `area` is taken from, as the task takes it: the named view, else the
// camera over the area's centre at overview_height_m (flange yaw 0).
Pose OverviewCamera(const task::CellDescription& cell, const task::StrategyParams& p,
                    const std::string& view, const task::AreaXY& area) {
  if (auto it = cell.views.find(view); it != cell.views.end()) return it->second;
  const Pose X_WF = task::FlangeForCamera(
      {area.center().x(), area.center().y(), cell.table_top_z() + p.look.overview_height_m}, 0.0,
      cell.X_FC);
  return X_WF * cell.X_FC;
}

// Every corner of the area, on the table top, in the image and within the camera's range.
void CheckViewSeesArea(const scene::Scene& s, const Pose& X_WC, const std::string& view,
                       const task::AreaXY& area, const char* area_key) {
  const CameraIntrinsics& K = s.camera.K;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector3d p_W((c & 1) ? area.max_xy.x() : area.min_xy.x(),
                              (c & 2) ? area.max_xy.y() : area.min_xy.y(), s.table_top_z());
    const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
    const double u = p_C.z() > 1e-9 ? K.fx * p_C.x() / p_C.z() + K.cx : -1;
    const double v = p_C.z() > 1e-9 ? K.fy * p_C.y() / p_C.z() + K.cy : -1;
    std::string why;
    if (p_C.z() <= 1e-9) {
      why = "is behind the camera";
    } else if (u < 0 || u > K.width - 1 || v < 0 || v > K.height - 1) {
      why = "falls outside the image (pixel " + Num(std::round(u)) + ", " + Num(std::round(v)) +
            " of " + std::to_string(K.width) + " x " + std::to_string(K.height) + ")";
    } else if (p_C.norm() < s.camera.min_range_m || p_C.z() > s.camera.max_range_m) {
      why = "is " + Num(p_C.z()) + " m from the camera, outside its range [" +
            Num(s.camera.min_range_m) + ", " + Num(s.camera.max_range_m) + "] m";
    }
    if (!why.empty()) {
      throw InputError(Where(s, area_key) + ": corner (" + Num(p_W.x()) + ", " + Num(p_W.y()) +
                       ") m " + why + " of view '" + view +
                       "': the overview would not see every part there");
    }
  }
}

// Some flange yaw (of four) at which the flange pose is reachable without collision.
bool ReachableAtSomeYaw(task::PlanningMotion& motion, const Eigen::Vector3d& p_WT,
                        const Pose& X_FT) {
  for (int k = 0; k < 4; ++k) {
    if (motion.IsFree(task::FlangeForTool(p_WT, k * M_PI / 2, X_FT))) return true;
  }
  return false;
}

void CheckReach(const scene::Scene& s, const task::CellDescription& cell,
                const task::StrategyParams& p, task::PlanningMotion& motion) {
  const std::pair<const char*, const task::AreaXY*> areas[] = {{"parts_area", &cell.parts_area},
                                                               {"box_area", &cell.box_area}};
  const std::string views[] = {p.look.parts_view, p.look.box_view};
  for (int a = 0; a < 2; ++a) {
    const Pose X_WC = OverviewCamera(cell, p, views[a], *areas[a].second);
    CheckViewSeesArea(s, X_WC, views[a], *areas[a].second, areas[a].first);
    if (!motion.IsFree(X_WC * cell.X_FC.inverse())) {
      throw InputError(Where(s, "views") + ": view '" + views[a] + "' (camera at " +
                       Num(X_WC.translation().x()) + ", " + Num(X_WC.translation().y()) + ", " +
                       Num(X_WC.translation().z()) +
                       " m): the arm cannot reach it without a collision");
    }
    const task::AreaXY& r = *areas[a].second;
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d p_WT((c & 1) ? r.max_xy.x() : r.min_xy.x(),
                                 (c & 2) ? r.max_xy.y() : r.min_xy.y(),
                                 cell.table_top_z() + p.moves.transit_height_m);
      if (!ReachableAtSomeYaw(motion, p_WT, cell.X_FT)) {
        throw InputError(Where(s, areas[a].first) + ": corner (" + Num(p_WT.x()) + ", " +
                         Num(p_WT.y()) + ") m is beyond the arm's reach (tool point " +
                         Num(p.moves.transit_height_m) + " m over the table, pointing down)");
      }
    }
  }
}

}  // namespace

void CheckStageParameters(const scene::Scene& s, const std::string& strategy) {
  CheckRobots(s);
  physics::WorldOptions::FromParams(s.physics);
  task::StrategyParams::FromParamSet(strategy, s.strategy);
  task::VisionPerception check_vision(s.vision);
}

void CheckSceneForRun(const scene::Scene& s, const std::string& strategy, uint64_t seed) {
  CheckStageParameters(s, strategy);
  const task::CellDescription cell = CellFromScene(s);
  task::PlanningMotion motion(cell);
  const task::StrategyParams p = task::StrategyParams::FromParamSet(strategy, s.strategy);
  CheckReach(s, cell, p, motion);
  // Iteration 0's layout, as the run draws it (SimIterationRunner::Run).
  Rng layout_rng = Rng::ForIteration(seed, 0).Derive("layout");
  scene::SampleLayout(s, layout_rng);
}

void CheckOverridesAreRead(const scene::Scene& s, const std::string& strategy,
                           const std::vector<std::string>& sets) {
  const std::string other = strategy == "paper" ? "improved" : "paper";
  for (const std::string& set : sets) {
    const auto eq = set.find('=');
    if (set.rfind("strategy.", 0) != 0 || eq == std::string::npos) continue;
    const std::string key = set.substr(9, eq - 9);
    if (key.rfind(other + ".", 0) == 0) {
      throw InputError("option --set: '" + set + "' is read by --strategy " + other +
                       " only, and this run is --strategy " + strategy);
    }
    if (key.find('.') == std::string::npos && s.strategy.Has(strategy + "." + key)) {
      throw InputError("option --set: '" + set + "' is not read: the scene's strategy." + strategy +
                       "." + key + " (" + s.strategy.values().at(strategy + "." + key) +
                       ") overrides it under --strategy " + strategy + "; give --set strategy." +
                       strategy + "." + key + "=" + set.substr(eq + 1) + " instead");
    }
  }
}

}  // namespace kittwin::bench
