// Forward kinematics of any RobotModel by walking its URDF joints in tree order: the pose of
// every link in the root frame (or a given world pose of the root), for positions of the
// model's actuated joints (movable, not mimic; in tree order). Radians / metres.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/pose.h"
#include "robot/robot_model.h"

namespace kittwin::robot {

class KinematicTree {
 public:
  /// Keeps a reference to `model`, which must outlive this object.
  explicit KinematicTree(const RobotModel& model);

  const RobotModel& model() const { return model_; }
  /// Number of actuated positions (movable joints that do not mimic another).
  int num_positions() const { return static_cast<int>(position_joints_.size()); }
  /// Name of actuated position i (a joint name).
  const std::string& position_name(int i) const;
  /// Index of the actuated position driven by `joint`, or -1 (fixed, mimic or unknown).
  int PositionIndex(const std::string& joint) const;
  /// Index of `link` in model().links, or -1.
  int LinkIndex(const std::string& link) const;

  /// X_W<link> for every link in model().links order, with the root at X_WR.
  /// Throws std::invalid_argument when q.size() != num_positions().
  std::vector<Pose> LinkPoses(const Eigen::VectorXd& q, const Pose& X_WR = Pose::Identity()) const;
  /// The pose of one link; KITTWIN_DEMAND that it exists.
  Pose LinkPose(const Eigen::VectorXd& q, const std::string& link,
                const Pose& X_WR = Pose::Identity()) const;

  /// The joint's motion at position `value` (rotation about / translation along the axis).
  static Pose JointMotion(const Joint& joint, double value);

 private:
  const RobotModel& model_;
  std::vector<int> position_joints_;  // joint index of each actuated position
  std::vector<int> joint_parent_link_;
  std::vector<int> joint_source_;     // actuated position feeding joint j, or -1
  std::vector<double> joint_multiplier_, joint_offset_;
};

}  // namespace kittwin::robot
