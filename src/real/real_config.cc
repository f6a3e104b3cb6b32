#include "real/real_config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <utility>

#include "common/error.h"

namespace kittwin::real {
namespace {

std::string Ctx(const ParamSet& p) {
  return p.context().empty() ? std::string("hardware") : p.context();
}

void Require(const ParamSet& p, const std::string& key, const std::string& what) {
  if (!p.Has(key)) {
    throw InputError(Ctx(p) + ": key '" + key + "' is missing (" + what + ")");
  }
}

// ParamSet has no text read: Choice() with the value itself as the only choice marks the key as
// read (so RejectUnknown works) and returns it.
std::string Text(const ParamSet& p, const std::string& key, const std::string& fallback) {
  if (!p.Has(key)) return p.Choice(key, fallback, {fallback});
  const std::string v = p.values().at(key);
  p.Choice(key, fallback, {v});
  return v;
}

std::string Host(const ParamSet& p, const std::string& key) {
  Require(p, key, "an IPv4 address or host name");
  const std::string v = Text(p, key, "");
  if (v.empty() || v.find_first_of(" \t/:") != std::string::npos) {
    throw InputError(Ctx(p) + ": key '" + key + "': value '" + v +
                     "' is not an IPv4 address or host name");
  }
  return v;
}

std::vector<double> Numbers(const ParamSet& p, const std::string& key, size_t n, double lo,
                            double hi, const std::vector<double>& fallback) {
  if (!p.Has(key)) {
    Text(p, key, "");
    return fallback;
  }
  const std::string v = Text(p, key, "");
  std::vector<double> out;
  std::stringstream ss(v);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const char* s = item.c_str();
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(s, &end);
    while (end && *end == ' ') ++end;
    if (end == s || *end != '\0' || errno != 0 || !std::isfinite(x)) {
      throw InputError(Ctx(p) + ": key '" + key + "': value '" + v + "': '" + item +
                       "' is not a number");
    }
    if (x < lo || x > hi) {
      std::ostringstream m;
      m << Ctx(p) << ": key '" << key << "': value '" << v << "': " << x << " is outside [" << lo
        << ", " << hi << "]";
      throw InputError(m.str());
    }
    out.push_back(x);
  }
  if (out.size() != n) {
    throw InputError(Ctx(p) + ": key '" + key + "': value '" + v + "' must be " +
                     std::to_string(n) + " comma-separated numbers");
  }
  return out;
}

Eigen::Vector3d Vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// A joint angle's bounds as a key may give them, rad (a turn either way, and a little more).
constexpr double kJointLo = -2 * M_PI - 1e-3, kJointHi = 2 * M_PI + 1e-3;

// Two keys of `n` Numbers in [lo, hi] each (absent: the fallbacks), every component of the first
// below the second's. InputError "keys 'MIN'/'MAX': <below(i)>" for the first component i not.
std::pair<std::vector<double>, std::vector<double>> Bounds(
    const ParamSet& p, const std::string& min_key, const std::string& max_key, size_t n, double lo,
    double hi, const std::vector<double>& min_fallback, const std::vector<double>& max_fallback,
    const std::function<std::string(int)>& below) {
  auto b = std::make_pair(Numbers(p, min_key, n, lo, hi, min_fallback),
                          Numbers(p, max_key, n, lo, hi, max_fallback));
  for (size_t i = 0; i < n; ++i) {
    if (!(b.first[i] < b.second[i])) {
      throw InputError(Ctx(p) + ": keys '" + min_key + "'/'" + max_key +
                       "': " + below(static_cast<int>(i)));
    }
  }
  return b;
}

// start_joints: six joints within the limits whose flange lies in the workspace box.
std::optional<robot::JointVector> StartJoints(const ParamSet& p, const MotionLimits& limits) {
  const auto v = Numbers(p, "start_joints", 6, kJointLo, kJointHi, {});
  if (v.empty()) return std::nullopt;  // absent (a value given has six numbers)
  const robot::JointVector q = Eigen::Map<const robot::JointVector>(v.data());
  const std::string value = p.values().at("start_joints");
  if (auto why = CheckSetpoints({q}, 0.008, limits)) {
    throw InputError(Ctx(p) + ": key 'start_joints': value '" + value + "': " +
                     why->substr(why->find(':') + 2));
  }
  return q;
}

}  // namespace

std::vector<std::string> RealCellConfigKeys() {
  return {"arm.host",
          "arm.rtde_port",
          "arm.script_port",
          "arm.connect_timeout_s",
          "arm.watchdog_s",
          "arm.script_start_timeout_s",
          "arm.ack_timeout_s",
          "arm.settle_timeout_s",
          "arm.stream_stall_timeout_s",
          "arm.time_scale",
          "arm.servo_lookahead_s",
          "arm.servo_gain",
          "arm.stop_decel_rad_s2",
          "arm.start_tolerance_rad",
          "arm.arrival_tolerance_rad",
          "arm.max_joint_speed_rad_s",
          "arm.max_tcp_speed_m_s",
          "arm.joint_min_rad",
          "arm.joint_max_rad",
          "workspace.min_m",
          "workspace.max_m",
          "gripper.host",
          "gripper.port",
          "gripper.unit_id",
          "gripper.response_timeout_s",
          "gripper.poll_period_s",
          "gripper.mode_change_timeout_s",
          "camera.device",
          "camera.width",
          "camera.height",
          "camera.fps",
          "camera.colour",
          "camera.registration",
          "camera.frame_timeout_s",
          "camera.oni_repeat",
          "camera.fov_deg",
          "hand_eye.translation_m",
          "hand_eye.rpy_rad",
          "start_joints"};
}

RealCellConfig ParseRealCellConfig(const ParamSet& p) {
  RealCellConfig c;
  UrArmConfig& a = c.arm;
  a.host = Host(p, "arm.host");
  a.rtde_port = p.Int("arm.rtde_port", 30004, 1, 65535);
  a.script_port = p.Int("arm.script_port", 30002, 1, 65535);
  a.connect_timeout_s = p.Double("arm.connect_timeout_s", 2.0, 0.1, 60.0);
  a.watchdog_s = p.Double("arm.watchdog_s", 0.1, 0.02, 1.0);
  a.script_start_timeout_s = p.Double("arm.script_start_timeout_s", 3.0, 0.5, 60.0);
  a.ack_timeout_s = p.Double("arm.ack_timeout_s", 0.5, 0.05, 10.0);
  a.settle_timeout_s = p.Double("arm.settle_timeout_s", 2.0, 0.1, 30.0);
  a.stream_stall_timeout_s = p.Double("arm.stream_stall_timeout_s", 0.1, 0.02, 1.0);
  a.time_scale = p.Double("arm.time_scale", 1.0, 1.0, 20.0);
  a.servo_lookahead_s = p.Double("arm.servo_lookahead_s", 0.1, 0.03, 0.2);
  a.servo_gain = p.Double("arm.servo_gain", 300, 100, 2000);
  a.stop_decel_rad_s2 = p.Double("arm.stop_decel_rad_s2", 2.0, 0.5, 20.0);
  a.start_tolerance_rad = p.Double("arm.start_tolerance_rad", 0.02, 0.001, 0.2);
  a.arrival_tolerance_rad = p.Double("arm.arrival_tolerance_rad", 0.01, 0.001, 0.2);
  Require(p, "arm.max_joint_speed_rad_s", "the speed cap of every joint, rad/s");
  a.limits.max_joint_speed_rad_s = p.Double("arm.max_joint_speed_rad_s", 1.0, 0.01, 3.15);
  a.limits.max_tcp_speed_m_s = p.Double("arm.max_tcp_speed_m_s", 0.5, 0.01, 2.0);
  const MotionLimits defaults;
  const auto q = Bounds(p, "arm.joint_min_rad", "arm.joint_max_rad", 6, kJointLo, kJointHi,
                        {defaults.q_min_rad.data(), defaults.q_min_rad.data() + 6},
                        {defaults.q_max_rad.data(), defaults.q_max_rad.data() + 6},
                        [](int j) { return "joint " + std::to_string(j + 1) + " has min >= max"; });
  a.limits.q_min_rad = Eigen::Map<const robot::JointVector>(q.first.data());
  a.limits.q_max_rad = Eigen::Map<const robot::JointVector>(q.second.data());
  Require(p, "workspace.min_m", "the workspace box corner \"x,y,z\" in the robot base frame, m");
  Require(p, "workspace.max_m", "the workspace box corner \"x,y,z\" in the robot base frame, m");
  const auto box = Bounds(p, "workspace.min_m", "workspace.max_m", 3, -2.0, 2.0, {}, {}, [](int i) {
    return "min " + std::string(1, "xyz"[i]) + " is not below max";
  });
  a.limits.workspace_min_m = Vec3(box.first);
  a.limits.workspace_max_m = Vec3(box.second);

  RobotiqConfig& g = c.gripper;
  g.host = Host(p, "gripper.host");
  g.port = p.Int("gripper.port", 502, 1, 65535);
  g.unit_id = p.Int("gripper.unit_id", 2, 0, 247);
  g.response_timeout_s = p.Double("gripper.response_timeout_s", 0.5, 0.01, 10.0);
  g.poll_period_s = p.Double("gripper.poll_period_s", 0.01, 0.001, 1.0);
  g.mode_change_timeout_s = p.Double("gripper.mode_change_timeout_s", 5.0, 0.1, 60.0);

  OpenniConfig& k = c.camera;
  k.device = Text(p, "camera.device", "any");
  if (k.device.empty()) throw InputError(Ctx(p) + ": key 'camera.device': empty value");
  k.width = p.Int("camera.width", 640, 160, 1920);
  k.height = p.Int("camera.height", 480, 120, 1080);
  k.fps = p.Int("camera.fps", 30, 1, 120);
  k.colour = p.Bool("camera.colour", true);
  k.registration = p.Bool("camera.registration", false);
  k.frame_timeout_s = p.Double("camera.frame_timeout_s", 2.0, 0.05, 30.0);
  k.oni_repeat = p.Bool("camera.oni_repeat", false);
  // Only used when the device or .oni reports no field of view; absent = not set (then such a
  // device fails to open, rather than getting made-up intrinsics).
  const auto fov = Numbers(p, "camera.fov_deg", 2, 1.0, 179.0, {0.0, 0.0});
  k.fov_deg = {fov[0], fov[1]};

  Require(p, "hand_eye.translation_m", "camera origin \"x,y,z\" in the flange frame, m");
  Require(p, "hand_eye.rpy_rad", "camera roll,pitch,yaw in the flange frame, rad");
  const auto t = Numbers(p, "hand_eye.translation_m", 3, -1.0, 1.0, {});
  const auto r = Numbers(p, "hand_eye.rpy_rad", 3, -2 * M_PI, 2 * M_PI, {});
  c.X_FC = PoseFromXyzRpy(t[0], t[1], t[2], r[0], r[1], r[2]);
  c.start_joints = StartJoints(p, a.limits);

  p.RejectUnknown();
  return c;
}

}  // namespace kittwin::real
