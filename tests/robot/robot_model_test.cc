#include "robot/robot_model.h"

#include <gtest/gtest.h>

namespace kittwin::robot {
namespace {

TEST(RobotModelTest, FindsLinksAndJointsByName) {
  RobotModel m;
  m.links = {Link{"base", {}, {}, {}}, Link{"tip", {}, {}, {}}};
  Joint j;
  j.name = "j1";
  j.parent = "base";
  j.child = "tip";
  m.joints = {j};
  ASSERT_NE(m.FindLink("tip"), nullptr);
  EXPECT_EQ(m.FindLink("tip")->name, "tip");
  EXPECT_EQ(m.FindLink("nope"), nullptr);
  ASSERT_NE(m.FindJoint("j1"), nullptr);
  EXPECT_EQ(m.FindJoint("j1")->child, "tip");
  EXPECT_EQ(m.FindJoint("j2"), nullptr);
}

}  // namespace
}  // namespace kittwin::robot
