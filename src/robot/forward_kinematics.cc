#include "robot/forward_kinematics.h"

#include <stdexcept>

#include "common/error.h"

namespace kittwin::robot {

KinematicTree::KinematicTree(const RobotModel& model) : model_(model) {
  const int nj = static_cast<int>(model.joints.size());
  joint_parent_link_.assign(nj, -1);
  joint_source_.assign(nj, -1);
  joint_multiplier_.assign(nj, 1.0);
  joint_offset_.assign(nj, 0.0);
  for (int j = 0; j < nj; ++j) {
    const Joint& jt = model.joints[j];
    joint_parent_link_[j] = LinkIndex(jt.parent);
    KITTWIN_DEMAND_MSG(joint_parent_link_[j] >= 0 && joint_parent_link_[j] <= j,
                       "joint '" + jt.name + "' parent not before its child");
    if (jt.type != Joint::Type::kFixed && !jt.mimic) {
      joint_source_[j] = static_cast<int>(position_joints_.size());
      position_joints_.push_back(j);
    }
  }
  for (int j = 0; j < nj; ++j) {
    const Joint& jt = model.joints[j];
    if (jt.type == Joint::Type::kFixed || !jt.mimic) continue;
    // Follow mimic chains to an actuated joint.
    double mult = jt.mimic->multiplier, off = jt.mimic->offset;
    const Joint* src = model.FindJoint(jt.mimic->joint);
    int guard = 0;
    while (src && src->mimic && guard++ < nj) {
      off = mult * src->mimic->offset + off;
      mult *= src->mimic->multiplier;
      src = model.FindJoint(src->mimic->joint);
    }
    KITTWIN_DEMAND_MSG(src && guard < nj, "mimic chain of '" + jt.name + "' is broken");
    joint_source_[j] = PositionIndex(src->name);
    joint_multiplier_[j] = mult;
    joint_offset_[j] = off;
  }
}

const std::string& KinematicTree::position_name(int i) const {
  return model_.joints.at(position_joints_.at(i)).name;
}

int KinematicTree::PositionIndex(const std::string& joint) const {
  for (int i = 0; i < num_positions(); ++i)
    if (model_.joints[position_joints_[i]].name == joint) return i;
  return -1;
}

int KinematicTree::LinkIndex(const std::string& link) const {
  for (int i = 0; i < static_cast<int>(model_.links.size()); ++i)
    if (model_.links[i].name == link) return i;
  return -1;
}

Pose KinematicTree::JointMotion(const Joint& joint, double value) {
  Pose M = Pose::Identity();
  switch (joint.type) {
    case Joint::Type::kRevolute:
    case Joint::Type::kContinuous:
      M.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
      break;
    case Joint::Type::kPrismatic: M.translation() = joint.axis * value; break;
    case Joint::Type::kFixed: break;
  }
  return M;
}

std::vector<Pose> KinematicTree::LinkPoses(const Eigen::VectorXd& q, const Pose& X_WR) const {
  if (q.size() != num_positions()) {
    throw std::invalid_argument("KinematicTree::LinkPoses: " + std::to_string(q.size()) +
                                " positions given, model '" + model_.name + "' has " +
                                std::to_string(num_positions()));
  }
  std::vector<Pose> X(model_.links.size());
  X[0] = X_WR;
  for (size_t j = 0; j < model_.joints.size(); ++j) {
    const Joint& jt = model_.joints[j];
    double value = 0.0;
    if (joint_source_[j] >= 0) value = joint_multiplier_[j] * q[joint_source_[j]] + joint_offset_[j];
    X[j + 1] = X[joint_parent_link_[j]] * jt.X_PJ * JointMotion(jt, value);
  }
  return X;
}

Pose KinematicTree::LinkPose(const Eigen::VectorXd& q, const std::string& link,
                             const Pose& X_WR) const {
  const int i = LinkIndex(link);
  KITTWIN_DEMAND_MSG(i >= 0, "no link '" + link + "' in model '" + model_.name + "'");
  return LinkPoses(q, X_WR)[i];
}

}  // namespace kittwin::robot
