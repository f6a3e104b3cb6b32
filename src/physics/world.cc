#include "physics/world.h"

// physics::World after it is built (world_build.cc): stepping, the truth queries, the visual
// bodies and the robot's joints and links. The contact queries are in world_contacts.cc.
#include <cmath>

#include "physics/world_impl.h"

namespace kittwin::physics {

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

}  // namespace kittwin::physics
