// Builds physics::World from a scene, a layout and the robot models, in this order: the dynamics
// world and its solver settings, the table, the box, the parts (scene order), then the robot
// (robot_build.cc). The order of the Bullet calls sets the trajectory: keep it. InputError on bad input.
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include <algorithm>

#include "geometry/mesh_builders.h"
#include "geometry/polygon_ops.h"
#include "physics/cell_dynamics_world.h"
#include "physics/prism_shapes.h"
#include "physics/world_impl.h"

namespace kittwin::physics {

namespace {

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
  o.part_friction_anchors = p.Bool("part_friction_anchors", o.part_friction_anchors);
  o.allow_sleep = p.Bool("allow_sleep", o.allow_sleep);
  o.contact_islands = p.Bool("contact_islands", o.contact_islands);
  o.contact_normals_follow_bodies =
      p.Bool("contact_normals_follow_bodies", o.contact_normals_follow_bodies);
  o.joint_limits = p.Bool("joint_limits", o.joint_limits);
  o.box_hull_fillers = p.Bool("box_hull_fillers", o.box_hull_fillers);
  o.residual_threshold = p.Double("residual_threshold", o.residual_threshold, 0.0, 1.0);
  o.free_motion = p.Bool("free_motion", o.free_motion);
  p.RejectUnknown();
  return o;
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
  I.SetUpDynamics();
  I.AddTable(scene);
  I.AddBox(scene, layout);
  I.AddParts(scene, layout);
  if (arm) I.BuildRobot(*arm, gripper, scene.X_WR);
}

World::~World() = default;

void World::Impl::SetUpDynamics() {
  {
    auto cell_world = std::make_unique<CellDynamicsWorld>(&dispatcher, &broadphase, &solver,
                                                          &config, options.contact_islands);
    cell_world->normals_follow_bodies = options.contact_normals_follow_bodies;
    cell_world->after_narrow_phase = [this] {
      DecideFreeMotion();
      WatchContacts();
    };
    world = std::move(cell_world);
  }
  btMultiBodyDynamicsWorld& w = *world;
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
}

// A box whose top face centre is X_WT (btBoxShape's margin lies inside the box).
void World::Impl::AddTable(const scene::Scene& scene) {
  const Eigen::Vector3d tsize = scene.table.size_m;
  X_WTable = scene.table.X_WT * Eigen::Translation3d(0, 0, -0.5 * tsize.z());
  auto s = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * tsize)));
  s->setMargin(options.margin_m);
  table = AddStatic(s.get(), X_WTable, options.table_friction, kTagTable);
  shapes.push_back(std::move(s));
  table_mesh = geometry::MakeBox(tsize);
}

// A static compound of the box's convex prisms.
void World::Impl::AddBox(const scene::Scene& scene, const scene::Layout& layout) {
  X_WB = layout.X_WB;
  pockets = scene.box.pockets;
  box_mesh = scene.box.mesh;
  if (scene.box.pieces.empty()) return;
  const std::vector<geometry::ConvexPrism> pieces =
      options.box_hull_fillers ? BoxPrisms(scene.box) : scene.box.pieces;
  btCompoundShape* c = PrismCompound(pieces, Pose::Identity());
  box = AddStatic(c, X_WB, options.box_friction, kTagBox);
}

// Dynamic compounds in their principal frame at the centre of mass; options.only_parts left out.
void World::Impl::AddParts(const scene::Scene& scene, const scene::Layout& layout) {
  const int n = static_cast<int>(scene.parts.size());
  parts.assign(n, nullptr);
  X_PB.assign(n, Pose::Identity());
  part_names.assign(n, "");
  part_reach_m.assign(n, 0.0);
  watches.assign(n, Watch{});
  part_meshes.resize(n);
  for (int i = 0; i < n; ++i) {
    const scene::PartSpec& spec = scene.parts[i];
    part_meshes[i] = spec.mesh;
    if (!options.only_parts.empty() &&
        std::find(options.only_parts.begin(), options.only_parts.end(), i) ==
            options.only_parts.end())
      continue;
    if (spec.pieces.empty() || !(spec.mass_kg > 0))
      throw InputError("physics: part '" + spec.name + "' has no convex pieces or no mass");
    MassProperties mp = PrismMassProperties(spec.pieces, spec.mass_kg);
    Eigen::Vector3d diag;
    const Eigen::Matrix3d V = PrincipalFrame(mp.inertia, &diag);
    Pose X_PBi = Pose::Identity();
    X_PBi.linear() = V;
    X_PBi.translation() = mp.p_com;
    X_PB[i] = X_PBi;
    part_names[i] = spec.name;
    for (const auto& piece : spec.pieces)  // the farthest vertex from the centre of mass
      for (const Eigen::Vector2d& v : piece.outline)
        for (double z : {piece.z_min, piece.z_max})
          part_reach_m[i] =
              std::max(part_reach_m[i], (Eigen::Vector3d(v.x(), v.y(), z) - mp.p_com).norm());
    btCompoundShape* c = PrismCompound(spec.pieces, X_PBi.inverse());
    btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, c, ToBt(diag));
    info.m_startWorldTransform = ToBt(layout.X_WP[i] * X_PBi);
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    ConfigureBody(body.get(), spec.friction);
    body->setSpinningFriction(1.0);  // x the pads' mu 2.0: robot_build.cc's finger colliders
    body->setUserIndex(i);
    body->setSleepingThresholds(0.002, 0.02);  // 2 mm/s, ~1 deg/s for 2 s: really at rest
    if (!options.allow_sleep) body->setActivationState(DISABLE_DEACTIVATION);
    parts[i] = body.get();
    world->addRigidBody(body.get());
    bodies.push_back(std::move(body));
  }
}

void World::Impl::ConfigureBody(btCollisionObject* o, double friction) {
  o->setFriction(friction);
  o->setRestitution(0.0);
  o->setRollingFriction(0.0);
  o->setSpinningFriction(0.0);
  // Friction anchors between the parts, the table and the box only with part_friction_anchors
  // (a pair has them when either body asks; the robot's links always ask, robot_build.cc). Each
  // anchored point's drift correction (friction_erp) pulls its body back to where that point
  // first touched, and a resting part's points, first touched at different moments, disagree:
  // every replaced point kicks the part to 0.03-0.07 rad/s, so No.3 and No.4 never stay under the
  // sleeping threshold for 2 s in their pockets (world_test).
  if (options.friction_anchors && options.part_friction_anchors)
    o->setCollisionFlags(o->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
}

// Pieces in P, shape frame S.
btCompoundShape* World::Impl::PrismCompound(const std::vector<geometry::ConvexPrism>& pieces,
                                            const Pose& X_SP) {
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

btRigidBody* World::Impl::AddStatic(btCollisionShape* shape, const Pose& X_WS, double friction,
                                    int tag) {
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

}  // namespace kittwin::physics
