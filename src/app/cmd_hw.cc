// `kittwin hw check --scene FILE`: connects to the real cell described by the cell file's
// `hardware:` section and prints the arm state and modes, the gripper status and one camera
// frame's summary, without moving anything (unless --activate: the gripper homes). Exit 0 if
// every device answered, 1 if one failed, 2 for a bad cell file (InputError).
// `kittwin hw control-script`: prints the URScript program the real arm backend uploads.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.h"
#include "common/error.h"
#include "real/openni_camera.h"
#include "real/real_config.h"
#include "real/robotiq_gripper.h"
#include "real/ur_arm.h"
#include "real/ur_control_script.h"
#include "scene/scene.h"

namespace kittwin::app {
namespace {

struct HwArgs {
  std::string scene;
  bool no_camera = false;
  bool activate = false;
};

int Check(const HwArgs& args) {
  const scene::Scene s = scene::LoadScene(args.scene);
  const real::RealCellConfig c = real::ParseRealCellConfig(s.hardware);
  int failures = 0;
  std::printf("cell file %s (backend %s)\n", args.scene.c_str(), s.backend.c_str());

  real::UrArm arm(c.arm);
  try {
    arm.Connect();
    const real::RtdeState r = arm.LatestRtdeState();
    const hw::ArmState a = arm.GetState();
    std::printf("arm %s: controller %s, robot mode %s, safety mode %s, runtime state %s\n",
                c.arm.host.c_str(), arm.controller_version().ToString().c_str(),
                real::UrArm::RobotModeName(r.robot_mode).c_str(),
                real::UrArm::SafetyModeName(r.safety_mode).c_str(),
                real::UrArm::RuntimeStateName(r.runtime_state).c_str());
    std::printf("  q [rad] = %.4f %.4f %.4f %.4f %.4f %.4f; flange [m] = %.4f %.4f %.4f; %s\n",
                a.q[0], a.q[1], a.q[2], a.q[3], a.q[4], a.q[5], a.X_BF.translation().x(),
                a.X_BF.translation().y(), a.X_BF.translation().z(),
                a.ready ? "ready" : "NOT ready for motion");
    arm.Disconnect();
  } catch (const RuntimeFailure& e) {
    std::printf("arm %s: FAILED: %s\n", c.arm.host.c_str(), e.what());
    ++failures;
  }

  real::RobotiqGripper gripper(c.gripper);
  try {
    gripper.Connect();
    if (args.activate && !gripper.Activate(5.0)) {
      std::printf("gripper: activation failed: %s\n", gripper.last_error().c_str());
      ++failures;
    }
    const hw::GripperStatus g = gripper.GetStatus();
    std::printf(
        "gripper %s:%d unit %d: gACT %d gMOD %d gIMC %d gSTA %d gFLT 0x%02X (%s), "
        "positions %d %d %d\n",
        c.gripper.host.c_str(), c.gripper.port, c.gripper.unit_id, g.gACT, g.gMOD, g.gIMC, g.gSTA,
        g.gFLT, real::robotiq::FaultText(g.gFLT).c_str(), g.gPO[0], g.gPO[1], g.gPO[2]);
  } catch (const RuntimeFailure& e) {
    std::printf("gripper: FAILED: %s\n", e.what());
    ++failures;
  }

  if (!args.no_camera) {
    real::OpenniCamera camera(c.camera);
    try {
      camera.Open();
      const DepthFrame f = camera.Capture();
      int valid = 0;
      for (uint16_t d : f.depth_mm) valid += d != 0;
      std::printf(
          "camera %s: %dx%d fx %.1f fy %.1f, %d%% pixels with depth, colour %s, t %lld us\n",
          c.camera.device.c_str(), f.K.width, f.K.height, f.K.fx, f.K.fy,
          static_cast<int>(100.0 * valid / std::max<size_t>(1, f.depth_mm.size())),
          f.rgb.empty() ? "no" : "yes", static_cast<long long>(f.timestamp_us));
    } catch (const RuntimeFailure& e) {
      std::printf("camera: FAILED: %s\n", e.what());
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}

RunFn Setup(CLI::App& app) {
  auto args = std::make_shared<HwArgs>();
  app.require_subcommand(1);
  CLI::App* check = app.add_subcommand("check", "Connect to the real cell and print its state");
  check->add_option("--scene", args->scene, "Cell file (YAML) with a hardware: section")
      ->required();
  check->add_flag("--no-camera", args->no_camera, "Do not open the camera");
  check->add_flag("--activate", args->activate, "Activate (home) the gripper");
  CLI::App* script =
      app.add_subcommand("control-script", "Print the URScript program uploaded to the UR");
  return [args, check, script] {
    if (script->parsed()) {
      std::cout << real::ControlScript();
      return 0;
    }
    if (check->parsed()) return Check(*args);
    return 2;
  };
}

}  // namespace

KITTWIN_COMMAND(hw, "hw", "Real cell hardware: check the connections, print the control program",
                Setup);

}  // namespace kittwin::app
