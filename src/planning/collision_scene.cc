#include "planning/collision_scene.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <optional>
#include <set>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "geometry/polygon_ops.h"

namespace kittwin::planning {
namespace {

btTransform ToBt(const Pose& X) {
  const Eigen::Matrix3d& R = X.linear();
  const Eigen::Vector3d& p = X.translation();
  return btTransform(btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                 R(2, 1), R(2, 2)),
                     btVector3(p.x(), p.y(), p.z()));
}

constexpr double kShapeMargin = 0.001;  // inside boxes/cylinders: their size is unchanged

}  // namespace

struct CollisionScene::Impl {
  enum class Kind { kLink, kGripper, kHeld, kStatic };
  struct Object {
    std::string name;
    Kind kind = Kind::kStatic;
    int link = -1;                      // arm link index (kLink)
    Pose X_LS = Pose::Identity();       // single-shape links: the shape in the link frame
    std::vector<std::unique_ptr<btCollisionShape>> shapes;  // owned; back() is the root shape
    std::unique_ptr<btCollisionObject> co;
  };

  struct Filter : public btOverlapFilterCallback {
    Impl* impl = nullptr;
    bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override {
      const auto* oa = static_cast<const btCollisionObject*>(a->m_clientObject);
      const auto* ob = static_cast<const btCollisionObject*>(b->m_clientObject);
      return impl->Checked(oa->getUserIndex(), ob->getUserIndex());
    }
  };

  Impl(const robot::RobotModel& arm_model, const robot::RobotModel* gripper_model)
      : dispatcher(&config), world(&dispatcher, &broadphase, &config), arm(arm_model) {
    if (gripper_model) gripper.emplace(*gripper_model);
    filter.impl = this;
    world.getPairCache()->setOverlapFilterCallback(&filter);
    world.setForceUpdateAllAabbs(false);
  }

  ~Impl() {
    for (auto& o : objects)
      if (o) world.removeCollisionObject(o->co.get());
  }

  bool Checked(int a, int b) const {
    if (a < 0 || b < 0 || a >= static_cast<int>(objects.size()) ||
        b >= static_cast<int>(objects.size()) || !objects[a] || !objects[b])
      return false;
    if (objects[a]->kind == Kind::kStatic && objects[b]->kind == Kind::kStatic) return false;
    const auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
    return !allowed_ids.count(key);
  }

  int Find(const std::string& name) const {
    for (size_t i = 0; i < objects.size(); ++i)
      if (objects[i] && objects[i]->name == name) return static_cast<int>(i);
    return -1;
  }

  void RebuildAllowedIds() {
    allowed_ids.clear();
    for (const auto& [a, b] : allowed_names) {
      const int ia = Find(a), ib = Find(b);
      if (ia >= 0 && ib >= 0) allowed_ids.insert(ia < ib ? std::make_pair(ia, ib)
                                                         : std::make_pair(ib, ia));
    }
    // Pairs cached by the broadphase under the old rules are filtered again in Detect().
  }

  int Add(std::unique_ptr<Object> o, const Pose& X_WO) {
    const int id = static_cast<int>(objects.size());
    o->co = std::make_unique<btCollisionObject>();
    o->co->setCollisionShape(o->shapes.back().get());
    o->co->setUserIndex(id);
    o->co->setWorldTransform(ToBt(X_WO));
    o->co->setCollisionFlags(o->kind == Kind::kStatic ? btCollisionObject::CF_STATIC_OBJECT
                                                      : btCollisionObject::CF_KINEMATIC_OBJECT);
    o->co->setActivationState(DISABLE_DEACTIVATION);
    world.addCollisionObject(o->co.get());
    objects.push_back(std::move(o));
    RebuildAllowedIds();
    return id;
  }

  void RemoveId(int id) {
    world.removeCollisionObject(objects[id]->co.get());
    objects[id].reset();
    RebuildAllowedIds();
  }

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btCollisionWorld world;
  Filter filter;
  std::vector<std::unique_ptr<Object>> objects;
  std::set<std::pair<std::string, std::string>> allowed_names;
  std::set<std::pair<int, int>> allowed_ids;
  robot::KinematicTree arm;
  std::optional<robot::KinematicTree> gripper;
  int flange_link = -1;
  int gripper_id = -1, held_id = -1;
  std::string held_name;
  std::vector<Pose> link_poses;
};

namespace {

using Impl = CollisionScene::Impl;

// The shape of one URDF geometry, padded. Meshes are not supported in planning.
std::unique_ptr<btCollisionShape> ShapeOf(const robot::Geometry& g, double pad,
                                          const std::string& where) {
  std::unique_ptr<btCollisionShape> s;
  switch (g.type) {
    case robot::Geometry::Type::kBox: {
      const Eigen::Vector3d h = 0.5 * g.box_size + Eigen::Vector3d::Constant(pad);
      s = std::make_unique<btBoxShape>(btVector3(h.x(), h.y(), h.z()));
      break;
    }
    case robot::Geometry::Type::kCylinder:
      s = std::make_unique<btCylinderShapeZ>(
          btVector3(g.radius + pad, g.radius + pad, 0.5 * g.length + pad));
      break;
    case robot::Geometry::Type::kSphere: s = std::make_unique<btSphereShape>(g.radius + pad); break;
    case robot::Geometry::Type::kMesh:
      throw InputError(where + ": mesh collision geometry is not supported by the planner's "
                               "collision scene (use boxes, cylinders, spheres)");
  }
  if (g.type != robot::Geometry::Type::kSphere) s->setMargin(kShapeMargin);
  return s;
}

std::unique_ptr<Impl::Object> ExtrudedObject(const ExtrudedObstacle& e, const Pose& X_parent_O,
                                             Impl::Kind kind) {
  if (e.outline.outer.size() < 3)
    throw InputError("planning obstacle '" + e.name + "': outline has fewer than 3 points");
  if (!(e.z_max_m > e.z_min_m)) {
    std::ostringstream ss;
    ss << "planning obstacle '" << e.name << "': z_max " << e.z_max_m << " <= z_min " << e.z_min_m;
    throw InputError(ss.str());
  }
  if (!(e.margin_m >= 0.0)) throw InputError("planning obstacle '" + e.name + "': margin < 0");
  auto o = std::make_unique<Impl::Object>();
  o->name = e.name;
  o->kind = kind;
  const std::vector<geometry::Ring> pieces = geometry::ConvexPieces(e.outline);
  auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(pieces.size()));
  const double margin = std::max(e.margin_m, 1e-4);
  for (const geometry::Ring& ring : pieces) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Eigen::Vector2d& p : ring) {
      hull->addPoint(btVector3(p.x(), p.y(), e.z_min_m), false);
      hull->addPoint(btVector3(p.x(), p.y(), e.z_max_m), false);
    }
    hull->setMargin(margin);  // added outward: the rounded offset by the margin
    hull->recalcLocalAabb();
    compound->addChildShape(ToBt(X_parent_O), hull.get());
    o->shapes.push_back(std::move(hull));
  }
  o->shapes.push_back(std::move(compound));
  return o;
}

}  // namespace

CollisionScene::CollisionScene(const robot::RobotModel& arm, const robot::RobotModel* gripper,
                               const CollisionSceneOptions& options,
                               const std::string& flange_link)
    : impl_(std::make_unique<Impl>(arm, gripper)), options_(options) {
  Impl& m = *impl_;
  if (m.arm.num_positions() != 6)
    throw InputError("arm model '" + arm.name + "' has " + std::to_string(m.arm.num_positions()) +
                     " actuated joints, the planner needs 6");
  for (int j = 0; j < 6; ++j) {
    const robot::Joint& jt = *arm.FindJoint(m.arm.position_name(j));
    lower_[j] = jt.lower;
    upper_[j] = jt.upper;
  }
  m.flange_link = m.arm.LinkIndex(flange_link);
  if (m.flange_link < 0) throw InputError("arm model '" + arm.name + "' has no link '" +
                                          flange_link + "'");
  const double pad = options.link_padding_m;
  // Arm links: one object per link with collision geometry; the root link is static.
  for (size_t i = 0; i < arm.links.size(); ++i) {
    const robot::Link& l = arm.links[i];
    if (l.collisions.empty()) continue;
    auto o = std::make_unique<Impl::Object>();
    o->name = l.name;
    o->kind = i == 0 ? Impl::Kind::kStatic : Impl::Kind::kLink;
    o->link = static_cast<int>(i);
    if (l.collisions.size() == 1) {
      o->X_LS = l.collisions[0].X_LG;
      o->shapes.push_back(ShapeOf(l.collisions[0], pad, "arm link '" + l.name + "'"));
    } else {
      auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(l.collisions.size()));
      for (const robot::Geometry& g : l.collisions) {
        o->shapes.push_back(ShapeOf(g, pad, "arm link '" + l.name + "'"));
        compound->addChildShape(ToBt(g.X_LG), o->shapes.back().get());
      }
      o->shapes.push_back(std::move(compound));
    }
    const Pose X = options.X_WR * m.arm.LinkPoses(Eigen::VectorXd::Zero(6))[i] * o->X_LS;
    m.Add(std::move(o), X);
  }
  // Adjacent links (a joint between them) never collide with each other.
  for (const robot::Joint& j : arm.joints) m.allowed_names.insert({j.parent, j.child});
  // The root link stands on the cell: no contact with static things is checked (static pairs).
  SetGripperJoints(options.gripper_joints);
}

CollisionScene::~CollisionScene() = default;

void CollisionScene::SetGripperJoints(const std::vector<std::pair<std::string, double>>& joints) {
  Impl& m = *impl_;
  options_.gripper_joints = joints;
  if (!m.gripper) return;
  if (m.gripper_id >= 0) m.RemoveId(m.gripper_id);
  const robot::RobotModel& g = m.gripper->model();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.gripper->num_positions());
  for (int i = 0; i < q.size(); ++i) {
    const robot::Joint& jt = *g.FindJoint(m.gripper->position_name(i));
    q[i] = std::clamp(0.0, jt.lower, jt.upper);
  }
  for (const auto& [name, v] : joints) {
    const int i = m.gripper->PositionIndex(name);
    if (i < 0) throw InputError("gripper model '" + g.name + "' has no actuated joint '" + name + "'");
    const robot::Joint& jt = *g.FindJoint(name);
    q[i] = std::clamp(v, jt.lower, jt.upper);
  }
  const std::vector<Pose> X_FL = m.gripper->LinkPoses(q);
  auto o = std::make_unique<Impl::Object>();
  o->name = "gripper";
  o->kind = Impl::Kind::kGripper;
  auto compound = std::make_unique<btCompoundShape>(true);
  for (size_t i = 0; i < g.links.size(); ++i) {
    for (const robot::Geometry& geo : g.links[i].collisions) {
      o->shapes.push_back(ShapeOf(geo, options_.link_padding_m, "gripper link '" + g.links[i].name + "'"));
      compound->addChildShape(ToBt(X_FL[i] * geo.X_LG), o->shapes.back().get());
    }
  }
  o->shapes.push_back(std::move(compound));
  m.gripper_id = m.Add(std::move(o), Pose::Identity());
  const std::string flange = m.arm.model().links[m.flange_link].name;
  m.allowed_names.insert({"gripper", flange});
  // The gripper is bolted to the flange: the link carrying the flange is adjacent too.
  for (const robot::Joint& j : m.arm.model().joints)
    if (j.child == flange) m.allowed_names.insert({"gripper", j.parent});
  if (!m.held_name.empty()) m.allowed_names.insert({m.held_name, "gripper"});
  m.RebuildAllowedIds();
}

void CollisionScene::AddBox(const CellBox& box) {
  if (!(box.size_m.minCoeff() > 0.0)) throw InputError("planning box '" + box.name + "': size must be > 0");
  if (impl_->Find(box.name) >= 0) throw InputError("planning scene: duplicate object name '" + box.name + "'");
  auto o = std::make_unique<Impl::Object>();
  o->name = box.name;
  o->kind = Impl::Kind::kStatic;
  const Eigen::Vector3d h = 0.5 * box.size_m;
  o->shapes.push_back(std::make_unique<btBoxShape>(btVector3(h.x(), h.y(), h.z())));
  o->shapes.back()->setMargin(std::min(kShapeMargin, 0.5 * h.minCoeff()));
  impl_->Add(std::move(o), box.X_WB);
}

void CollisionScene::AddObstacle(const ExtrudedObstacle& obstacle) {
  if (impl_->Find(obstacle.name) >= 0)
    throw InputError("planning scene: duplicate object name '" + obstacle.name + "'");
  impl_->Add(ExtrudedObject(obstacle, Pose::Identity(), Impl::Kind::kStatic), obstacle.X_WO);
}

bool CollisionScene::Remove(const std::string& name) {
  const int id = impl_->Find(name);
  if (id < 0 || impl_->objects[id]->kind != Impl::Kind::kStatic || impl_->objects[id]->link >= 0)
    return false;
  impl_->RemoveId(id);
  return true;
}

void CollisionScene::SetHeldObject(const ExtrudedObstacle& object_in_flange) {
  ClearHeldObject();
  ExtrudedObstacle e = object_in_flange;
  if (e.name.empty()) e.name = "held";
  if (impl_->Find(e.name) >= 0) throw InputError("planning scene: duplicate object name '" + e.name + "'");
  impl_->held_name = e.name;
  impl_->allowed_names.insert({e.name, "gripper"});
  impl_->held_id = impl_->Add(ExtrudedObject(e, e.X_WO, Impl::Kind::kHeld), Pose::Identity());
}

void CollisionScene::ClearHeldObject() {
  if (impl_->held_id >= 0) impl_->RemoveId(impl_->held_id);
  impl_->held_id = -1;
  impl_->held_name.clear();
}

void CollisionScene::SetAllowed(const std::string& a, const std::string& b, bool allowed) {
  if (allowed) {
    impl_->allowed_names.insert({a, b});
  } else {
    impl_->allowed_names.erase({a, b});
    impl_->allowed_names.erase({b, a});
  }
  impl_->RebuildAllowedIds();
}

bool CollisionScene::WithinLimits(const robot::JointVector& q) const {
  for (int j = 0; j < 6; ++j)
    if (!(q[j] >= lower_[j] && q[j] <= upper_[j])) return false;
  return true;
}

void CollisionScene::PoseArm(const robot::JointVector& q) {
  Impl& m = *impl_;
  m.link_poses = m.arm.LinkPoses(q, options_.X_WR);
  for (auto& o : m.objects) {
    if (!o) continue;
    if (o->kind == Impl::Kind::kLink) {
      o->co->setWorldTransform(ToBt(m.link_poses[o->link] * o->X_LS));
    } else if (o->kind == Impl::Kind::kGripper || o->kind == Impl::Kind::kHeld) {
      o->co->setWorldTransform(ToBt(m.link_poses[m.flange_link]));
    }
  }
}

bool CollisionScene::Detect(std::vector<std::pair<std::string, std::string>>* pairs) {
  Impl& m = *impl_;
  // Fresh contacts only: persistent manifolds would carry points of the previous state.
  for (int i = 0; i < m.dispatcher.getNumManifolds(); ++i)
    m.dispatcher.getManifoldByIndexInternal(i)->clearManifold();
  m.world.performDiscreteCollisionDetection();
  bool hit = false;
  for (int i = 0; i < m.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* man = m.dispatcher.getManifoldByIndexInternal(i);
    const int a = man->getBody0()->getUserIndex(), b = man->getBody1()->getUserIndex();
    if (!m.Checked(a, b)) continue;
    for (int k = 0; k < man->getNumContacts(); ++k) {
      if (man->getContactPoint(k).getDistance() < 0.0) {
        hit = true;
        if (!pairs) return true;
        pairs->emplace_back(m.objects[a]->name, m.objects[b]->name);
        break;
      }
    }
  }
  return hit;
}

bool CollisionScene::IsValid(const robot::JointVector& q) {
  ++num_checks_;
  if (!WithinLimits(q)) return false;
  PoseArm(q);
  return !Detect(nullptr);
}

std::vector<std::pair<std::string, std::string>> CollisionScene::Collisions(
    const robot::JointVector& q) {
  std::vector<std::pair<std::string, std::string>> pairs;
  PoseArm(q);
  Detect(&pairs);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

bool CollisionScene::IsSegmentValid(const robot::JointVector& a, const robot::JointVector& b,
                                    double step_rad) {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(span / step_rad)));
  for (int i = 0; i <= n; ++i) {
    const robot::JointVector q = a + (b - a) * (static_cast<double>(i) / n);
    if (!IsValid(q)) return false;
  }
  return true;
}

bool CollisionScene::IsPathValid(const std::vector<robot::JointVector>& path, double step_rad,
                                 int* first_bad) {
  if (path.size() == 1 && !IsValid(path[0])) {
    if (first_bad) *first_bad = 0;
    return false;
  }
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    if (!IsSegmentValid(path[i], path[i + 1], step_rad)) {
      if (first_bad) *first_bad = static_cast<int>(i);
      return false;
    }
  }
  return true;
}

std::vector<std::string> CollisionScene::ObjectNames() const {
  std::vector<std::string> names;
  for (const auto& o : impl_->objects)
    if (o) names.push_back(o->name);
  return names;
}

}  // namespace kittwin::planning
