#include "physics/world.h"

// physics::World after it is built (world_build.cc): stepping, the truth queries, the visual
// bodies and the robot's joints and links. The contact queries are in world_contacts.cc.
#include <algorithm>
#include <cmath>

#include "physics/world_impl.h"

namespace kittwin::physics {

void World::Step() {
  Impl& I = *impl_;
  if (I.mb && I.options.free_motion) {  // MoveRobotFreely starts from here
    I.q_before.resize(I.dof_link.size());
    I.qd_before.resize(I.dof_link.size());
    for (size_t j = 0; j < I.dof_link.size(); ++j) {
      const int link = I.links[I.dof_link[j]].mb_link;
      I.q_before[j] = I.mb->getJointPos(link);
      I.qd_before[j] = I.mb->getJointVel(link);
    }
  }
  I.robot_free = false;
  I.world->stepSimulation(I.options.step_s, 0, I.options.step_s);
  if (I.robot_free) I.MoveRobotFreely();
  I.UpdateKinematics();
  ++I.steps;
  I.WatchSpeeds();
}

// A robot link and a body that is not the robot share a manifold with a point: the contact the
// narrow phase found this step, speculative points within the breaking threshold included.
bool World::Impl::RobotTouchesAnything() const {
  btDispatcher& d = *world->getDispatcher();
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    if (pm->getNumContacts() == 0) continue;
    if ((RobotLinkOf(pm->getBody0()) >= 0) != (RobotLinkOf(pm->getBody1()) >= 0)) return true;
  }
  return false;
}

// Called between the narrow phase and the solver. A robot that touches nothing has no row but
// its drives' and its limits', and the drives' law solves those exactly: the drives leave the
// solver. The limits stay (JointLimit: rows only near a bound): taken out of free steps as well,
// they changed the grasp tests' carry slip from under 1 to 1.6-5.8 degrees.
void World::Impl::DecideFreeMotion() {
  if (!mb) return;
  robot_free = options.free_motion && !RobotTouchesAnything();
  for (auto& m : motors) m->SetSolved(!robot_free);
  if (robot_free) ++free_steps;
}

// Each joint at the velocity its drive's converged row would give, from the state at the start
// of the step, and at its position after the step (semi-implicit Euler, as Bullet integrates),
// held inside its limits: the solved step's result while nothing resists the robot.
void World::Impl::MoveRobotFreely() {
  const double dt = options.step_s;
  for (size_t j = 0; j < dof_link.size(); ++j) {
    const RobotLink& l = links[dof_link[j]];
    double qd = motors[j]->FreeVelocity(q_before[j], qd_before[j], dt);
    double q = q_before[j] + qd * dt;
    if (const JointLimit* lim = dof_limit[j]) {
      const double lo = lim->getLowerBound(), hi = lim->getUpperBound();
      if (q < lo || q > hi) {
        q = std::clamp(q, lo, hi);
        qd = 0.0;
      }
    }
    mb->setJointPos(l.mb_link, q);
    mb->setJointVel(l.mb_link, qd);
    motors[j]->SetSolved(true);
  }
}

void World::StepFor(double duration_s) {
  const int64_t n = static_cast<int64_t>(std::ceil(duration_s / impl_->options.step_s - 1e-9));
  for (int64_t i = 0; i < n; ++i) Step();
}

double World::time_s() const { return impl_->steps * impl_->options.step_s; }
int64_t World::step_count() const { return impl_->steps; }
int64_t World::free_motion_steps() const { return impl_->free_steps; }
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
  impl_->motors.at(j)->Aim(q_target, qd_target, kp, kd, max_effort_nm * impl_->options.step_s);
}

void World::SetJointLimits(int j, double lower, double upper) {
  JointLimit* lim = impl_->dof_limit.at(j);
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
