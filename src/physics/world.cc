#include "physics/world.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.h"
#include "geometry/mesh_builders.h"
#include "mesh_io/mesh_io.h"
#include "geometry/polygon_ops.h"
#include "physics/contact_normals.h"
#include "physics/prism_shapes.h"

namespace kittwin::physics {

namespace {

static_assert(sizeof(btScalar) == sizeof(double), "kittwin needs Bullet in double precision");

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btMatrix3x3 ToBt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}
btTransform ToBt(const Pose& X) {
  return btTransform(ToBt(Eigen::Matrix3d(X.linear())), ToBt(Eigen::Vector3d(X.translation())));
}

Pose ToPose(const btTransform& t) {
  Pose X = Pose::Identity();
  const btMatrix3x3& b = t.getBasis();
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = b[r][c];
  X.linear() = R;
  X.translation() = ToEigen(t.getOrigin());
  return X;
}

btQuaternion ToBtQuat(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// A rotation whose columns are the principal axes of the symmetric `inertia` (right handed);
// `diag` gets the principal moments.
Eigen::Matrix3d PrincipalFrame(const Eigen::Matrix3d& inertia, Eigen::Vector3d* diag) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (inertia + inertia.transpose()));
  Eigen::Matrix3d V = es.eigenvectors();
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  *diag = es.eigenvalues().cwiseMax(1e-12);
  return V;
}

// The kitting box's collision prisms: the scene's partition of the plate (slab and the plate
// around the pockets), but under each shallower pocket ONE convex filler (the outline's hull,
// unless it would reach into a deeper pocket) instead of the partition's many small fillers, on
// whose slivers parts sank 1.5 mm.
std::vector<geometry::ConvexPrism> BoxPrisms(const scene::BoxSpec& box) {
  std::vector<geometry::ConvexPrism> out;
  const double top = box.size_m.z();
  double max_depth = 0.0;
  for (const auto& p : box.pockets) max_depth = std::max(max_depth, p.depth_m);
  const double floor_z = top - max_depth;
  for (const auto& piece : box.pieces)  // keep the slab and everything that reaches the top
    if (piece.z_min < 1e-9 || piece.z_max > top - 1e-9) out.push_back(piece);
  std::vector<geometry::Polygon> outlines;
  for (const auto& p : box.pockets) {
    Eigen::Isometry2d X = Eigen::Isometry2d::Identity();
    X.linear() = p.X_BH.linear().topLeftCorner<2, 2>();
    X.translation() = p.X_BH.translation().head<2>();
    outlines.push_back(geometry::Transformed(p.outline, X));
  }
  for (size_t k = 0; k < box.pockets.size(); ++k) {
    const double zf = top - box.pockets[k].depth_m;
    if (zf > floor_z + 1e-9) {
      // One convex filler (the outline's hull) unless it would reach into a deeper pocket; the
      // floor then is one face, not the top of many slivers (parts sank 1.5 mm into those).
      geometry::Polygon hull;
      hull.outer = geometry::ConvexHull(outlines[k].outer);
      bool clear = true;
      for (size_t j = 0; j < outlines.size() && clear; ++j) {
        if (j == k || box.pockets[j].depth_m <= box.pockets[k].depth_m) continue;
        for (const auto& x : geometry::Intersection({hull}, {outlines[j]}))
          if (geometry::Area(x) > 1e-10) clear = false;
      }
      if (clear)
        out.push_back({hull.outer, floor_z, zf});
      else
        for (const auto& piece : geometry::ConvexPieces(outlines[k]))
          out.push_back({piece, floor_z, zf});
    }
  }
  return out;
}

// Islands joined by contact only. Bullet's island manager unites every pair whose AABBs overlap,
// so a resting part under the moving arm's (large, rotated) link AABBs, or near a part that is
// woken, joins the robot's island: it can never sleep, and its table contacts are solved with
// the robot's 50 iterations every step. Here bodies are united only through a manifold that has
// contact points (speculative ones included), so a part sleeps until something actually reaches
// it; a new contact with an active body unites the islands in the same step, before the solver
// runs, and wakes it. Bodies in separate islands share no solver row, so solving them apart
// changes nothing for the awake ones.
class ContactIslandManager : public btSimulationIslandManager {
 public:
  void updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) override {
    int index = 0;
    btCollisionObjectArray& objects = world->getCollisionObjectArray();
    for (int i = 0; i < objects.size(); ++i) {
      btCollisionObject* o = objects[i];
      if (!o->isStaticOrKinematicObject()) o->setIslandTag(index++);
      o->setCompanionId(-1);
      o->setHitFraction(1.0);
    }
    initUnionFind(index);
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* pm = dispatcher->getManifoldByIndexInternal(m);
      if (pm->getNumContacts() == 0) continue;
      const btCollisionObject* a = pm->getBody0();
      const btCollisionObject* b = pm->getBody1();
      if (a && b && a->mergesSimulationIslands() && b->mergesSimulationIslands())
        getUnionFind().unite(a->getIslandTag(), b->getIslandTag());
    }
  }
};

class CellDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  /// Before each narrow phase the persisting contact normals turn with their body
  /// (contact_normals.h; WorldOptions::contact_normals_follow_bodies).
  bool normals_follow_bodies = true;
  void performDiscreteCollisionDetection() override {
    if (normals_follow_bodies) turner_.Turn(*this);
    btMultiBodyDynamicsWorld::performDiscreteCollisionDetection();
    if (normals_follow_bodies) turner_.Remember(*this);
  }

  CellDynamicsWorld(btDispatcher* d, btBroadphaseInterface* b, btMultiBodyConstraintSolver* s,
                    btCollisionConfiguration* c, bool contact_islands)
      : btMultiBodyDynamicsWorld(d, b, s, c) {
    if (!contact_islands) return;
    if (m_ownsIslandManager) {  // as btDiscreteDynamicsWorld allocated and will free it
      m_islandManager->~btSimulationIslandManager();
      btAlignedFree(m_islandManager);
    }
    void* mem = btAlignedAlloc(sizeof(ContactIslandManager), 16);
    m_islandManager = new (mem) ContactIslandManager();
    m_ownsIslandManager = true;
  }

 private:
  ContactNormalTurner turner_;
};

constexpr int kTagTable = -2;
constexpr int kTagBox = -3;

}  // namespace

WorldOptions WorldOptions::FromParams(const ParamSet& p) {
  WorldOptions o;
  o.step_s = p.Double("step_s", o.step_s, 1e-4, 0.02);
  o.solver_iterations = p.Int("solver_iterations", o.solver_iterations, 1, 1000);
  o.margin_m = p.Double("margin_m", o.margin_m, 1e-5, 0.01);
  o.contact_erp = p.Double("contact_erp", o.contact_erp, 0.0, 1.0);
  o.friction_erp = p.Double("friction_erp", o.friction_erp, 0.0, 1.0);
  o.cfm = p.Double("cfm", o.cfm, 0.0, 1.0);
  o.finger_friction = p.Double("finger_friction", o.finger_friction, 0.0, 5.0);
  o.finger_spinning_friction_m =
      p.Double("finger_spinning_friction_m", o.finger_spinning_friction_m, 0.0, 0.05);
  o.table_friction = p.Double("table_friction", o.table_friction, 0.0, 5.0);
  o.box_friction = p.Double("box_friction", o.box_friction, 0.0, 5.0);
  o.robot_friction = p.Double("robot_friction", o.robot_friction, 0.0, 5.0);
  o.friction_anchors = p.Bool("friction_anchors", o.friction_anchors);
  o.allow_sleep = p.Bool("allow_sleep", o.allow_sleep);
  o.contact_islands = p.Bool("contact_islands", o.contact_islands);
  o.contact_normals_follow_bodies =
      p.Bool("contact_normals_follow_bodies", o.contact_normals_follow_bodies);
  o.joint_limits = p.Bool("joint_limits", o.joint_limits);
  o.box_hull_fillers = p.Bool("box_hull_fillers", o.box_hull_fillers);
  o.residual_threshold = p.Double("residual_threshold", o.residual_threshold, 0.0, 1.0);
  p.RejectUnknown();
  return o;
}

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
  double table_top = 0.0;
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
  // Scene copies needed later.
  std::vector<geometry::Polygon> footprints;
  std::vector<geometry::TriangleMesh> part_meshes;
  geometry::TriangleMesh box_mesh, table_mesh;
  Pose X_WB = Pose::Identity(), X_WTable = Pose::Identity();
  std::vector<scene::Pocket> pockets;
  double box_top_z = 0.0;  // in B
  // Robot.
  btMultiBody* mb = nullptr;
  std::unique_ptr<btMultiBody> mb_owner;
  std::vector<RobotLink> links;
  std::map<std::string, int> link_index;
  std::vector<int> dof_link;  // World joint j -> index into links
  std::vector<int> arm_dofs, gripper_dofs;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;  // per World joint
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<btMultiBodyJointLimitConstraint*> dof_limit;  // per World joint, may be null
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  int64_t steps = 0;

  ~Impl() {
    if (!world) return;
    for (auto& c : limits) world->removeMultiBodyConstraint(c.get());
    for (auto& c : motors) world->removeMultiBodyConstraint(c.get());
    if (mb) world->removeMultiBody(mb);
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    for (auto& b : bodies) world->removeRigidBody(b.get());
  }

  void ConfigureBody(btCollisionObject* o, double friction) {
    o->setFriction(friction);
    o->setRestitution(0.0);
    o->setRollingFriction(0.0);
    o->setSpinningFriction(0.0);
    if (options.friction_anchors)
      o->setCollisionFlags(o->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  }

  btCompoundShape* PrismCompound(const std::vector<geometry::ConvexPrism>& pieces,
                                 const Pose& X_SP) {  // pieces in P, shape frame S
    auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true,
                                                      static_cast<int>(pieces.size()));
    const btTransform t = ToBt(X_SP);
    for (const auto& piece : pieces) {
      auto hull = MakePrismHull(piece, options.margin_m);
      compound->addChildShape(t, hull.get());
      shapes.push_back(std::move(hull));
    }
    compound->setMargin(options.margin_m);
    compound->recalculateLocalAabb();
    btCompoundShape* raw = compound.get();
    shapes.push_back(std::move(compound));
    return raw;
  }

  btRigidBody* AddStatic(btCollisionShape* shape, const Pose& X_WS, double friction, int tag) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = ToBt(X_WS);
    auto body = std::make_unique<btRigidBody>(info);
    ConfigureBody(body.get(), friction);
    body->setUserIndex(tag);
    btRigidBody* raw = body.get();
    world->addRigidBody(raw);
    bodies.push_back(std::move(body));
    return raw;
  }

  void BuildRobot(const robot::RobotModel& arm, const robot::RobotModel* gripper, const Pose& X_WR);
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

namespace {

geometry::TriangleMesh GeometryMesh(const robot::Geometry& g) {
  geometry::TriangleMesh m;
  switch (g.type) {
    case robot::Geometry::Type::kBox:
      m = geometry::MakeBox(g.box_size);
      break;
    case robot::Geometry::Type::kCylinder:
      m = geometry::MakeCylinder(g.radius, g.length, 32);
      break;
    case robot::Geometry::Type::kSphere:
      m = geometry::MakeSphere(g.radius, 16);
      break;
    case robot::Geometry::Type::kMesh: {
      m = geometry::LoadMesh(g.mesh);
      for (auto& v : m.vertices) v = v.cwiseProduct(g.mesh_scale);
      break;
    }
  }
  geometry::Transform(m, g.X_LG);
  return m;
}

std::unique_ptr<btCollisionShape> GeometryShape(const robot::Geometry& g, double margin) {
  std::unique_ptr<btCollisionShape> s;
  switch (g.type) {
    case robot::Geometry::Type::kBox:
      s = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * g.box_size)));
      break;
    case robot::Geometry::Type::kCylinder:
      s = std::make_unique<btCylinderShapeZ>(btVector3(g.radius, g.radius, 0.5 * g.length));
      break;
    case robot::Geometry::Type::kSphere:
      s = std::make_unique<btSphereShape>(g.radius);
      return s;  // its margin is its radius
    case robot::Geometry::Type::kMesh: {
      geometry::TriangleMesh m = geometry::LoadMesh(g.mesh);
      auto hull = std::make_unique<btConvexHullShape>();
      hull->setMargin(margin);
      for (const auto& v : m.vertices)
        hull->addPoint(ToBt(Eigen::Vector3d(v.cwiseProduct(g.mesh_scale))), false);
      hull->recalcLocalAabb();
      s = std::move(hull);
      return s;
    }
  }
  s->setMargin(margin);  // inside the box/cylinder: the surface stays exact
  return s;
}

}  // namespace

void World::Impl::BuildRobot(const robot::RobotModel& arm, const robot::RobotModel* gripper,
                             const Pose& X_WR) {
  // Gather the links of both models in tree order; the gripper's root hangs on the flange.
  auto add_model = [&](const robot::RobotModel& model, bool is_gripper, int mount) {
    for (size_t i = 0; i < model.links.size(); ++i) {
      RobotLink l;
      l.link = &model.links[i];
      l.name = model.links[i].name;
      l.gripper = is_gripper;
      if (i == 0) {
        l.parent = mount;
      } else {
        const robot::Joint& jt = model.joints[i - 1];
        l.joint = &jt;
        l.X_PJ = jt.X_PJ;
        auto it = link_index.find(jt.parent);
        if (it == link_index.end())
          throw InputError("physics: robot '" + model.name + "': joint '" + jt.name +
                           "' has parent '" + jt.parent + "' after its child");
        l.parent = it->second;
      }
      if (link_index.count(l.name))
        throw InputError("physics: robot link name '" + l.name + "' used twice");
      link_index[l.name] = static_cast<int>(links.size());
      links.push_back(std::move(l));
    }
  };
  add_model(arm, false, -1);
  if (gripper) {
    int mount = -1;
    for (const char* n : {"flange", "tool0"})
      if (link_index.count(n)) {
        mount = link_index[n];
        break;
      }
    if (mount < 0) mount = static_cast<int>(links.size()) - 1;
    add_model(*gripper, true, mount);
  }

  // Inertial frames: Bullet wants the link frame at the centre of mass, along principal axes.
  for (auto& l : links) {
    if (l.link->inertial && l.link->inertial->mass_kg > 0) {
      const auto& in = *l.link->inertial;
      l.mass = in.mass_kg;
      Eigen::Matrix3d V = PrincipalFrame(in.inertia, &l.inertia_diag);
      l.X_LB = in.X_LI;
      l.X_LB.linear() = in.X_LI.linear() * V;
      l.inertia_diag = l.inertia_diag.cwiseMax(1e-9);
    } else {  // frames without mass (flange, tool point): a tiny body keeps Featherstone regular
      l.mass = 1e-4;
      l.inertia_diag = Eigen::Vector3d::Constant(1e-9);
    }
  }

  const int n_links = static_cast<int>(links.size()) - 1;
  const RobotLink& base = links[0];
  mb_owner = std::make_unique<btMultiBody>(n_links, base.mass, ToBt(base.inertia_diag),
                                           /*fixedBase=*/true, /*canSleep=*/false);
  mb = mb_owner.get();
  mb->setBaseWorldTransform(ToBt(X_WR * base.X_LB));
  links[0].mb_link = -1;
  for (int k = 1; k <= n_links; ++k) {
    RobotLink& l = links[k];
    l.mb_link = k - 1;
    const RobotLink& p = links[l.parent];
    // Child body frame in the parent link frame at q = 0.
    const Pose X_PcB = l.X_PJ * l.X_LB;
    const Eigen::Matrix3d R_rel = X_PcB.linear().transpose() * p.X_LB.linear();
    const btQuaternion rot = ToBtQuat(R_rel);
    const Eigen::Vector3d parent_com_to_pivot = p.X_LB.inverse() * l.X_PJ.translation();
    const Eigen::Vector3d pivot_to_com = l.X_LB.linear().transpose() * l.X_LB.translation();
    const bool movable = l.joint && (l.joint->type == robot::Joint::Type::kRevolute ||
                                     l.joint->type == robot::Joint::Type::kContinuous ||
                                     l.joint->type == robot::Joint::Type::kPrismatic);
    if (!movable) {
      mb->setupFixed(l.mb_link, l.mass, ToBt(l.inertia_diag), p.mb_link, rot,
                     ToBt(parent_com_to_pivot), ToBt(pivot_to_com), true);
      continue;
    }
    const Eigen::Vector3d axis = l.X_LB.linear().transpose() * l.joint->axis.normalized();
    if (l.joint->type == robot::Joint::Type::kPrismatic) {
      mb->setupPrismatic(l.mb_link, l.mass, ToBt(l.inertia_diag), p.mb_link, rot, ToBt(axis),
                         ToBt(parent_com_to_pivot), ToBt(pivot_to_com), true);
    } else {
      mb->setupRevolute(l.mb_link, l.mass, ToBt(l.inertia_diag), p.mb_link, rot, ToBt(axis),
                        ToBt(parent_com_to_pivot), ToBt(pivot_to_com), true);
    }
    l.dof = static_cast<int>(dof_link.size());
    dof_link.push_back(k);
    (l.gripper ? gripper_dofs : arm_dofs).push_back(l.dof);
  }
  mb->finalizeMultiDof();
  mb->setHasSelfCollision(false);
  mb->setUseGyroTerm(true);
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  mb->setMaxCoordinateVelocity(50.0);

  // Colliders: each link's collision geometry as a compound in its body frame.
  for (auto& l : links) {
    for (const auto& g : l.link->visuals) geometry::Append(l.visual, GeometryMesh(g));
    if (l.link->collisions.empty()) continue;
    auto compound =
        std::make_unique<btCompoundShape>(true, static_cast<int>(l.link->collisions.size()));
    for (const auto& g : l.link->collisions) {
      auto s = GeometryShape(g, options.margin_m);
      compound->addChildShape(ToBt(l.X_LB.inverse() * g.X_LG), s.get());
      shapes.push_back(std::move(s));
    }
    compound->setMargin(options.margin_m);
    compound->recalculateLocalAabb();
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, l.mb_link);
    col->setCollisionShape(compound.get());
    shapes.push_back(std::move(compound));
    ConfigureBody(col.get(), l.gripper ? options.finger_friction : options.robot_friction);
    // Finger pads touch over a patch, not a point: torsional friction about the contact normal.
    // Bullet 3.24 combines spinning0 x mu1 + spinning1 x mu0, so a pad (0.01, mu 2.0) on a part
    // (1.0, mu 0.5) limits the torque at 2.005 m x the normal force: turning about the normal is
    // in effect locked. An honest pad radius (mu0 mu1 x 0.01-0.05 m, through Bullet's combine
    // callback) and rolling friction on the pads were measured and held worse (No.2 turned
    // 12-20 degrees in the carry test), so this is kept; docs/architecture.md has the figures.
    if (l.gripper) col->setSpinningFriction(options.finger_spinning_friction_m);
    col->setUserIndex(static_cast<int>(&l - links.data()));
    l.collider = col.get();
    if (l.mb_link < 0)
      mb->setBaseCollider(col.get());
    else
      mb->getLink(l.mb_link).m_collider = col.get();
    if (l.mb_link < 0) {  // the fixed base is static: no contacts with the table each step
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world->addCollisionObject(col.get(), btBroadphaseProxy::StaticFilter,
                                btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    } else {
      world->addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter,
                                btBroadphaseProxy::AllFilter);
    }
    colliders.push_back(std::move(col));
  }
  world->addMultiBody(mb);

  // A motor per movable joint (holding its position until told otherwise) and joint limits.
  for (size_t j = 0; j < dof_link.size(); ++j) {
    const RobotLink& l = links[dof_link[j]];
    const double effort = l.joint->effort > 0 ? l.joint->effort : 100.0;
    auto m =
        std::make_unique<btMultiBodyJointMotor>(mb, l.mb_link, 0, 0.0, effort * options.step_s);
    m->setPositionTarget(0.0, 0.2);
    m->setVelocityTarget(0.0, 1.0);
    world->addMultiBodyConstraint(m.get());
    motors.push_back(std::move(m));
    const double range = l.joint->upper - l.joint->lower;
    // Each limit costs two solver rows every step; the gripper's servo targets stay in range.
    if (options.joint_limits && l.joint->type != robot::Joint::Type::kContinuous && range > 0 &&
        range < 2 * M_PI - 1e-6) {
      auto lim = std::make_unique<btMultiBodyJointLimitConstraint>(mb, l.mb_link, l.joint->lower,
                                                                   l.joint->upper);
      world->addMultiBodyConstraint(lim.get());
      dof_limit.resize(j + 1, nullptr);
      dof_limit[j] = lim.get();
      limits.push_back(std::move(lim));
    }
  }
  dof_limit.resize(dof_link.size(), nullptr);
  UpdateKinematics();
}

World::World(const scene::Scene& scene, const scene::Layout& layout, const robot::RobotModel* arm,
             const robot::RobotModel* gripper)
    : World(scene, layout, arm, gripper, WorldOptions::FromParams(scene.physics)) {}

World::World(const scene::Scene& scene, const scene::Layout& layout, const robot::RobotModel* arm,
             const robot::RobotModel* gripper, const WorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.options = options;
  if (layout.X_WP.size() != scene.parts.size())
    throw InputError("physics: the layout has " + std::to_string(layout.X_WP.size()) +
                     " part poses for " + std::to_string(scene.parts.size()) + " parts");
  {
    auto cell_world = std::make_unique<CellDynamicsWorld>(&I.dispatcher, &I.broadphase, &I.solver,
                                                          &I.config, options.contact_islands);
    cell_world->normals_follow_bodies = options.contact_normals_follow_bodies;
    I.world = std::move(cell_world);
  }
  btMultiBodyDynamicsWorld& w = *I.world;
  w.setGravity(btVector3(0, 0, -9.81));
  btContactSolverInfo& si = w.getSolverInfo();
  si.m_numIterations = options.solver_iterations;
  si.m_erp = 0.2;
  si.m_erp2 = options.contact_erp;
  si.m_frictionERP = options.friction_erp;
  si.m_globalCfm = options.cfm;
  si.m_splitImpulse = false;  // never engages at millimetre depths anyway (-0.04 m threshold)
  si.m_restitution = 0.0;
  si.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_USE_2_FRICTION_DIRECTIONS |
                    SOLVER_USE_ARTICULATED_WARMSTARTING;
  si.m_timeStep = options.step_s;
  si.m_leastSquaresResidualThreshold = options.residual_threshold;

  // Table: a box whose top face centre is X_WT (btBoxShape's margin lies inside the box).
  const Eigen::Vector3d tsize = scene.table.size_m;
  I.X_WTable = scene.table.X_WT * Eigen::Translation3d(0, 0, -0.5 * tsize.z());
  I.table_top = scene.table_top_z();
  {
    auto s = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * tsize)));
    s->setMargin(options.margin_m);
    I.table = I.AddStatic(s.get(), I.X_WTable, options.table_friction, kTagTable);
    I.shapes.push_back(std::move(s));
    I.table_mesh = geometry::MakeBox(tsize);
  }
  // Box: a static compound of its convex prisms.
  I.X_WB = layout.X_WB;
  I.pockets = scene.box.pockets;
  I.box_mesh = scene.box.mesh;
  I.box_top_z = scene.box.size_m.z();
  if (!scene.box.pieces.empty()) {
    const std::vector<geometry::ConvexPrism> pieces =
        options.box_hull_fillers ? BoxPrisms(scene.box) : scene.box.pieces;
    btCompoundShape* c = I.PrismCompound(pieces, Pose::Identity());
    I.box = I.AddStatic(c, I.X_WB, options.box_friction, kTagBox);
  }
  // Parts: dynamic compounds in their principal frame at the centre of mass.
  const int n = static_cast<int>(scene.parts.size());
  I.parts.assign(n, nullptr);
  I.X_PB.assign(n, Pose::Identity());
  I.footprints.resize(n);
  I.part_meshes.resize(n);
  for (int i = 0; i < n; ++i) {
    const scene::PartSpec& spec = scene.parts[i];
    I.footprints[i] = spec.footprint;
    I.part_meshes[i] = spec.mesh;
    if (!options.only_parts.empty() &&
        std::find(options.only_parts.begin(), options.only_parts.end(), i) ==
            options.only_parts.end())
      continue;
    if (spec.pieces.empty() || !(spec.mass_kg > 0))
      throw InputError("physics: part '" + spec.name + "' has no convex pieces or no mass");
    MassProperties mp = PrismMassProperties(spec.pieces, spec.mass_kg);
    Eigen::Vector3d diag;
    const Eigen::Matrix3d V = PrincipalFrame(mp.inertia, &diag);
    Pose X_PB = Pose::Identity();
    X_PB.linear() = V;
    X_PB.translation() = mp.p_com;
    I.X_PB[i] = X_PB;
    btCompoundShape* c = I.PrismCompound(spec.pieces, X_PB.inverse());
    btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, c, ToBt(diag));
    info.m_startWorldTransform = ToBt(layout.X_WP[i] * X_PB);
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    I.ConfigureBody(body.get(), spec.friction);
    body->setSpinningFriction(1.0);  // x the pads' mu 2.0: see the finger colliders above
    body->setUserIndex(i);
    body->setSleepingThresholds(0.002, 0.02);  // 2 mm/s, ~1 deg/s for 2 s: really at rest
    if (!options.allow_sleep) body->setActivationState(DISABLE_DEACTIVATION);
    I.parts[i] = body.get();
    w.addRigidBody(body.get());
    I.bodies.push_back(std::move(body));
  }
  if (arm) I.BuildRobot(*arm, gripper, scene.X_WR);
}

World::~World() = default;

void World::Step() {
  impl_->world->stepSimulation(impl_->options.step_s, 0, impl_->options.step_s);
  impl_->UpdateKinematics();
  ++impl_->steps;
}

void World::StepFor(double duration_s) {
  const int64_t n = static_cast<int64_t>(std::ceil(duration_s / impl_->options.step_s - 1e-9));
  for (int64_t i = 0; i < n; ++i) Step();
}

double World::time_s() const { return impl_->steps * impl_->options.step_s; }
int64_t World::step_count() const { return impl_->steps; }
const WorldOptions& World::options() const { return impl_->options; }

int World::num_parts() const { return static_cast<int>(impl_->parts.size()); }
bool World::has_part(int i) const {
  return i >= 0 && i < num_parts() && impl_->parts[i] != nullptr;
}

Pose World::TruePartPose(int i) const {
  return ToPose(impl_->Part(i)->getWorldTransform()) * impl_->X_PB[i].inverse();
}

Eigen::Vector3d World::TruePartVelocity(int i) const {
  const btRigidBody* b = impl_->Part(i);
  const Pose X_WP = TruePartPose(i);
  const btVector3 r = ToBt(Eigen::Vector3d(X_WP.translation())) - b->getCenterOfMassPosition();
  return ToEigen(b->getLinearVelocity() + b->getAngularVelocity().cross(r));
}

Eigen::Vector3d World::TruePartAngularVelocity(int i) const {
  return ToEigen(impl_->Part(i)->getAngularVelocity());
}

void World::LockPartRotation(int i) {
  auto* b = const_cast<btRigidBody*>(impl_->Part(i));
  b->setAngularFactor(btVector3(0, 0, 0));
  b->setAngularVelocity(btVector3(0, 0, 0));
}

Pose World::TrueBoxPose() const { return impl_->X_WB; }

Pose World::TruePocketPose(int pocket) const {
  if (pocket < 0 || pocket >= static_cast<int>(impl_->pockets.size()))
    throw InputError("physics: no pocket " + std::to_string(pocket));
  return impl_->X_WB * impl_->pockets[pocket].X_BH;
}

bool World::PartFullyInPocket(int part, int pocket) const {
  const Pose X_HP = TruePocketPose(pocket).inverse() * TruePartPose(part);
  const geometry::Polygon& outline = impl_->pockets[pocket].outline;
  for (const auto& c : impl_->footprints[part].outer) {
    const Eigen::Vector3d p_H = X_HP * Eigen::Vector3d(c.x(), c.y(), 0.0);
    if (!(p_H.z() < 0.0)) return false;
    // Inside, or outside by no more than the margin: the hulls' edges are rounded by it, so a
    // part's corner can sit that far into a rounded plate corner.
    if (!geometry::Contains(outline, p_H.head<2>()) &&
        geometry::DistanceToBoundary(outline, p_H.head<2>()) > impl_->options.margin_m)
      return false;
  }
  return true;
}

int World::PocketOfPart(int part) const {
  for (int k = 0; k < static_cast<int>(impl_->pockets.size()); ++k)
    if (PartFullyInPocket(part, k)) return k;
  return -1;
}

double World::MaxPenetration(int part) const {
  double deepest = 0.0;
  btDispatcher* d = impl_->world->getDispatcher();
  const btCollisionObject* target = part >= 0 ? impl_->Part(part) : nullptr;
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    if (target && pm->getBody0() != target && pm->getBody1() != target) continue;
    for (int c = 0; c < pm->getNumContacts(); ++c)
      deepest = std::max(deepest, -static_cast<double>(pm->getContactPoint(c).getDistance()));
  }
  return deepest;
}

std::vector<VisualBody> World::VisualBodies() const {
  const Impl& I = *impl_;
  std::vector<VisualBody> out;
  out.push_back({&I.table_mesh, I.X_WTable, Eigen::Vector3f(0.55f, 0.42f, 0.30f)});
  if (!I.box_mesh.empty()) out.push_back({&I.box_mesh, I.X_WB, Eigen::Vector3f(0.2f, 0.35f, 0.7f)});
  for (int i = 0; i < num_parts(); ++i)
    if (has_part(i))
      out.push_back({&I.part_meshes[i], TruePartPose(i), Eigen::Vector3f(0.9f, 0.5f, 0.1f)});
  for (size_t k = 0; k < I.links.size(); ++k) {
    const RobotLink& l = I.links[k];
    if (l.visual.empty()) continue;
    out.push_back(
        {&l.visual, LinkPose(static_cast<int>(k)),
         l.gripper ? Eigen::Vector3f(0.15f, 0.15f, 0.15f) : Eigen::Vector3f(0.6f, 0.65f, 0.7f),
         true});
  }
  return out;
}

bool World::has_robot() const { return impl_->mb != nullptr; }
int World::num_joints() const { return static_cast<int>(impl_->dof_link.size()); }
const robot::Joint& World::joint(int j) const {
  return *impl_->links.at(impl_->dof_link.at(j)).joint;
}
int World::FindJoint(const std::string& name) const {
  for (int j = 0; j < num_joints(); ++j)
    if (joint(j).name == name) return j;
  return -1;
}
const std::vector<int>& World::arm_joints() const { return impl_->arm_dofs; }
const std::vector<int>& World::gripper_joints() const { return impl_->gripper_dofs; }

double World::JointPosition(int j) const {
  return impl_->mb->getJointPos(impl_->links.at(impl_->dof_link.at(j)).mb_link);
}
double World::JointVelocity(int j) const {
  return impl_->mb->getJointVel(impl_->links.at(impl_->dof_link.at(j)).mb_link);
}

void World::SetJointMotor(int j, double q_target, double qd_target, double kp, double kd,
                          double max_effort_nm) {
  btMultiBodyJointMotor* m = impl_->motors.at(j).get();
  m->setPositionTarget(q_target, kp);
  m->setVelocityTarget(qd_target, kd);
  m->setMaxAppliedImpulse(max_effort_nm * impl_->options.step_s);
}

void World::SetJointLimits(int j, double lower, double upper) {
  btMultiBodyJointLimitConstraint* lim = impl_->dof_limit.at(j);
  if (!lim) return;
  const robot::Joint& jt = joint(j);
  if (lower > upper) {
    lower = jt.lower;
    upper = jt.upper;
  }
  lim->setLowerBound(std::max(lower, jt.lower));
  lim->setUpperBound(std::min(upper, jt.upper));
}

void World::ResetJointPosition(int j, double q) {
  const int link = impl_->links.at(impl_->dof_link.at(j)).mb_link;
  impl_->mb->setJointPos(link, q);
  impl_->mb->setJointVel(link, 0.0);
  impl_->UpdateKinematics();
}

int World::FindLink(const std::string& name) const {
  auto it = impl_->link_index.find(name);
  return it == impl_->link_index.end() ? -1 : it->second;
}
const std::string& World::link_name(int link) const { return impl_->links.at(link).name; }
int World::num_links() const { return static_cast<int>(impl_->links.size()); }

Pose World::LinkPose(int link) const {
  const RobotLink& l = impl_->links.at(link);
  return impl_->BodyPose(l) * l.X_LB.inverse();
}

bool World::LinkTouches(int link, int part, double distance_m) const {
  const Impl& I = *impl_;
  const btCollisionObject* col = I.links.at(link).collider;
  if (!col) return false;
  btDispatcher* d = I.world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    const btCollisionObject* other = nullptr;
    if (pm->getBody0() == col)
      other = pm->getBody1();
    else if (pm->getBody1() == col)
      other = pm->getBody0();
    else
      continue;
    if (I.RobotLinkOf(other) >= 0) continue;
    if (part >= 0 && other->getUserIndex() != part) continue;
    if (part == -1 && other->getUserIndex() < 0) continue;
    for (int c = 0; c < pm->getNumContacts(); ++c)
      if (pm->getContactPoint(c).getDistance() <= distance_m) return true;
  }
  return false;
}

double World::LinkContactForce(int link) const {
  const Impl& I = *impl_;
  const btCollisionObject* col = I.links.at(link).collider;
  if (!col) return 0.0;
  double impulse = 0.0;
  btDispatcher* d = I.world->getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    const btCollisionObject* other = nullptr;
    if (pm->getBody0() == col)
      other = pm->getBody1();
    else if (pm->getBody1() == col)
      other = pm->getBody0();
    else
      continue;
    if (I.RobotLinkOf(other) >= 0) continue;
    for (int c = 0; c < pm->getNumContacts(); ++c)
      impulse += pm->getContactPoint(c).getAppliedImpulse();
  }
  return impulse / I.options.step_s;
}

}  // namespace kittwin::physics
