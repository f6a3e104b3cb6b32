#include "robot/robot_model.h"

namespace kittwin::robot {

const Link* RobotModel::FindLink(const std::string& link_name) const {
  for (const Link& l : links)
    if (l.name == link_name) return &l;
  return nullptr;
}

const Joint* RobotModel::FindJoint(const std::string& joint_name) const {
  for (const Joint& j : joints)
    if (j.name == joint_name) return &j;
  return nullptr;
}

}  // namespace kittwin::robot
