// `kittwin hw check --scene FILE`: connects to the real cell described by the cell file's
// `hardware:` section and prints the arm state and modes, the gripper status and one camera
// frame's summary, without moving anything (unless --activate: the gripper homes). Exit 0 if
// every device answered, 1 if one failed, 2 for a bad cell file (InputError).
// `kittwin hw control-script`: prints the URScript program the real arm backend uploads.
// Bring-up: `hw move --joints Q | --pose P` (a straight joint move from the actual joints, timed
// within the cell's speed caps and arm.time_scale and checked by the backend against the joint
// limits and workspace box; no collision check), `hw gripper activate|open|close|mode M`, each
// after a confirmation (--yes skips), and `hw camera capture --out DIR` (one frame in the
// `kittwin render` folder format, posed from the arm). Exit 1 when the device refuses or fails.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.h"
#include "common/error.h"
#include "planning/time_parameterization.h"
#include "real/real_cell.h"
#include "render/frame_writer.h"
#include "robot/ur10_kinematics.h"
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
  bool yes = false;
  std::string joints, pose, gripper_action, out;
  int mode = 0;
};

// "a,b,c,..." as n numbers; InputError naming the option otherwise.
std::vector<double> NumberList(const std::string& option, const std::string& text, size_t n) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (item.find_first_not_of(" ", used) != std::string::npos) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw InputError("option " + option + ": value '" + text + "': '" + item + "' is not a number");
    }
  }
  if (v.size() != n) {
    throw InputError("option " + option + ": value '" + text + "' must be " + std::to_string(n) +
                     " comma-separated numbers");
  }
  return v;
}

bool Confirm(bool yes, const std::string& what) {
  if (yes) return true;
  std::printf("%s Type yes to go on: ", what.c_str());
  std::fflush(stdout);
  std::string line;
  if (std::getline(std::cin, line) && line == "yes") return true;
  std::fprintf(stderr, "kittwin hw: not confirmed; nothing was sent\n");
  return false;
}

// The joints of --joints, or the IK nearest the actual joints of --pose (flange in the base
// frame: x,y,z m and a rotation vector rx,ry,rz rad, as the UR pendant shows it).
robot::JointVector MoveTarget(const HwArgs& args, const robot::JointVector& q0) {
  if (!args.joints.empty()) {
    const auto v = NumberList("--joints", args.joints, 6);
    return Eigen::Map<const robot::JointVector>(v.data());
  }
  const auto v = NumberList("--pose", args.pose, 6);
  const Eigen::Vector3d r(v[3], v[4], v[5]);
  Pose X_BF = Pose::Identity();
  if (r.norm() > 1e-12) X_BF.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  X_BF.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  const auto q = robot::Ur10Kinematics().InverseNearest(X_BF, q0);
  if (!q) throw InputError("option --pose: value '" + args.pose + "' is out of the arm's reach");
  return *q;
}

int Move(const HwArgs& args) {
  const scene::Scene s = scene::LoadScene(args.scene);
  const real::RealCellConfig c = real::ParseRealCellConfig(s.hardware);
  real::UrArm arm(c.arm);
  arm.Connect();
  const robot::JointVector q0 = arm.GetState().q;
  const robot::JointVector q1 = MoveTarget(args, q0);
  planning::TimingParams timing;
  timing.max_velocity = robot::JointVector::Constant(0.98 * c.arm.limits.max_joint_speed_rad_s);
  timing.max_flange_speed_m_s = 0.98 * c.arm.limits.max_tcp_speed_m_s;
  timing.flange_position = [](const robot::JointVector& q) {
    return Eigen::Vector3d(real::Ur10Flange(q).translation());
  };
  const robot::JointTrajectory t = planning::TimeParameterize({q0, q1}, timing);
  char what[400];
  std::snprintf(what, sizeof(what),
                "kittwin hw move: from q = %.4f %.4f %.4f %.4f %.4f %.4f\n"
                "  to q = %.4f %.4f %.4f %.4f %.4f %.4f in %.1f s (time scale %.2f), a straight "
                "joint move with NO collision check.",
                q0[0], q0[1], q0[2], q0[3], q0[4], q0[5], q1[0], q1[1], q1[2], q1[3], q1[4], q1[5],
                t.duration_s() * c.arm.time_scale, c.arm.time_scale);
  if (!Confirm(args.yes, what)) return 1;
  const hw::MotionResult r = arm.Execute(t);
  std::printf("kittwin hw move: %s%s%s\n", hw::ToString(r.status), r.message.empty() ? "" : ": ",
              r.message.c_str());
  return r.ok() ? 0 : 1;
}

int Gripper(const HwArgs& args) {
  const scene::Scene s = scene::LoadScene(args.scene);
  const real::RealCellConfig c = real::ParseRealCellConfig(s.hardware);
  real::RobotiqGripper g(c.gripper);
  g.Connect();
  const std::string& a = args.gripper_action;
  if (!Confirm(args.yes, "kittwin hw gripper " + a + ": the fingers will move.")) return 1;
  bool ok = true;
  if (a == "activate") {
    ok = g.Activate(c.gripper.mode_change_timeout_s);
  } else if (a == "mode") {
    g.SetMode(static_cast<hw::GripperMode>(args.mode));
  } else {
    g.Command(a == "close" ? 255 : 0, 128, 100);
    g.WaitForMotion(c.gripper.mode_change_timeout_s);
  }
  const hw::GripperStatus st = g.GetStatus();
  ok = ok && st.gFLT == 0 && g.last_error().empty();
  std::printf("kittwin hw gripper %s: %s; gACT %d gMOD %d gIMC %d gSTA %d gFLT 0x%02X (%s), "
              "positions %d %d %d\n",
              a.c_str(), ok ? "done" : ("FAILED: " + g.last_error()).c_str(), st.gACT, st.gMOD,
              st.gIMC, st.gSTA, st.gFLT, real::robotiq::FaultText(st.gFLT).c_str(), st.gPO[0],
              st.gPO[1], st.gPO[2]);
  return ok ? 0 : 1;
}

// One frame posed from the arm (X_WC = X_WR X_BF X_FC) into DIR, as `kittwin render` writes.
int Capture(const HwArgs& args) {
  const scene::Scene s = scene::LoadScene(args.scene);
  const real::RealCellConfig c = real::ParseRealCellConfig(s.hardware);
  real::UrArm arm(c.arm);
  arm.Connect();
  std::unique_ptr<hw::RgbdCamera> camera;
  if (const auto net = real::ParseNetCameraDevice(c.camera.device)) {
    auto n = std::make_unique<real::NetCamera>(net->first, net->second, c.camera.frame_timeout_s);
    n->Open();
    camera = std::move(n);
  } else {
    auto o = std::make_unique<real::OpenniCamera>(c.camera);
    o->Open();
    camera = std::move(o);
  }
  PosedFrame f;
  f.frame = camera->Capture();
  f.X_WC = s.X_WR * arm.GetState().X_BF * c.X_FC;
  render::WriteFrame(args.out, f);
  std::printf("kittwin hw camera capture: %s/ (depth.png, camera.json%s)\n", args.out.c_str(),
              f.frame.rgb.empty() ? "" : ", color.png");
  return 0;
}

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

RunFn SetupHw(CLI::App& app) {
  auto args = std::make_shared<HwArgs>();
  app.require_subcommand(1);
  CLI::App* check = app.add_subcommand("check", "Connect to the real cell and print its state");
  check->add_option("--scene", args->scene, "Cell file (YAML) with a hardware: section")
      ->required();
  check->add_flag("--no-camera", args->no_camera, "Do not open the camera");
  check->add_flag("--activate", args->activate, "Activate (home) the gripper");
  CLI::App* script =
      app.add_subcommand("control-script", "Print the URScript program uploaded to the UR");
  CLI::App* move = app.add_subcommand("move", "Move the arm to joints or a flange pose");
  move->add_option("--scene", args->scene, "Cell file (YAML)")->required();
  auto* joints = move->add_option("--joints", args->joints, "Six joints, rad: a,b,c,d,e,f");
  auto* pose = move->add_option("--pose", args->pose, "Flange in the base frame: x,y,z,rx,ry,rz");
  joints->excludes(pose);
  move->add_flag("--yes", args->yes, "Do not ask for a confirmation");
  CLI::App* gripper = app.add_subcommand("gripper", "Activate, open, close or set the mode");
  gripper->add_option("action", args->gripper_action, "activate, open, close or mode")
      ->required()
      ->check(CLI::IsMember({"activate", "open", "close", "mode"}));
  gripper->add_option("M", args->mode, "mode: 0 basic, 1 pinch, 2 wide, 3 scissor")
      ->check(CLI::Range(0, 3));
  gripper->add_option("--scene", args->scene, "Cell file (YAML)")->required();
  gripper->add_flag("--yes", args->yes, "Do not ask for a confirmation");
  CLI::App* camera = app.add_subcommand("camera", "The camera");
  CLI::App* capture = camera->add_subcommand("capture", "One frame in the kittwin render format");
  camera->require_subcommand(1);
  capture->add_option("--scene", args->scene, "Cell file (YAML)")->required();
  capture->add_option("--out", args->out, "Frame folder")->required();
  return [args, check, script, move, gripper, capture] {
    if (script->parsed()) {
      std::cout << real::ControlScript();
      return 0;
    }
    if (check->parsed()) return Check(*args);
    if (move->parsed()) {
      if (args->joints.empty() && args->pose.empty()) {
        throw InputError("kittwin hw move: give --joints or --pose");
      }
      return Move(*args);
    }
    if (gripper->parsed()) return Gripper(*args);
    if (capture->parsed()) return Capture(*args);
    return 2;
  };
}

}  // namespace

KITTWIN_COMMAND(hw, "hw", "Real cell hardware: check, bring-up moves, gripper, camera capture",
                SetupHw);

}  // namespace kittwin::app
