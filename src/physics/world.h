// The Bullet world of the cell (double precision): table, kitting box (static compound of convex
// prisms), parts (dynamic compounds of their convex prisms) and the UR10 + 3-finger gripper as one
// btMultiBody, built from a scene + layout (+ robot models). Metres, seconds, frame W (z up).
// Truth queries are for the simulator and the benchmark's scoring (bench/scoring.h) only. Throws
// InputError on bad physics parameters or part indices; same inputs, same trajectory bit for bit.
// Built in world_build.cc and robot_build.cc, stepped and queried in world.cc, world_contacts.cc.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "common/params.h"
#include "common/pose.h"
#include "geometry/mesh.h"
#include "robot/robot_model.h"
#include "scene/layout.h"
#include "scene/scene.h"

namespace kittwin::physics {

/// A mesh (owned by the World, valid while it lives) placed in W, for the renderer.
struct VisualBody {
  const geometry::TriangleMesh* mesh = nullptr;
  Pose X_WM = Pose::Identity();
  Eigen::Vector3f rgb = Eigen::Vector3f::Ones();
  bool robot = false;  // a link of the arm or the gripper
};

/// The worst one part went through in the steps since World::ResetPartWatches (or since the
/// world was built): for the benchmark's physics-fault check (bench/scoring.h). Truth.
struct PartWatch {
  /// Fastest point of the part after a step (m/s): |v| of its centre of mass plus |w| times the
  /// distance from it to the part's farthest vertex (a bound on every point's speed).
  double max_speed_m_s = 0.0;
  double max_speed_t_s = 0.0;  // world time of that step's end
  /// Deepest of its contact points after a narrow phase (m, >= 0), with anything.
  double max_penetration_m = 0.0;
  double max_penetration_t_s = 0.0;  // world time of that narrow phase
  std::string deepest_into;          // "table", "box", a part's or a robot link's name; "" none
};

/// Settings of the world; the scene's `physics:` section sets them (keys as the field names).
struct WorldOptions {
  double step_s = 1.0 / 240.0;   // physics.step_s
  int solver_iterations = 50;    // physics.solver_iterations
  double margin_m = 0.0005;      // physics.margin_m: collision margin, hulls shrunk by it
  double contact_erp = 0.2;      // physics.contact_erp
  double friction_erp = 0.2;     // physics.friction_erp
  double cfm = 0.0;              // physics.cfm
  double finger_friction = 2.0;  // physics.finger_friction (Bullet multiplies: 2.0 x PLA 0.5 = 1.0)
  /// physics.finger_spinning_friction_m. Bullet adds pad x part mu (0.005) to the part's 1.0 x
  /// finger_friction, so the pads' torsional friction is in effect unlimited (world.cc).
  double finger_spinning_friction_m = 0.01;
  double table_friction = 0.6;   // physics.table_friction
  double box_friction = 0.6;     // physics.box_friction
  double robot_friction = 0.5;   // physics.robot_friction (arm links)
  /// physics.friction_anchors: contact points with the robot keep their friction anchors (Bullet
  /// CF_HAS_FRICTION_ANCHOR: a point inside its friction cone persists).
  bool friction_anchors = true;
  /// physics.part_friction_anchors: also on the parts, table and box, so on every contact. On,
  /// their drift corrections keep resting parts awake (world_build.cc).
  bool part_friction_anchors = false;
  bool allow_sleep = true;       // physics.allow_sleep: resting parts deactivate
  /// physics.contact_islands: simulation islands joined by contact points only (Bullet joins
  /// every AABB overlap, which kept resting parts near the arm awake); false = Bullet's islands.
  bool contact_islands = true;
  /// physics.contact_normals_follow_bodies: the persisting contact points' normals turned with
  /// the body they lie on each step (Bullet keeps them fixed in W, and friction anchors keep
  /// the points: a part turned in the hand kept the grasp's pad normals; contact_normals.h).
  bool contact_normals_follow_bodies = true;
  /// physics.box_hull_fillers: under each shallower pocket one convex filler prism instead of
  /// the scene's partition of it (parts sank 1.5 mm into those slivers).
  bool box_hull_fillers = true;
  bool joint_limits = true;  // physics.joint_limits: limit constraints on finite-range joints
  double residual_threshold = 0.0;  // physics.residual_threshold: solver stops below it
  /// physics.free_motion: in a step where no robot link touches anything, the joints move by
  /// their drives' law in closed form instead of through the solver (world.cc).
  bool free_motion = true;
  /// Parts to create (indices into scene.parts); empty = all. For tests of one part alone.
  std::vector<int> only_parts;

  /// Reads the keys above from `params` (InputError on a bad value) and rejects unknown keys.
  static WorldOptions FromParams(const ParamSet& params);
};

class World {
 public:
  /// Builds the world with options from scene.physics. `arm` and `gripper` may be null (no
  /// robot); the gripper needs the arm and is mounted on its flange link ("flange", "tool0" or
  /// the last link). The scene and models are copied where needed: they need not outlive this.
  World(const scene::Scene& scene, const scene::Layout& layout,
        const robot::RobotModel* arm = nullptr, const robot::RobotModel* gripper = nullptr);
  World(const scene::Scene& scene, const scene::Layout& layout, const robot::RobotModel* arm,
        const robot::RobotModel* gripper, const WorldOptions& options);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances by one fixed step of options().step_s.
  void Step();
  /// Advances by whole steps until at least `duration_s` more has passed.
  void StepFor(double duration_s);
  double time_s() const;
  int64_t step_count() const;
  /// Steps in which the robot touched nothing and its drives' law moved it (options.free_motion).
  int64_t free_motion_steps() const;
  const WorldOptions& options() const;

  // ---- Truth: simulator and scoring only ----------------------------------------------------
  int num_parts() const;                             // scene.parts.size()
  bool has_part(int part) const;                     // false when left out by options.only_parts
  Pose TruePartPose(int part) const;                 // X_WP; InputError for an absent part
  Eigen::Vector3d TruePartVelocity(int part) const;  // of the origin of P, m/s
  Eigen::Vector3d TruePartAngularVelocity(int part) const;  // rad/s
  /// Tests of geometry only: the part may translate but no longer turn (Bullet's angular factor
  /// 0), so a drop shows whether its outline passes an opening without tipping through it.
  void LockPartRotation(int part);
  Pose TrueBoxPose() const;               // X_WB
  Pose TruePocketPose(int pocket) const;  // X_WH
  /// Deepest penetration (m, >= 0) over current contacts that involve `part` (-1: any contact).
  double MaxPenetration(int part = -1) const;

  /// The running maxima of `part` (InputError for an absent part). Each step updates them at a
  /// cost of one walk over the manifolds and one velocity per awake part.
  PartWatch PartWatchOf(int part) const;
  /// Starts every part's running maxima again from zero.
  void ResetPartWatches();

  /// Meshes of table, box, parts and robot links at their current poses.
  std::vector<VisualBody> VisualBodies() const;

  // ---- The robot: src/sim only -----------------------------------------------------------------
  bool has_robot() const;
  /// Movable joints (revolute/continuous/prismatic) of the arm, then of the gripper, in model
  /// order. Index j below is into this list.
  int num_joints() const;
  const robot::Joint& joint(int j) const;
  int FindJoint(const std::string& name) const;  // -1 when absent
  /// The arm's movable joints in order (the 6 of the UR10).
  const std::vector<int>& arm_joints() const;
  const std::vector<int>& gripper_joints() const;
  double JointPosition(int j) const;  // rad
  double JointVelocity(int j) const;  // rad/s
  /// Drives joint j with the solver's implicit servo: it seeks the velocity
  /// kd * (qd_target - qd) + kp * (q_target - q) / step, with |torque| <= max_effort_nm.
  void SetJointMotor(int j, double q_target, double qd_target, double kp, double kd,
                     double max_effort_nm);
  /// Moves joint j's position limits (a non-backdrivable drive ratchets its lower limit up).
  /// Only joints the model gives a finite range; the model's range when lower > upper.
  void SetJointLimits(int j, double lower, double upper);
  /// Sets a joint's position with zero velocity (initial state, tests). Never use it on a
  /// joint that holds a part: grasps hold by contact only.
  void ResetJointPosition(int j, double q);

  /// Links of the robot (arm links, then gripper links); -1 when absent.
  int FindLink(const std::string& name) const;
  const std::string& link_name(int link) const;
  int num_links() const;
  Pose LinkPose(int link) const;  // link frame in W
  /// True if link `link` touches part `part` (any part when -1) or, with part = -2, anything
  /// that is not the robot. "Touches" = a contact point within `distance_m`.
  bool LinkTouches(int link, int part = -1, double distance_m = 0.0005) const;
  /// Sum of normal contact forces (N) on `link` from bodies that are not the robot, last step.
  double LinkContactForce(int link) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kittwin::physics
