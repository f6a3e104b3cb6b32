// ParseRealCellConfig: declared keys with defaults and ranges, required keys, and clear
// InputErrors naming the key and value for bad, missing and unknown keys.
#include "real/real_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/error.h"

namespace kittwin::real {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

ParamSet Minimal() {
  ParamSet p("scenes/real_cell.yaml: hardware");
  p.Set("arm.host", "192.168.1.10");
  p.Set("arm.max_joint_speed_rad_s", "0.5");
  p.Set("gripper.host", "192.168.1.11");
  p.Set("workspace.min_m", "-1.0,-1.0,0.0");
  p.Set("workspace.max_m", "1.0, 1.0, 1.2");
  p.Set("hand_eye.translation_m", "0,0.095,0.035");
  p.Set("hand_eye.rpy_rad", "0,0,0");
  return p;
}

// The InputError ParseRealCellConfig gives, or "(accepted)".
std::string ErrorOf(const ParamSet& p) {
  try {
    ParseRealCellConfig(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(RealConfigTest, MinimalConfigGetsTheDocumentedDefaults) {
  const RealCellConfig c = ParseRealCellConfig(Minimal());
  EXPECT_EQ(c.arm.host, "192.168.1.10");
  EXPECT_EQ(c.arm.rtde_port, 30004);
  EXPECT_EQ(c.arm.script_port, 30002);
  EXPECT_DOUBLE_EQ(c.arm.watchdog_s, 0.1);
  EXPECT_DOUBLE_EQ(c.arm.time_scale, 1.0);
  EXPECT_DOUBLE_EQ(c.arm.limits.max_joint_speed_rad_s, 0.5);
  EXPECT_DOUBLE_EQ(c.arm.limits.workspace_max_m.z(), 1.2);
  EXPECT_NEAR(c.arm.limits.q_max_rad[2], M_PI, 1e-12);
  EXPECT_EQ(c.gripper.host, "192.168.1.11");
  EXPECT_EQ(c.gripper.port, 502);
  EXPECT_EQ(c.gripper.unit_id, 2);
  EXPECT_EQ(c.camera.device, "any");
  EXPECT_EQ(c.camera.width, 640);
  EXPECT_EQ(c.camera.fps, 30);
  EXPECT_EQ(c.camera.fov_deg[0], 0.0);  // not set: only a device without a FOV needs it
  EXPECT_EQ(c.camera.fov_deg[1], 0.0);
  EXPECT_NEAR(c.X_FC.translation().y(), 0.095, 1e-12);
}

TEST(RealConfigTest, EveryKeyCanBeSet) {
  ParamSet p = Minimal();
  p.Set("arm.rtde_port", "40004");
  p.Set("arm.time_scale", "4");
  p.Set("arm.joint_min_rad", "-3,-3,-3,-3,-3,-3");
  p.Set("arm.joint_max_rad", "3,3,3,3,3,3");
  p.Set("gripper.unit_id", "9");
  p.Set("camera.device", "recordings/cell.oni");
  p.Set("camera.colour", "false");
  p.Set("camera.fov_deg", "58, 45.5");
  p.Set("hand_eye.rpy_rad", "0,0,1.5707963");
  const RealCellConfig c = ParseRealCellConfig(p);
  EXPECT_EQ(c.arm.rtde_port, 40004);
  EXPECT_DOUBLE_EQ(c.arm.time_scale, 4.0);
  EXPECT_DOUBLE_EQ(c.arm.limits.q_min_rad[4], -3.0);
  EXPECT_EQ(c.gripper.unit_id, 9);
  EXPECT_EQ(c.camera.device, "recordings/cell.oni");
  EXPECT_FALSE(c.camera.colour);
  EXPECT_DOUBLE_EQ(c.camera.fov_deg[0], 58.0);
  EXPECT_DOUBLE_EQ(c.camera.fov_deg[1], 45.5);
  EXPECT_NEAR(c.X_FC.linear()(1, 0), 1.0, 1e-6);
  EXPECT_EQ(RealCellConfigKeys().size(), 39u);
}

TEST(RealConfigTest, StartJointsMustPutTheFlangeInsideTheWorkspaceBox) {
  ParamSet p = Minimal();
  EXPECT_FALSE(ParseRealCellConfig(p).start_joints.has_value());
  p.Set("start_joints", "3.1416, -1.5708, 1.5708, -1.5708, -1.5708, 0");
  const RealCellConfig c = ParseRealCellConfig(p);
  ASSERT_TRUE(c.start_joints.has_value());
  EXPECT_NEAR((*c.start_joints)[0], 3.1416, 1e-12);
  ParamSet q = Minimal();
  q.Set("workspace.min_m", "-0.2,-1.0,0.0");
  q.Set("start_joints", "0, -1.5708, 1.5708, -1.5708, -1.5708, 0");  // the twin's home: x -0.69
  EXPECT_THAT(ErrorOf(q),
              AllOf(HasSubstr("key 'start_joints'"), HasSubstr("outside the workspace box")));
}

TEST(RealConfigTest, MissingRequiredKeysAreNamed) {
  for (const char* key :
       {"arm.host", "gripper.host", "arm.max_joint_speed_rad_s", "workspace.min_m",
        "workspace.max_m", "hand_eye.translation_m", "hand_eye.rpy_rad"}) {
    ParamSet full = Minimal();
    ParamSet p("scenes/real_cell.yaml: hardware");
    for (const auto& [k, v] : full.values())
      if (k != key) p.Set(k, v);
    EXPECT_THAT(ErrorOf(p), AllOf(HasSubstr(std::string("key '") + key + "' is missing"),
                                  HasSubstr("scenes/real_cell.yaml")));
  }
}

TEST(RealConfigTest, BadValuesNameKeyAndValue) {
  struct Case {
    const char* key;
    const char* value;
    const char* expect;
  };
  const Case cases[] = {
      {"arm.rtde_port", "70000", "outside"},
      {"arm.watchdog_s", "abc", "not a number"},
      {"arm.time_scale", "0.5", "outside"},
      {"arm.host", "10.0.0.1:30004", "not an IPv4 address"},
      {"workspace.min_m", "1,2", "must be 3 comma-separated numbers"},
      {"workspace.max_m", "1,x,2", "'x' is not a number"},
      {"workspace.max_m", "-2,1,1", "min x is not below max"},
      {"arm.joint_max_rad", "1,1,1,1,1,7", "outside"},
      {"camera.colour", "maybe", "not a boolean"},
      {"gripper.unit_id", "300", "outside"},
      {"camera.fov_deg", "57.5", "must be 2 comma-separated numbers"},
      {"camera.fov_deg", "57.5,200", "outside"},
      {"camera.fov_deg", "wide,45", "'wide' is not a number"},
  };
  for (const auto& c : cases) {
    ParamSet p = Minimal();
    p.Set(c.key, c.value, "line 12");
    EXPECT_THAT(ErrorOf(p), AllOf(HasSubstr(c.key), HasSubstr(c.expect)));
  }
}

TEST(RealConfigTest, UnknownKeysAreRejected) {
  ParamSet p = Minimal();
  p.Set("arm.hots", "1.2.3.4");
  EXPECT_THAT(ErrorOf(p), HasSubstr("unknown key(s) 'arm.hots'"));
}

}  // namespace
}  // namespace kittwin::real

#ifdef KITTWIN_HAVE_SCENE
#include "scene/scene.h"

namespace kittwin::real {
namespace {

TEST(RealConfigTest, TheExampleCellFileLoadsAndParses) {
  const scene::Scene s = scene::LoadScene("scenes/real_cell.example.yaml");
  EXPECT_EQ(s.backend, "real");
  const RealCellConfig c = ParseRealCellConfig(s.hardware);
  EXPECT_EQ(c.arm.host, "192.168.1.10");
  EXPECT_EQ(c.gripper.host, "192.168.1.11");
  EXPECT_DOUBLE_EQ(c.arm.time_scale, 4.0);
  EXPECT_DOUBLE_EQ(c.arm.limits.max_joint_speed_rad_s, 0.5);
  EXPECT_DOUBLE_EQ(c.arm.limits.q_max_rad[1], 0.0);
  EXPECT_DOUBLE_EQ(c.arm.limits.workspace_min_m.z(), 0.03);
  EXPECT_EQ(c.camera.device, "any");
  EXPECT_DOUBLE_EQ(c.camera.fov_deg[0], 57.5);
  EXPECT_DOUBLE_EQ(c.camera.fov_deg[1], 45.0);
  // The twin's camera mount and the calibrated hand-eye agree in the example.
  EXPECT_LT((c.X_FC.translation() - s.camera.X_FC.translation()).norm(), 1e-12);
  // Every declared key is in the example, so it documents them all.
  for (const auto& key : RealCellConfigKeys()) EXPECT_TRUE(s.hardware.Has(key)) << key;
}

TEST(RealConfigTest, ABadHardwareValueInTheFileNamesFileAndKey) {
  const scene::Scene s = scene::LoadScene("scenes/real_cell.example.yaml");
  ParamSet p = s.hardware;
  p.Set("arm.watchdog_s", "5");
  EXPECT_THAT(ErrorOf(p),
              AllOf(HasSubstr("real_cell.example.yaml: hardware"), HasSubstr("arm.watchdog_s")));
}

}  // namespace
}  // namespace kittwin::real
#endif
