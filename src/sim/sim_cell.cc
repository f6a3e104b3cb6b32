#include "sim/sim_cell.h"

#include <cmath>

#include "robot/urdf_loader.h"

namespace kittwin::sim {

robot::JointVector DefaultHomeConfiguration() {
  robot::JointVector q;
  q << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  return q;
}

SimCell::SimCell(const scene::Scene& scene, const scene::Layout& layout)
    : arm_model_(robot::LoadUrdf(scene.arm_urdf)),
      gripper_model_(robot::LoadUrdf(scene.gripper_urdf)) {
  Build(scene, layout, physics::WorldOptions::FromParams(scene.physics));
}

SimCell::SimCell(const scene::Scene& scene, const scene::Layout& layout,
                 const robot::RobotModel& arm, const robot::RobotModel& gripper,
                 const physics::WorldOptions& options)
    : arm_model_(arm), gripper_model_(gripper) {
  Build(scene, layout, options);
}

void SimCell::Build(const scene::Scene& scene, const scene::Layout& layout,
                    const physics::WorldOptions& options) {
  world_ = std::make_unique<physics::World>(scene, layout, &arm_model_, &gripper_model_, options);
  clock_ = std::make_unique<SimClock>(*world_);
  arm_ = std::make_unique<SimArm>(*world_, *clock_);
  gripper_ = std::make_unique<SimGripper>(*world_, *clock_);
  arm_->ResetTo(DefaultHomeConfiguration());
  gripper_->ResetTo(0);
}

}  // namespace kittwin::sim
