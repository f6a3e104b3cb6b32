// Builds the robot of physics::World: the arm's and the gripper's links (the gripper's root on
// the arm's flange) as one fixed-base btMultiBody, its colliders, a motor per movable joint and
// the joint limits, in that order (the order of the Bullet calls sets the trajectory: keep it).
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <cmath>

#include "geometry/mesh_builders.h"
#include "mesh_io/mesh_io.h"
#include "physics/world_impl.h"

namespace kittwin::physics {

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
  GatherLinks(arm, gripper);
  SetInertialFrames();
  SetUpMultiBody(X_WR);
  AddColliders();
  world->addMultiBody(mb);
  AddDrives();
  UpdateKinematics();
}

// The links of both models in tree order; the gripper's root hangs on the flange.
void World::Impl::GatherLinks(const robot::RobotModel& arm, const robot::RobotModel* gripper) {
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
}

// Inertial frames: Bullet wants the link frame at the centre of mass, along principal axes.
void World::Impl::SetInertialFrames() {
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
}

// The multibody at q = 0: a fixed base at X_WR, each movable joint a World joint (arm's first).
void World::Impl::SetUpMultiBody(const Pose& X_WR) {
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
}

// Colliders: each link's collision geometry as a compound in its body frame.
void World::Impl::AddColliders() {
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
    if (options.friction_anchors)  // world_build.cc: anchors where the robot touches
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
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
}

// A motor per movable joint (holding its position until told otherwise) and joint limits.
void World::Impl::AddDrives() {
  for (size_t j = 0; j < dof_link.size(); ++j) {
    const RobotLink& l = links[dof_link[j]];
    const double effort = l.joint->effort > 0 ? l.joint->effort : 100.0;
    auto m = std::make_unique<JointDrive>(mb, l.mb_link, effort * options.step_s);
    m->Aim(0.0, 0.0, 0.2, 1.0, effort * options.step_s);
    world->addMultiBodyConstraint(m.get());
    motors.push_back(std::move(m));
    const double range = l.joint->upper - l.joint->lower;
    // Each limit costs two solver rows every step; the gripper's servo targets stay in range.
    if (options.joint_limits && l.joint->type != robot::Joint::Type::kContinuous && range > 0 &&
        range < 2 * M_PI - 1e-6) {
      auto lim = std::make_unique<JointLimit>(mb, l.mb_link, l.joint->lower,
                                                                   l.joint->upper);
      world->addMultiBodyConstraint(lim.get());
      dof_limit.resize(j + 1, nullptr);
      dof_limit[j] = lim.get();
      limits.push_back(std::move(lim));
    }
  }
  dof_limit.resize(dof_link.size(), nullptr);
}

}  // namespace kittwin::physics
