#include "physics/joint_drive.h"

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

void JointDrive::createConstraintRows(btMultiBodyConstraintArray& rows,
                                      btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  if (solved_) btMultiBodyJointMotor::createConstraintRows(rows, data, info);
}

}  // namespace kittwin::physics
