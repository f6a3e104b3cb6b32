// The planner's view of the cell, checked with Bullet's collision detection only (no dynamics):
// the arm's links posed by forward kinematics of its URDF, the gripper (+ camera) as one body on
// the flange at a fixed finger configuration, static cell boxes from the cell description, and
// perceived obstacles / a held object as extruded outlines inflated by a margin. Never the
// simulator's meshes. Metres, radians; world W = the frame of X_WR (the robot base pose).
// Bad shapes (empty outline, z_max <= z_min, negative size) throw InputError.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/pose.h"
#include "geometry/polygon.h"
#include "robot/forward_kinematics.h"
#include "robot/joint_trajectory.h"
#include "robot/robot_model.h"

namespace kittwin::planning {

/// A static box of the cell (table, robot mount, a wall): full size, centred at X_WB.
struct CellBox {
  std::string name;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Pose X_WB = Pose::Identity();
};

/// An outline in the xy plane of its frame O, extruded from z_min_m to z_max_m (in O) and
/// inflated by margin_m in every direction (a rounded offset). Non-convex outlines are split
/// into their exact convex pieces. For an obstacle X_WO is its pose in W; for a held object it
/// is X_FO, its pose in the flange frame.
struct ExtrudedObstacle {
  std::string name;
  geometry::Polygon outline;
  double z_min_m = 0.0;
  double z_max_m = 0.0;
  Pose X_WO = Pose::Identity();
  double margin_m = 0.01;
};

struct CollisionSceneOptions {
  Pose X_WR = Pose::Identity();  // the arm's root (base_link) in W
  double link_padding_m = 0.005;  // every arm and gripper shape grows by this much
  /// Gripper joint positions (URDF names); unnamed joints stay at 0 (clamped into limits).
  std::vector<std::pair<std::string, double>> gripper_joints;
  /// Optional: a further condition on a valid state (the real cell's workspace box on the
  /// flange); a joint vector for which it returns false is invalid like a collision.
  std::function<bool(const robot::JointVector&)> state_filter;
};

class CollisionScene {
 public:
  /// `arm` (6 actuated joints, tree order = UR10 joints) and `gripper` (may be null; its root is
  /// attached to arm link `flange_link`) must outlive the scene.
  CollisionScene(const robot::RobotModel& arm, const robot::RobotModel* gripper,
                 const CollisionSceneOptions& options = CollisionSceneOptions(),
                 const std::string& flange_link = "flange");
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  void AddBox(const CellBox& box);
  void AddObstacle(const ExtrudedObstacle& obstacle);
  /// Removes a box or obstacle by name; false if there was none.
  bool Remove(const std::string& name);
  /// Attaches a held object to the flange (its X_WO read as X_FO); replaces any previous one.
  /// It is never checked against the gripper. Named "held" unless it has a name.
  void SetHeldObject(const ExtrudedObstacle& object_in_flange);
  void ClearHeldObject();
  /// Re-poses the fingers (URDF joint names of the gripper).
  void SetGripperJoints(const std::vector<std::pair<std::string, double>>& joints);
  /// Allows (skips) or forbids contact between two named objects (links by link name, "gripper",
  /// the held object's name, boxes, obstacles). Adjacent arm links are allowed from the start.
  void SetAllowed(const std::string& a, const std::string& b, bool allowed);

  /// True when q is within the joint limits and nothing collides. Counts one check.
  bool IsValid(const robot::JointVector& q);
  /// The colliding pairs at q (names), for diagnostics; empty when collision-free.
  std::vector<std::pair<std::string, std::string>> Collisions(const robot::JointVector& q);
  /// Dense check of the straight joint-space segment: states every `step_rad` (max over joints)
  /// including both ends. On failure *first_invalid (if given) is the first invalid state.
  bool IsSegmentValid(const robot::JointVector& a, const robot::JointVector& b,
                      double step_rad = kDenseStepRad, robot::JointVector* first_invalid = nullptr);
  /// Dense check of a whole path; on failure *first_bad (if given) is the failing segment index.
  bool IsPathValid(const std::vector<robot::JointVector>& path, double step_rad = kDenseStepRad,
                   int* first_bad = nullptr);
  bool WithinLimits(const robot::JointVector& q) const;

  int64_t num_checks() const { return num_checks_; }
  const Pose& X_WR() const { return options_.X_WR; }
  robot::JointVector lower() const { return lower_; }
  robot::JointVector upper() const { return upper_; }
  std::vector<std::string> ObjectNames() const;

  /// One degree: the dense path check's step.
  static constexpr double kDenseStepRad = 3.141592653589793 / 180.0;

 public:
  struct Impl;  // the Bullet objects (an implementation detail)

 private:
  void PoseArm(const robot::JointVector& q);
  bool Detect(std::vector<std::pair<std::string, std::string>>* pairs);
  std::unique_ptr<Impl> impl_;
  CollisionSceneOptions options_;
  robot::JointVector lower_, upper_;
  int64_t num_checks_ = 0;
};

}  // namespace kittwin::planning
