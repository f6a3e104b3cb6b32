#include "robot/gripper_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/error.h"
#include "robot/forward_kinematics.h"

namespace kittwin::robot {
namespace {

// Extent along x of the box `size` (posed by X_TG in T) cut by the slab z0 <= z <= z1: the cut
// polytope's extreme points are box corners inside the slab or edge crossings of its planes.
// Returns false when the box misses the slab.
bool SlabXRange(const Pose& X_TG, const Eigen::Vector3d& size, double z0, double z1, double* lo,
                double* hi) {
  Eigen::Vector3d c[8];
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d s(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
    c[k] = X_TG * Eigen::Vector3d(s.cwiseProduct(size));
  }
  bool any = false;
  auto take = [&](const Eigen::Vector3d& p) {
    if (p.z() < z0 - 1e-12 || p.z() > z1 + 1e-12) return;
    *lo = any ? std::min(*lo, p.x()) : p.x();
    *hi = any ? std::max(*hi, p.x()) : p.x();
    any = true;
  };
  for (int a = 0; a < 8; ++a) {
    take(c[a]);
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int b = a | bit;
      if (b == a) continue;
      const Eigen::Vector3d d = c[b] - c[a];
      if (std::abs(d.z()) < 1e-15) continue;
      for (double z : {z0, z1}) {
        const double t = (z - c[a].z()) / d.z();
        if (t > 0 && t < 1) take(c[a] + t * d);
      }
    }
  }
  return any;
}

// A finger link's collision shape as a box (cylinders and spheres by their bounding boxes;
// meshes, which the planner's model leaves out too, skipped), posed in the tool frame T.
struct FingerShape {
  const std::string* link;
  Pose X_TG;
  Eigen::Vector3d size;
};

// Every "finger_*" link's shapes at finger position p (counts, no contact) in `mode`.
std::vector<FingerShape> FingerShapesAt(const RobotModel& gripper, double p, GripperMode mode,
                                        const std::string& tool_link) {
  const KinematicTree tree(gripper);
  const int tool = tree.LinkIndex(tool_link);
  if (tool < 0) throw InputError("gripper model '" + gripper.name + "' has no link '" + tool_link + "'");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.num_positions());
  for (const auto& [name, v] : GripperJointsAt(p, mode).Named())
    if (const int k = tree.PositionIndex(name); k >= 0) q[k] = v;
  const std::vector<Pose> X = tree.LinkPoses(q);
  const Pose X_TR = X[tool].inverse();
  std::vector<FingerShape> out;
  for (size_t l = 0; l < gripper.links.size(); ++l) {
    if (gripper.links[l].name.rfind("finger_", 0) != 0) continue;
    for (const Geometry& g : gripper.links[l].collisions) {
      Eigen::Vector3d size = g.box_size;
      if (g.type == Geometry::Type::kCylinder) size = {2 * g.radius, 2 * g.radius, g.length};
      if (g.type == Geometry::Type::kSphere) size = Eigen::Vector3d::Constant(2 * g.radius);
      if (g.type == Geometry::Type::kMesh) continue;
      out.push_back({&gripper.links[l].name, X_TR * X[l] * g.X_LG, size});
    }
  }
  return out;
}

}  // namespace

FingerEnvelope FingerEnvelopeOf(const RobotModel& gripper, double p_from, double p_to,
                                GripperMode mode, const std::string& tool_link) {
  const double lo = std::min(p_from, p_to), hi = std::max(p_from, p_to);
  const int steps = std::max(1, static_cast<int>(std::ceil(hi - lo)));
  FingerEnvelope env;
  for (int s = 0; s <= steps; ++s) {
    const double p = lo + (hi - lo) * s / steps;
    for (const FingerShape& shape : FingerShapesAt(gripper, p, mode, tool_link)) {
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
        const Eigen::Vector3d p_T = shape.X_TG * Eigen::Vector3d(corner.cwiseProduct(shape.size));
        env.reach_m = std::max(env.reach_m, p_T.z());
        env.radius_m = std::max(env.radius_m, p_T.head<2>().norm());
      }
    }
  }
  return env;
}

double FingerOpeningOf(const RobotModel& gripper, double p, GripperMode mode, double z_from,
                       double z_to, const std::string& tool_link) {
  double a_inner = std::numeric_limits<double>::infinity();
  double bc_inner = -std::numeric_limits<double>::infinity();
  for (const FingerShape& s : FingerShapesAt(gripper, p, mode, tool_link)) {
    const std::string& name = *s.link;
    if (name.size() < 7 || name.substr(name.size() - 7) == "_link_0") continue;
    double lo = 0, hi = 0;
    if (!SlabXRange(s.X_TG, s.size, z_from, z_to, &lo, &hi)) continue;
    if (name.rfind("finger_a", 0) == 0) a_inner = std::min(a_inner, lo);
    else bc_inner = std::max(bc_inner, hi);
  }
  if (!std::isfinite(a_inner) || !std::isfinite(bc_inner))
    throw InputError("gripper model '" + gripper.name + "': no finger reaches the tool frame's z " +
                     std::to_string(z_from) + " .. " + std::to_string(z_to) + " m");
  return a_inner - bc_inner;
}

FingerPads FingerPadsOf(const RobotModel& gripper, double p, GripperMode mode,
                        const std::string& tool_link) {
  FingerPads pads;
  BoxT* boxes[3] = {&pads.a, &pads.b, &pads.c};
  bool any[3] = {false, false, false};
  for (const FingerShape& s : FingerShapesAt(gripper, p, mode, tool_link)) {
    for (int f = 0; f < 3; ++f) {
      if (*s.link != std::string("finger_") + char('a' + f) + "_link_3") continue;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
        const Eigen::Vector3d p_T = s.X_TG * Eigen::Vector3d(corner.cwiseProduct(s.size));
        boxes[f]->lo = any[f] ? boxes[f]->lo.cwiseMin(p_T) : p_T;
        boxes[f]->hi = any[f] ? boxes[f]->hi.cwiseMax(p_T) : p_T;
        any[f] = true;
      }
    }
  }
  for (int f = 0; f < 3; ++f) {
    if (!any[f])
      throw InputError("gripper model '" + gripper.name + "' has no pad shape on link 'finger_" +
                       char('a' + f) + "_link_3'");
  }
  return pads;
}

}  // namespace kittwin::robot
