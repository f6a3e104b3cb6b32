#include "sim/sim_arm.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/pose.h"

namespace kittwin::sim {

robot::JointVector SampleTrajectory(const robot::JointTrajectory& tr, double t,
                                    robot::JointVector* qd) {
  const size_t n = tr.t_s.size();
  if (t <= tr.t_s.front() || n == 1) {
    if (qd) *qd = robot::JointVector::Zero();
    return tr.q.front();
  }
  if (t >= tr.t_s.back()) {
    if (qd) *qd = robot::JointVector::Zero();
    return tr.q.back();
  }
  const size_t k = std::upper_bound(tr.t_s.begin(), tr.t_s.end(), t) - tr.t_s.begin();
  const size_t i = k - 1;
  const double h = tr.t_s[k] - tr.t_s[i], s = (t - tr.t_s[i]) / h;
  const robot::JointVector& q0 = tr.q[i];
  const robot::JointVector& q1 = tr.q[k];
  if (tr.qd.empty()) {
    if (qd) *qd = (q1 - q0) / h;
    return q0 + s * (q1 - q0);
  }
  const robot::JointVector& v0 = tr.qd[i];
  const robot::JointVector& v1 = tr.qd[k];
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  if (qd) {
    const double d00 = (6 * s2 - 6 * s) / h, d10 = 3 * s2 - 4 * s + 1, d01 = (-6 * s2 + 6 * s) / h,
                 d11 = 3 * s2 - 2 * s;
    *qd = d00 * q0 + d10 * v0 + d01 * q1 + d11 * v1;
  }
  return h00 * q0 + h10 * h * v0 + h01 * q1 + h11 * h * v1;
}

SimArm::SimArm(physics::World& world, SimClock& clock, const SimArmOptions& options)
    : world_(world), clock_(clock), options_(options), joints_(world.arm_joints()) {
  if (joints_.size() != 6)
    throw InputError("src/sim: the arm has " + std::to_string(joints_.size()) +
                     " movable joints, the UR10 needs 6");
  for (int i = 0; i < 6; ++i) {
    const double e = world_.joint(joints_[i]).effort;
    effort_[i] = e > 0 ? e : kin_.limits().effort[i];
  }
  hold_ = JointPositions();
  clock_.AddController([this](double t) { Servo(t); });
}

robot::JointVector SimArm::JointPositions() const {
  robot::JointVector q;
  for (int i = 0; i < 6; ++i) q[i] = world_.JointPosition(joints_[i]);
  return q;
}

void SimArm::ResetTo(const robot::JointVector& q) {
  for (int i = 0; i < 6; ++i) world_.ResetJointPosition(joints_[i], q[i]);
  trajectory_ = nullptr;
  hold_ = q;
}

void SimArm::Servo(double t) {
  robot::JointVector q = hold_, qd = robot::JointVector::Zero();
  if (trajectory_) {
    // The servo seeks qd + kp (q - q_now) / dt over the step: the position term aims at the
    // reference now and the velocity term carries it along to the reference at t + dt.
    const double dt = clock_.step_s();
    q = SampleTrajectory(*trajectory_, t - t0_, nullptr);
    qd = (SampleTrajectory(*trajectory_, t + dt - t0_, nullptr) - q) / dt;
  }
  for (int i = 0; i < 6; ++i)
    world_.SetJointMotor(joints_[i], q[i], qd[i], options_.kp, options_.kd, effort_[i]);
}

hw::ArmState SimArm::DoGetState() {
  hw::ArmState s;
  s.q = JointPositions();
  for (int i = 0; i < 6; ++i) s.qd[i] = world_.JointVelocity(joints_[i]);
  s.X_BF = kin_.Forward(s.q);
  s.ready = true;
  return s;
}

hw::MotionResult SimArm::DoExecute(const robot::JointTrajectory& trajectory) {
  const robot::JointVector q_now = JointPositions();
  if ((trajectory.q.front() - q_now).cwiseAbs().maxCoeff() > options_.start_tolerance_rad)
    return {hw::MotionStatus::kRejected, "trajectory does not start at the current configuration"};
  for (const auto& q : trajectory.q)
    if (!kin_.WithinLimits(q)) return {hw::MotionStatus::kRejected, "trajectory leaves the joint limits"};
  for (const auto& qd : trajectory.qd)
    for (int i = 0; i < 6; ++i)
      if (std::abs(qd[i]) > kin_.limits().velocity[i] * 1.001)
        return {hw::MotionStatus::kRejected, "trajectory exceeds the joint speed limits"};
  trajectory_ = &trajectory;
  t0_ = clock_.Now() - trajectory.t_s.front();
  clock_.Sleep(trajectory.duration_s() - trajectory.t_s.front());
  hold_ = trajectory.q.back();
  trajectory_ = nullptr;
  const Pose X_BF_goal = kin_.Forward(hold_);
  const double deadline = clock_.Now() + options_.settle_timeout_s;
  while (clock_.Now() < deadline) {
    const Pose X_BF = kin_.Forward(JointPositions());
    if ((X_BF.translation() - X_BF_goal.translation()).norm() < options_.settle_tolerance_m &&
        AngleBetween(X_BF.linear(), X_BF_goal.linear()) < options_.settle_tolerance_rad)
      break;
    clock_.Step();
  }
  return {hw::MotionStatus::kDone, ""};
}

void SimArm::DoStop() {
  trajectory_ = nullptr;
  hold_ = JointPositions();
}

}  // namespace kittwin::sim
