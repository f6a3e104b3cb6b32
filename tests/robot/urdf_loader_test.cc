#include "robot/urdf_loader.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace kittwin::robot {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const fs::path& p) {
  try {
    LoadUrdf(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

fs::path WriteTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "kittwin_urdf_loader_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

const char* kTwoLinks = R"(<?xml version="1.0"?>
<robot name="t">
  <link name="a"/>
  <link name="b">%GEOM%</link>
  <joint name="j" type="%TYPE%">
    <parent link="a"/><child link="b"/>
    <origin xyz="0 0 1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    %LIMIT%
  </joint>
</robot>)";

std::string Make(const std::string& type, const std::string& limit, const std::string& geom = "") {
  std::string s = kTwoLinks;
  auto rep = [&](const std::string& k, const std::string& v) { s.replace(s.find(k), k.size(), v); };
  rep("%GEOM%", geom);
  rep("%TYPE%", type);
  rep("%LIMIT%", limit);
  return s;
}

TEST(UrdfLoaderTest, LoadsTheUr10InTreeOrder) {
  const RobotModel m = LoadUrdf("assets/robots/ur10.urdf");
  EXPECT_EQ(m.name, "ur10");
  EXPECT_EQ(m.root_link, "base_link");
  ASSERT_EQ(m.links.size(), 8u);
  ASSERT_EQ(m.joints.size(), 7u);
  const char* links[] = {"base_link", "shoulder_link", "upper_arm_link", "forearm_link",
                         "wrist_1_link", "wrist_2_link", "wrist_3_link", "flange"};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(m.links[i].name, links[i]);
  for (size_t j = 0; j < m.joints.size(); ++j) EXPECT_EQ(m.joints[j].child, m.links[j + 1].name);
  const Joint* elbow = m.FindJoint("elbow_joint");
  ASSERT_NE(elbow, nullptr);
  EXPECT_EQ(elbow->type, Joint::Type::kRevolute);
  EXPECT_NEAR(elbow->upper, M_PI, 1e-12);
  EXPECT_NEAR(elbow->effort, 150.0, 1e-12);
  EXPECT_NEAR(elbow->velocity, M_PI, 1e-12);
  const Joint* base = m.FindJoint("shoulder_pan_joint");
  EXPECT_NEAR(base->lower, -2 * M_PI, 1e-12);
  EXPECT_NEAR(base->velocity, 120 * M_PI / 180, 1e-12);
  EXPECT_EQ(m.FindJoint("flange_fixed_joint")->type, Joint::Type::kFixed);
  double mass = 0;
  for (const Link& l : m.links) mass += l.inertial ? l.inertial->mass_kg : 0.0;
  EXPECT_NEAR(mass, 4.0 + 7.1 + 12.7 + 4.27 + 2.0 + 2.0 + 0.365, 1e-9);
  // Every moving link has collision geometry, and inertias are positive definite.
  for (size_t i = 0; i + 1 < m.links.size(); ++i) {
    EXPECT_FALSE(m.links[i].collisions.empty()) << m.links[i].name;
    ASSERT_TRUE(m.links[i].inertial.has_value());
    EXPECT_GT(m.links[i].inertial->inertia.eigenvalues().real().minCoeff(), 0.0);
  }
}

TEST(UrdfLoaderTest, LoadsTheGripperWithCameraAndToolPoint) {
  const RobotModel m = LoadUrdf("assets/robots/robotiq_3f.urdf");
  EXPECT_EQ(m.root_link, "gripper_base");
  EXPECT_NE(m.FindLink("palm"), nullptr);
  EXPECT_NE(m.FindLink("tool_point"), nullptr);
  EXPECT_NE(m.FindLink("camera"), nullptr);
  EXPECT_NE(m.FindLink("camera_body"), nullptr);
  for (const char* f : {"a", "b", "c"})
    for (int k = 0; k < 4; ++k)
      EXPECT_NE(m.FindLink(std::string("finger_") + f + "_link_" + std::to_string(k)), nullptr);
  EXPECT_EQ(m.FindJoint("palm_finger_a_joint")->type, Joint::Type::kFixed);
  const Joint* sb = m.FindJoint("palm_finger_b_joint");
  ASSERT_NE(sb, nullptr);
  EXPECT_NEAR(sb->lower, -0.1784, 1e-12);
  EXPECT_NEAR(sb->upper, 0.192, 1e-12);
  const Joint* prox = m.FindJoint("finger_c_joint_1");
  EXPECT_NEAR(prox->lower, 0.0495, 1e-12);
  EXPECT_NEAR(prox->upper, 1.2218, 1e-12);
  EXPECT_NEAR(m.FindJoint("finger_a_joint_3")->lower, -1.2217, 1e-12);
  EXPECT_NEAR(m.FindLink("palm")->inertial->mass_kg, 1.3, 1e-12);
  EXPECT_NEAR(m.FindLink("finger_b_link_1")->inertial->mass_kg, 0.15, 1e-12);
  for (size_t j = 0; j < m.joints.size(); ++j) EXPECT_EQ(m.joints[j].child, m.links[j + 1].name);
}

TEST(UrdfLoaderTest, MissingFileNamesIt) {
  const std::string e = ErrorOf("no/such/robot.urdf");
  EXPECT_NE(e.find("no/such/robot.urdf"), std::string::npos) << e;
}

TEST(UrdfLoaderTest, BrokenXmlIsAnInputError) {
  const fs::path p = WriteTemp("broken.urdf", "<robot name='x'><link name='a'>");
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find("broken.urdf"), std::string::npos) << e;
}

TEST(UrdfLoaderTest, RevoluteWithoutLimitIsAnInputError) {
  const fs::path p = WriteTemp("nolimit.urdf", Make("revolute", ""));
  EXPECT_FALSE(ErrorOf(p).empty());
}

TEST(UrdfLoaderTest, FloatingJointIsAnInputError) {
  const fs::path p = WriteTemp("floating.urdf", Make("floating", ""));
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find("joint 'j'"), std::string::npos) << e;
}

TEST(UrdfLoaderTest, MissingMeshNamesLinkAndFile) {
  const fs::path p = WriteTemp(
      "mesh.urdf", Make("fixed", "", "<visual><geometry><mesh filename='gone.stl'/></geometry>"
                                     "</visual>"));
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find("link 'b'"), std::string::npos) << e;
  EXPECT_NE(e.find("gone.stl"), std::string::npos) << e;
}

TEST(UrdfLoaderTest, ResolvesMeshesRelativeToTheUrdf) {
  const fs::path p = WriteTemp(
      "meshok.urdf", Make("continuous", "", "<collision><geometry><mesh filename='m.stl' "
                                            "scale='2 2 2'/></geometry></collision>"));
  std::ofstream(p.parent_path() / "m.stl") << "solid m\nendsolid m\n";
  const RobotModel m = LoadUrdf(p);
  ASSERT_EQ(m.links[1].collisions.size(), 1u);
  EXPECT_EQ(m.links[1].collisions[0].mesh, (p.parent_path() / "m.stl").lexically_normal());
  EXPECT_EQ(m.links[1].collisions[0].mesh_scale, Eigen::Vector3d(2, 2, 2));
  EXPECT_TRUE(std::isinf(m.joints[0].upper));
}

TEST(UrdfLoaderTest, PackageUrlIsAnInputError) {
  const fs::path p = WriteTemp(
      "pkg.urdf", Make("fixed", "", "<visual><geometry><mesh filename='package://x/m.stl'/>"
                                    "</geometry></visual>"));
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find("package://"), std::string::npos) << e;
}

}  // namespace
}  // namespace kittwin::robot
