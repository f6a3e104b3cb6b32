// The Motion port on the real planner (src/planning): a Bullet collision scene built from the
// cell description (table) and what the camera perceived (parts, the box's pockets, a held part),
// OMPL joint-space plans to flange poses, straight Cartesian tool lines, time parameterisation.
// Reads the scene's planning: section (InputError on a bad or unknown key). Never sees the
// simulator's meshes or poses.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "planning/cartesian.h"
#include "planning/collision_scene.h"
#include "planning/planner.h"
#include "planning/time_parameterization.h"
#include "robot/robot_model.h"
#include "robot/ur10_kinematics.h"
#include "task/cell_description.h"
#include "task/motion.h"

namespace kittwin::task {

class PlanningMotion : public Motion {
 public:
  /// Loads the arm and gripper URDFs named in `cell` (InputError if they cannot be read).
  explicit PlanningMotion(const CellDescription& cell);
  ~PlanningMotion() override;

  MotionPlan PlanTo(const robot::JointVector& q_start, const Pose& X_WF, uint64_t seed) override;
  MotionPlan PlanLine(const robot::JointVector& q_start, const Pose& X_WF) override;
  bool Check(const robot::JointTrajectory& trajectory) override;
  void SetObstacles(const std::vector<PerceivedObstacle>& obstacles) override;
  void SetHeld(const std::optional<PerceivedObstacle>& held, const Pose& X_WF) override;
  void SetFingerPosition(int position) override;
  void SetFingerMode(robot::GripperMode mode) override;
  double FingerReach(int from, int to) override;
  std::optional<robot::FingerPads> FingerPads(int position, robot::GripperMode mode) override;
  bool IsFree(const Pose& X_WF) override;

  planning::CollisionScene& collision_scene() { return *scene_; }

 private:
  void ApplyCellCaps(planning::CollisionSceneOptions* opt);

  const CellDescription& cell_;
  robot::RobotModel arm_, gripper_;
  robot::Ur10Kinematics kin_;
  std::unique_ptr<planning::CollisionScene> scene_;
  std::unique_ptr<planning::Planner> planner_;
  planning::CartesianParams cartesian_;
  planning::TimingParams timing_;
  double obstacle_margin_m_ = 0.005;
  std::vector<std::string> obstacle_names_;
  // FingerReach by (mode, from, to): the URDF is fixed.
  std::map<std::tuple<robot::GripperMode, int, int>, double> reach_;
  robot::GripperMode mode_ = robot::GripperMode::kBasic;
  int finger_position_ = 0;
  bool has_held_ = false;
};

}  // namespace kittwin::task
