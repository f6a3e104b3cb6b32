#include "robot/urdf_loader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "common/error.h"

namespace kittwin::robot {
namespace {

Pose ToPose(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  X.linear() = q.normalized().toRotationMatrix();
  return X;
}

std::filesystem::path ResolveMesh(const std::string& filename, const std::string& source,
                                  const std::string& link, const std::filesystem::path& base_dir) {
  std::string f = filename;
  if (f.rfind("file://", 0) == 0) f = f.substr(7);
  if (f.rfind("package://", 0) == 0) {
    throw InputError(source + ": link '" + link + "': mesh '" + filename +
                     "' uses package:// (ROS packages are not supported; give a path relative "
                     "to the URDF)");
  }
  std::filesystem::path p(f);
  if (p.is_relative()) p = base_dir / p;
  p = p.lexically_normal();
  if (!std::filesystem::is_regular_file(p)) {
    throw InputError(source + ": link '" + link + "': mesh file '" + p.string() +
                     "' does not exist");
  }
  return p;
}

Geometry ToGeometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                    const std::string& source, const std::string& link,
                    const std::filesystem::path& base_dir) {
  if (!g) throw InputError(source + ": link '" + link + "': a visual or collision has no geometry");
  Geometry out;
  out.X_LG = ToPose(origin);
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto* b = static_cast<const urdf::Box*>(g.get());
      out.type = Geometry::Type::kBox;
      out.box_size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto* c = static_cast<const urdf::Cylinder*>(g.get());
      out.type = Geometry::Type::kCylinder;
      out.radius = c->radius;
      out.length = c->length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto* s = static_cast<const urdf::Sphere*>(g.get());
      out.type = Geometry::Type::kSphere;
      out.radius = s->radius;
      break;
    }
    case urdf::Geometry::MESH: {
      const auto* m = static_cast<const urdf::Mesh*>(g.get());
      out.type = Geometry::Type::kMesh;
      out.mesh = ResolveMesh(m->filename, source, link, base_dir);
      out.mesh_scale = Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z);
      break;
    }
  }
  const bool bad = out.box_size.minCoeff() < 0 || out.radius < 0 || out.length < 0 ||
                   (out.type == Geometry::Type::kBox && out.box_size.minCoeff() <= 0) ||
                   (out.type != Geometry::Type::kBox && out.type != Geometry::Type::kMesh &&
                    out.radius <= 0) ||
                   (out.type == Geometry::Type::kCylinder && out.length <= 0);
  if (bad) throw InputError(source + ": link '" + link + "': geometry with a non-positive size");
  return out;
}

Link ToLink(const urdf::Link& l, const std::string& source, const std::filesystem::path& base_dir) {
  Link out;
  out.name = l.name;
  if (l.inertial) {
    Inertial in;
    in.mass_kg = l.inertial->mass;
    in.X_LI = ToPose(l.inertial->origin);
    const auto& i = *l.inertial;
    in.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
    if (!(in.mass_kg >= 0.0) || !std::isfinite(in.mass_kg)) {
      std::ostringstream ss;
      ss << source << ": link '" << l.name << "': mass " << in.mass_kg << " is not >= 0";
      throw InputError(ss.str());
    }
    out.inertial = in;
  }
  for (const auto& v : l.visual_array)
    if (v) out.visuals.push_back(ToGeometry(v->geometry, v->origin, source, l.name, base_dir));
  for (const auto& c : l.collision_array)
    if (c) out.collisions.push_back(ToGeometry(c->geometry, c->origin, source, l.name, base_dir));
  return out;
}

Joint ToJoint(const urdf::Joint& j, const std::string& source) {
  Joint out;
  out.name = j.name;
  out.parent = j.parent_link_name;
  out.child = j.child_link_name;
  out.X_PJ = ToPose(j.parent_to_joint_origin_transform);
  out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
  const std::string where = source + ": joint '" + j.name + "'";
  switch (j.type) {
    case urdf::Joint::FIXED: out.type = Joint::Type::kFixed; break;
    case urdf::Joint::REVOLUTE: out.type = Joint::Type::kRevolute; break;
    case urdf::Joint::CONTINUOUS: out.type = Joint::Type::kContinuous; break;
    case urdf::Joint::PRISMATIC: out.type = Joint::Type::kPrismatic; break;
    default: throw InputError(where + ": only fixed, revolute, continuous and prismatic joints "
                                      "are supported");
  }
  if (out.type != Joint::Type::kFixed) {
    if (!(out.axis.norm() > 1e-9)) throw InputError(where + ": zero axis");
    out.axis.normalize();
  }
  if (j.limits) {
    out.lower = j.limits->lower;
    out.upper = j.limits->upper;
    out.velocity = j.limits->velocity;
    out.effort = j.limits->effort;
  }
  if (out.type == Joint::Type::kRevolute || out.type == Joint::Type::kPrismatic) {
    if (!j.limits) throw InputError(where + ": needs <limit>");
    if (!(out.lower <= out.upper)) {
      std::ostringstream ss;
      ss << where << ": limit lower " << out.lower << " > upper " << out.upper;
      throw InputError(ss.str());
    }
  }
  if (out.type == Joint::Type::kContinuous) {
    out.lower = -std::numeric_limits<double>::infinity();
    out.upper = std::numeric_limits<double>::infinity();
  }
  if (j.mimic && !j.mimic->joint_name.empty()) {
    out.mimic = Mimic{j.mimic->joint_name, j.mimic->multiplier, j.mimic->offset};
  }
  return out;
}

}  // namespace

RobotModel ParseUrdf(const std::string& xml, const std::string& source,
                     const std::filesystem::path& base_dir) {
  urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(xml);
  if (!m) throw InputError(source + ": not a valid URDF (urdfdom rejected it)");
  urdf::LinkConstSharedPtr root = m->getRoot();
  if (!root) throw InputError(source + ": URDF has no root link");
  RobotModel model;
  model.name = m->getName();
  model.root_link = root->name;
  // Depth-first from the root; children ordered by joint name so the order never depends on
  // pointer values.
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr l = stack.back();
    stack.pop_back();
    model.links.push_back(ToLink(*l, source, base_dir));
    if (l->parent_joint) model.joints.push_back(ToJoint(*l->parent_joint, source));
    std::vector<urdf::LinkConstSharedPtr> kids(l->child_links.begin(), l->child_links.end());
    std::sort(kids.begin(), kids.end(), [](const auto& a, const auto& b) {
      return a->parent_joint->name > b->parent_joint->name;  // reversed: the stack pops first
    });
    for (const auto& k : kids) stack.push_back(k);
  }
  if (model.links.size() != m->links_.size()) {
    throw InputError(source + ": URDF links are not one tree (some are unreachable from '" +
                     model.root_link + "')");
  }
  for (const Joint& j : model.joints) {
    if (j.mimic && !model.FindJoint(j.mimic->joint)) {
      throw InputError(source + ": joint '" + j.name + "' mimics unknown joint '" +
                       j.mimic->joint + "'");
    }
  }
  return model;
}

RobotModel LoadUrdf(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (ss.str().empty()) throw InputError(path.string() + ": URDF file is empty");
  return ParseUrdf(ss.str(), path.string(), std::filesystem::absolute(path).parent_path());
}

}  // namespace kittwin::robot
