#include "robot/gripper_geometry.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "robot/forward_kinematics.h"

namespace kittwin::robot {

FingerEnvelope FingerEnvelopeOf(const RobotModel& gripper, double p_from, double p_to,
                                GripperMode mode, const std::string& tool_link) {
  const KinematicTree tree(gripper);
  const int tool = tree.LinkIndex(tool_link);
  if (tool < 0) throw InputError("gripper model '" + gripper.name + "' has no link '" + tool_link + "'");
  const double lo = std::min(p_from, p_to), hi = std::max(p_from, p_to);
  const int steps = std::max(1, static_cast<int>(std::ceil(hi - lo)));
  FingerEnvelope env;
  for (int s = 0; s <= steps; ++s) {
    const double p = lo + (hi - lo) * s / steps;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.num_positions());
    for (const auto& [name, v] : GripperJointsAt(p, mode).Named())
      if (const int k = tree.PositionIndex(name); k >= 0) q[k] = v;
    const std::vector<Pose> X = tree.LinkPoses(q);
    const Pose X_TR = X[tool].inverse();
    for (size_t l = 0; l < gripper.links.size(); ++l) {
      if (gripper.links[l].name.rfind("finger_", 0) != 0) continue;
      for (const Geometry& g : gripper.links[l].collisions) {
        Eigen::Vector3d size = Eigen::Vector3d::Zero();
        switch (g.type) {
          case Geometry::Type::kBox: size = g.box_size; break;
          case Geometry::Type::kCylinder: size = {2 * g.radius, 2 * g.radius, g.length}; break;
          case Geometry::Type::kSphere: size = Eigen::Vector3d::Constant(2 * g.radius); break;
          case Geometry::Type::kMesh: continue;  // not in the planner's model either
        }
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
          const Eigen::Vector3d p_T = X_TR * X[l] * g.X_LG * Eigen::Vector3d(corner.cwiseProduct(size));
          env.reach_m = std::max(env.reach_m, p_T.z());
          env.radius_m = std::max(env.radius_m, p_T.head<2>().norm());
        }
      }
    }
  }
  return env;
}

}  // namespace kittwin::robot
