// The twin driven over the wire, for tests: iteration 0's layout of a scene in a SimCell with its
// camera, a UR controller peer whose joints are the simulated arm's and a Robotiq peer whose
// fingers are the simulated gripper's, and the real backend's UrArm and RobotiqGripper connected
// to them (speed caps raised to the twin's, timeouts generous for a loaded test machine). The
// scene must outlive it. Throws RuntimeFailure when a connection fails.
#pragma once

#include <memory>

#include "common/rng.h"
#include "real/robotiq_gripper.h"
#include "real/ur_arm.h"
#include "scene/layout.h"
#include "scene/scene.h"
#include "serve/sim_backed_models.h"
#include "sim/sim_camera.h"
#include "sim/sim_cell.h"

namespace kittwin::testing {

struct WiredTwin {
  explicit WiredTwin(const scene::Scene& scene)
      : it(Rng::ForIteration(scene.seed, 0)),
        cell(scene, FirstLayout(scene, it)),
        camera(cell.world(), scene.camera, it.Derive("sensor"), {}, &cell.clock()),
        arm_model(std::make_shared<serve::SimArmModel>(cell.arm(), cell.clock())),
        ur(ControllerOptions(arm_model)),
        robotiq(GripperOptions(cell)),
        arm(ArmConfig(ur)),
        gripper(GripperConfig(robotiq)) {
    arm.Connect();
    gripper.Connect();
  }

  const Rng it;  // iteration 0's: the task's order is it.Derive("task")
  sim::SimCell cell;
  sim::SimCamera camera;
  std::shared_ptr<serve::SimArmModel> arm_model;
  serve::UrControllerPeer ur;
  serve::RobotiqGripperPeer robotiq;
  real::UrArm arm;
  real::RobotiqGripper gripper;

 private:
  static scene::Layout FirstLayout(const scene::Scene& scene, const Rng& it) {
    Rng layout_rng = it.Derive("layout");
    return scene::SampleLayout(scene, layout_rng);
  }
  static serve::UrPeerOptions ControllerOptions(std::shared_ptr<serve::SimArmModel> model) {
    serve::UrPeerOptions o;
    o.model = std::move(model);
    o.settle_timeout_s = 120;
    return o;
  }
  static serve::GripperPeerOptions GripperOptions(sim::SimCell& cell) {
    serve::GripperPeerOptions o;
    o.model = std::make_shared<serve::SimGripperModel>(cell.gripper(), cell.clock());
    o.max_elapsed_per_request_s = 0.02;
    return o;
  }
  static real::UrArmConfig ArmConfig(const serve::UrControllerPeer& ur) {
    real::UrArmConfig c;
    c.rtde_port = ur.rtde_port();
    c.script_port = ur.script_port();
    c.watchdog_s = 0.5;
    c.settle_timeout_s = 120;
    c.limits.max_joint_speed_rad_s = 3.2;
    c.limits.max_tcp_speed_m_s = 3.0;
    c.limits.workspace_min_m = Eigen::Vector3d(-1.5, -1.5, -0.3);
    c.limits.workspace_max_m = Eigen::Vector3d(1.5, 1.5, 1.5);
    return c;
  }
  static real::RobotiqConfig GripperConfig(const serve::RobotiqGripperPeer& robotiq) {
    real::RobotiqConfig c;
    c.port = robotiq.port();
    c.response_timeout_s = 2.0;
    return c;
  }
};

}  // namespace kittwin::testing
