// The whole simulated cell for one iteration: the physics world built from a scene + layout with
// the UR10 and gripper URDFs, and the simulated arm, gripper and clock on it (the camera joins
// when render's SimCamera is built). Throws InputError for a bad scene, URDF or parameter.
#pragma once

#include <memory>

#include "sim/sim_arm.h"
#include "sim/sim_clock.h"
#include "sim/sim_gripper.h"
#include "physics/world.h"
#include "robot/robot_model.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace kittwin::sim {

/// The arm's start configuration: tool pointing down over the table in front of the robot.
robot::JointVector DefaultHomeConfiguration();

class SimCell {
 public:
  /// Loads scene.arm_urdf and scene.gripper_urdf.
  SimCell(const scene::Scene& scene, const scene::Layout& layout);
  /// With models already loaded (copied).
  SimCell(const scene::Scene& scene, const scene::Layout& layout, const robot::RobotModel& arm,
          const robot::RobotModel& gripper, const physics::WorldOptions& options);

  physics::World& world() { return *world_; }
  SimClock& clock() { return *clock_; }
  SimArm& arm() { return *arm_; }
  SimGripper& gripper() { return *gripper_; }
  const robot::RobotModel& arm_model() const { return arm_model_; }
  const robot::RobotModel& gripper_model() const { return gripper_model_; }

 private:
  void Build(const scene::Scene& scene, const scene::Layout& layout,
             const physics::WorldOptions& options);
  robot::RobotModel arm_model_, gripper_model_;
  std::unique_ptr<physics::World> world_;
  std::unique_ptr<SimClock> clock_;
  std::unique_ptr<SimArm> arm_;
  std::unique_ptr<SimGripper> gripper_;
};

}  // namespace kittwin::sim
