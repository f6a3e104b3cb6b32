// The inside of physics::World, shared by the files that build it (world_build.cc,
// robot_build.cc), step and query it (world.cc) and read its contacts (world_contacts.cc): the
// Bullet objects in construction order and what the scene and the robot models gave once.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/error.h"
#include "geometry/prism.h"
#include "physics/bullet_convert.h"
#include "physics/joint_drive.h"
#include "physics/world.h"

namespace kittwin::physics {

// User indices of the static bodies (parts carry their index, robot links theirs).
constexpr int kTagTable = -2;
constexpr int kTagBox = -3;

// One link of the combined arm + gripper multibody.
struct RobotLink {
  std::string name;
  const robot::Link* link = nullptr;
  const robot::Joint* joint = nullptr;  // joint to the parent (null for the base)
  int parent = -1;                      // index into links, -1 for none (the base itself)
  Pose X_PJ = Pose::Identity();         // joint frame in the parent link frame
  Pose X_LB = Pose::Identity();         // Bullet body (centre of mass, principal) frame in L
  double mass = 0.0;
  Eigen::Vector3d inertia_diag = Eigen::Vector3d::Zero();
  bool gripper = false;
  int mb_link = -1;  // Bullet link index (-1 = base)
  int dof = -1;      // index into World joints, -1 when fixed
  btMultiBodyLinkCollider* collider = nullptr;
  geometry::TriangleMesh visual;  // in L
};

struct World::Impl {
  WorldOptions options;
  // Bullet objects, declared in construction order (destroyed in reverse).
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // table, box, then parts
  btRigidBody* table = nullptr;
  btRigidBody* box = nullptr;
  std::vector<btRigidBody*> parts;  // null when left out
  std::vector<Pose> X_PB;           // part body (COM, principal) frame in P
  std::vector<std::string> part_names;
  std::vector<double> part_reach_m;  // farthest vertex of each part from its centre of mass
  // Scene copies needed later.
  std::vector<geometry::TriangleMesh> part_meshes;
  geometry::TriangleMesh box_mesh, table_mesh;
  Pose X_WB = Pose::Identity(), X_WTable = Pose::Identity();
  std::vector<scene::Pocket> pockets;
  // Robot.
  btMultiBody* mb = nullptr;
  std::unique_ptr<btMultiBody> mb_owner;
  std::vector<RobotLink> links;
  std::map<std::string, int> link_index;
  std::vector<int> dof_link;  // World joint j -> index into links
  std::vector<int> arm_dofs, gripper_dofs;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<JointDrive>> motors;  // per World joint
  std::vector<std::unique_ptr<JointLimit>> limits;
  std::vector<JointLimit*> dof_limit;  // per World joint, may be null
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  int64_t steps = 0;
  // Free motion (world.cc): this step's robot touches nothing, so the drives move it.
  bool robot_free = false;
  int64_t free_steps = 0;
  std::vector<double> q_before, qd_before;  // per World joint, at the start of the step

  ~Impl() {
    if (!world) return;
    for (auto& c : limits) world->removeMultiBodyConstraint(c.get());
    for (auto& c : motors) world->removeMultiBodyConstraint(c.get());
    if (mb) world->removeMultiBody(mb);
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    for (auto& b : bodies) world->removeRigidBody(b.get());
  }

  // Per part: the running maxima behind World::PartWatchOf (world_contacts.cc).
  struct Watch {
    double speed = 0.0, speed_t = 0.0, depth = 0.0, depth_t = 0.0;
    const btCollisionObject* into = nullptr;
  };
  std::vector<Watch> watches;

  // ---- Building (world_build.cc, robot_build.cc) ----------------------------------------------
  void SetUpDynamics();
  void AddTable(const scene::Scene& scene);
  void AddBox(const scene::Scene& scene, const scene::Layout& layout);
  void AddParts(const scene::Scene& scene, const scene::Layout& layout);
  void ConfigureBody(btCollisionObject* o, double friction);
  btCompoundShape* PrismCompound(const std::vector<geometry::ConvexPrism>& pieces,
                                 const Pose& X_SP);  // pieces in P, shape frame S
  btRigidBody* AddStatic(btCollisionShape* shape, const Pose& X_WS, double friction, int tag);
  void BuildRobot(const robot::RobotModel& arm, const robot::RobotModel* gripper, const Pose& X_WR);
  void GatherLinks(const robot::RobotModel& arm, const robot::RobotModel* gripper);
  void SetInertialFrames();
  void SetUpMultiBody(const Pose& X_WR);
  void AddColliders();
  void AddDrives();

  // ---- Free motion (world.cc) -------------------------------------------------------------------
  bool RobotTouchesAnything() const;
  void DecideFreeMotion();  // after the narrow phase: drives solved or not
  void MoveRobotFreely();   // after the step: each joint by its drive's law

  // ---- The parts' watch (world_contacts.cc) ------------------------------------------------------
  int PartIndexOf(const btCollisionObject* o) const {
    const int i = o->getUserIndex();
    return i >= 0 && i < static_cast<int>(parts.size()) && parts[i] == o ? i : -1;
  }
  void WatchContacts();  // after the narrow phase: each part's deepest point
  void WatchSpeeds();    // after the step: each awake part's fastest point
  std::string BodyName(const btCollisionObject* o) const;

  // ---- State ------------------------------------------------------------------------------
  void UpdateKinematics() {
    if (!mb) return;
    mb->forwardKinematics(scratch_q, scratch_m);
    mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  }
  Pose BodyPose(const RobotLink& l) const {
    return l.mb_link < 0 ? ToPose(mb->getBaseWorldTransform())
                         : ToPose(mb->getLink(l.mb_link).m_cachedWorldTransform);
  }
  const btRigidBody* Part(int i) const {
    if (i < 0 || i >= static_cast<int>(parts.size()) || !parts[i])
      throw InputError("physics: no part with index " + std::to_string(i) + " in the world");
    return parts[i];
  }
  // Which robot link a collision object is, or -1.
  int RobotLinkOf(const btCollisionObject* o) const {
    const auto* c = btMultiBodyLinkCollider::upcast(o);
    if (!c || c->m_multiBody != mb) return -1;
    return c->getUserIndex();
  }
};

}  // namespace kittwin::physics
