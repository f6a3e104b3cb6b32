#include "physics/joint_drive.h"

#include <cmath>

namespace kittwin::physics {

void JointDrive::Aim(double q_target, double qd_target, double kp, double kd,
                     double max_impulse) {
  q_target_ = q_target;
  qd_target_ = qd_target;
  kp_ = kp;
  kd_ = kd;
  setPositionTarget(q_target, kp);
  setVelocityTarget(qd_target, kd);
  setMaxAppliedImpulse(max_impulse);
}

// btMultiBodyJointMotor's row (erp 1, no rhs clamp): rhs = kp (q* - q) / dt + qd + kd (qd* - qd).
double JointDrive::FreeVelocity(double q, double qd, double step_s) const {
  return kp_ * (q_target_ - q) / step_s + qd + kd_ * (qd_target_ - qd);
}

void JointLimit::createConstraintRows(btMultiBodyConstraintArray& rows,
                                      btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  const double q = m_bodyA->getJointPos(m_linkA), qd = m_bodyA->getJointVel(m_linkA);
  const double reach = 2.0 * std::abs(qd) * info.m_timeStep + 0.01;
  if (q - getLowerBound() > reach && getUpperBound() - q > reach) return;
  btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
}

}  // namespace kittwin::physics
