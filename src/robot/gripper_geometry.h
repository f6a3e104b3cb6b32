// Where the 3-finger gripper's phalanges are over a closing motion, from its URDF's collision
// geometry and the data sheet's no-contact closing table (gripper_kinematics.h): how far they
// reach beyond the tool point along the tool axis and how far out from it they spread. The task
// uses it to put the fingertips (not the tool point) at a clearance over a part's top or the
// table; it is the robot's own geometry, not anything measured in a world.
#pragma once

#include <Eigen/Core>
#include <string>

#include "robot/gripper_kinematics.h"
#include "robot/robot_model.h"

namespace kittwin::robot {

struct FingerEnvelope {
  double reach_m = 0.0;   // deepest point of any phalanx beyond the tool point (tool axis z)
  double radius_m = 0.0;  // farthest point of any phalanx from the tool axis
};

/// The envelope of every collision shape of the links named "finger_*" over the closing motion
/// p_from..p_to (position counts 0..255, sampled every count and at both ends) in `mode`. Box
/// corners are exact; cylinders and spheres count by their bounding boxes. InputError when the
/// model has no link `tool_link`.
FingerEnvelope FingerEnvelopeOf(const RobotModel& gripper, double p_from, double p_to,
                                GripperMode mode = GripperMode::kBasic,
                                const std::string& tool_link = "tool_point");

/// The free gap (m) along the tool x axis between finger A's phalanges (x > 0) and those of
/// fingers B and C (x < 0) at finger position `p` in `mode`, over the slab of the tool frame
/// z_from <= z <= z_to (the collision boxes cut by the slab, exact; links "finger_*" but their
/// palm-fixed base links "*_link_0"): the widest part that passes between the fingers there.
/// InputError when the model has no link `tool_link` or no finger reaches into the slab.
double FingerOpeningOf(const RobotModel& gripper, double p, GripperMode mode, double z_from,
                       double z_to, const std::string& tool_link = "tool_point");

/// An axis-aligned box in the tool point's frame T (x: finger A's side, the closing axis; y:
/// fingers B and C apart; z: the tool axis, out of the palm), metres.
struct BoxT {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
};

/// The pads: the collision shapes of each finger's distal link ("finger_<f>_link_3", f = a, b,
/// c) at position p (counts, no contact) in `mode`, as boxes in T. InputError when the model has
/// no link `tool_link` or a finger has no distal link with a box, cylinder or sphere.
struct FingerPads {
  BoxT a, b, c;
};
FingerPads FingerPadsOf(const RobotModel& gripper, double p, GripperMode mode = GripperMode::kBasic,
                        const std::string& tool_link = "tool_point");

}  // namespace kittwin::robot
