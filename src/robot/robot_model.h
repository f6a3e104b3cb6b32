// A robot as its URDF describes it: links with inertia and geometry, joints with origin, axis
// and limits. Read-only once loaded (the model); state lives elsewhere. Units SI, frames as in
// URDF: X_PJ is the joint frame in its parent link's frame.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/pose.h"

namespace kittwin::robot {

struct Inertial {
  double mass_kg = 0.0;
  Pose X_LI = Pose::Identity();  // inertia frame in the link frame (origin = centre of mass)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the centre of mass
};

struct Geometry {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full extents
  double radius = 0.0;
  double length = 0.0;           // cylinder along its z
  std::filesystem::path mesh;    // absolute path
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Pose X_LG = Pose::Identity();  // geometry in the link frame
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
};

struct Mimic {
  std::string joint;  // the joint this one follows
  double multiplier = 1.0;
  double offset = 0.0;
};

struct Joint {
  enum class Type { kFixed, kRevolute, kContinuous, kPrismatic };
  std::string name;
  Type type = Type::kFixed;
  std::string parent;
  std::string child;
  Pose X_PJ = Pose::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0, upper = 0.0;  // rad or m
  double velocity = 0.0;            // rad/s or m/s
  double effort = 0.0;              // N m or N
  std::optional<Mimic> mimic;
};

struct RobotModel {
  std::string name;
  std::string root_link;
  std::vector<Link> links;    // parents before children
  std::vector<Joint> joints;  // joints[i] has child links[i + 1] (tree order)

  const Link* FindLink(const std::string& name) const;
  const Joint* FindJoint(const std::string& name) const;
};

}  // namespace kittwin::robot
