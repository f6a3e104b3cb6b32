#include "planning/collision_scene.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "common/error.h"
#include "common/log.h"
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
    btVector3 aabb_min, aabb_max;  // in W, refreshed when posed
  };

  // A checked pair and its narrowphase algorithm (created on first AABB overlap, kept).
  struct Pair {
    int a = -1, b = -1;
    btCollisionAlgorithm* algo = nullptr;
  };

  // Records whether any contact point penetrates; adds nothing to the manifolds, so no stale
  // points survive from one configuration to the next.
  struct PenetrationResult : public btManifoldResult {
    PenetrationResult(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b)
        : btManifoldResult(a, b) {}
    void addContactPoint(const btVector3&, const btVector3&, btScalar depth) override {
      if (depth < 0) hit = true;
    }
    bool hit = false;
  };

  Impl(const robot::RobotModel& arm_model, const robot::RobotModel* gripper_model)
      : dispatcher(&config), arm(arm_model) {
    if (gripper_model) gripper.emplace(*gripper_model);
  }

  ~Impl() { FreePairs(); }

  void FreePairs() {
    for (Pair& p : pairs) {
      if (!p.algo) continue;
      p.algo->~btCollisionAlgorithm();
      dispatcher.freeCollisionAlgorithm(p.algo);
    }
    pairs.clear();
  }

  // Checked pairs, movable-vs-static first (the likeliest hits when planning near the table).
  void RebuildPairs() {
    FreePairs();
    // Removed objects leave empty slots (ids stay stable), and the task replaces the gripper and
    // the obstacles many times per iteration: loop over the live objects only.
    std::vector<int> live;
    for (size_t i = 0; i < objects.size(); ++i)
      if (objects[i]) live.push_back(static_cast<int>(i));
    const int n = static_cast<int>(live.size());
    for (int pass = 0; pass < 2; ++pass)
      for (int li = 0; li < n; ++li)
        for (int lj = li + 1; lj < n; ++lj) {
          const int i = live[li], j = live[lj];
          if (!Checked(i, j)) continue;
          const bool has_static =
              objects[i]->kind == Kind::kStatic || objects[j]->kind == Kind::kStatic;
          if (has_static == (pass == 0)) pairs.push_back({i, j, nullptr});
        }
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
    // One name -> id map per rebuild (the first object of a name, as Find): the task rebuilds
    // the scene's obstacles before most plans, and a linear Find per allowed pair cost ~6 % of a
    // benchmark run.
    std::unordered_map<std::string_view, int> id_of;
    id_of.reserve(objects.size());
    for (size_t i = 0; i < objects.size(); ++i)
      if (objects[i]) id_of.emplace(objects[i]->name, static_cast<int>(i));
    allowed_ids.clear();
    for (const auto& [a, b] : allowed_names) {
      const auto ia = id_of.find(a), ib = id_of.find(b);
      if (ia == id_of.end() || ib == id_of.end()) continue;
      allowed_ids.insert(ia->second < ib->second ? std::make_pair(ia->second, ib->second)
                                                 : std::make_pair(ib->second, ia->second));
    }
    RebuildPairs();
  }

  int Add(std::unique_ptr<Object> o, const Pose& X_WO) {
    const int id = static_cast<int>(objects.size());
    o->co = std::make_unique<btCollisionObject>();
    o->co->setCollisionShape(o->shapes.back().get());
    o->co->setUserIndex(id);
    o->co->setWorldTransform(ToBt(X_WO));
    o->co->setCollisionFlags(o->kind == Kind::kStatic ? btCollisionObject::CF_STATIC_OBJECT
                                                      : btCollisionObject::CF_KINEMATIC_OBJECT);
    o->co->getCollisionShape()->getAabb(o->co->getWorldTransform(), o->aabb_min, o->aabb_max);
    objects.push_back(std::move(o));
    RebuildAllowedIds();
    return id;
  }

  void RemoveId(int id) {
    FreePairs();
    objects[id].reset();
    RebuildAllowedIds();
  }

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDispatcherInfo dispatch_info;
  std::vector<std::unique_ptr<Object>> objects;
  std::vector<Pair> pairs;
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
  // A perceived outline can cross itself (a thin neck of a contour traced at pixel size): it has
  // no convex decomposition, so the obstacle becomes its convex hull, which covers it (safe, a
  // little larger) instead of failing the whole plan.
  std::vector<geometry::Ring> pieces;
  try {
    pieces = geometry::ConvexPieces(e.outline);
  } catch (const InputError& err) {
    KITTWIN_LOG(kWarn, "planning obstacle '" << e.name << "': " << err.what()
                                                << "; its convex hull stands in for it");
    pieces = {geometry::ConvexHull(e.outline.outer)};
  }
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
    if (o->kind == Impl::Kind::kStatic) continue;
    if (o->kind == Impl::Kind::kLink) {
      o->co->setWorldTransform(ToBt(m.link_poses[o->link] * o->X_LS));
    } else {  // gripper, held object: on the flange
      o->co->setWorldTransform(ToBt(m.link_poses[m.flange_link]));
    }
    o->co->getCollisionShape()->getAabb(o->co->getWorldTransform(), o->aabb_min, o->aabb_max);
  }
}

bool CollisionScene::Detect(std::vector<std::pair<std::string, std::string>>* out) {
  Impl& m = *impl_;
  bool hit = false;
  for (Impl::Pair& p : m.pairs) {
    const Impl::Object& a = *m.objects[p.a];
    const Impl::Object& b = *m.objects[p.b];
    if (!TestAabbAgainstAabb2(a.aabb_min, a.aabb_max, b.aabb_min, b.aabb_max)) continue;
    const btCollisionObjectWrapper wa(nullptr, a.co->getCollisionShape(), a.co.get(),
                                      a.co->getWorldTransform(), -1, -1);
    const btCollisionObjectWrapper wb(nullptr, b.co->getCollisionShape(), b.co.get(),
                                      b.co->getWorldTransform(), -1, -1);
    if (!p.algo) p.algo = m.dispatcher.findAlgorithm(&wa, &wb, nullptr, BT_CONTACT_POINT_ALGORITHMS);
    if (!p.algo) continue;
    Impl::PenetrationResult result(&wa, &wb);
    p.algo->processCollision(&wa, &wb, m.dispatch_info, &result);
    if (result.hit) {
      hit = true;
      if (!out) return true;
      out->emplace_back(a.name, b.name);
    }
  }
  return hit;
}

bool CollisionScene::IsValid(const robot::JointVector& q) {
  ++num_checks_;
  if (!WithinLimits(q)) return false;
  if (options_.state_filter && !options_.state_filter(q)) return false;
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
                                    double step_rad, robot::JointVector* first_invalid) {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(span / step_rad)));
  for (int i = 0; i <= n; ++i) {
    const robot::JointVector q = a + (b - a) * (static_cast<double>(i) / n);
    if (!IsValid(q)) {
      if (first_invalid) *first_invalid = q;
      return false;
    }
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
