// Loads a URDF file (urdfdom) into a RobotModel: links in depth-first tree order from the root
// (children by joint name), joints[i] the parent joint of links[i + 1], mesh paths made absolute
// (relative to the URDF's folder; file:// accepted). Throws InputError naming the file on any
// problem: missing or unreadable file, XML urdfdom rejects, a planar/floating joint, a
// revolute/prismatic joint without limits, a mesh file that does not exist.
#pragma once

#include <filesystem>
#include <string>

#include "robot/robot_model.h"

namespace kittwin::robot {

/// Parses `path` into a RobotModel. Continuous joints get lower = -inf, upper = +inf.
RobotModel LoadUrdf(const std::filesystem::path& path);

/// The same from URDF text; `name_for_messages` names the source in errors and `base_dir`
/// resolves relative mesh paths.
RobotModel ParseUrdf(const std::string& xml, const std::string& name_for_messages,
                     const std::filesystem::path& base_dir);

}  // namespace kittwin::robot
