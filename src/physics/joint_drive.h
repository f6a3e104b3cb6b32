// A joint's drive and limits: Bullet's implicit servo (btMultiBodyJointMotor) that remembers its
// aim, so the world can move the joint by the servo's law in closed form while the robot touches
// nothing (World::Step's free motion), and limits whose rows the solver gets only near a bound.
// Radians (metres for a prismatic joint), seconds; no throws.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

namespace kittwin::physics {

/// A joint's limits, whose rows the solver gets only near a bound: within what the joint can
/// travel in two steps at its speed, plus 0.01 rad. Far from both, each row's impulse is zero.
class JointLimit : public btMultiBodyJointLimitConstraint {
 public:
  using btMultiBodyJointLimitConstraint::btMultiBodyJointLimitConstraint;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
};

class JointDrive : public btMultiBodyJointMotor {
 public:
  JointDrive(btMultiBody* body, int link, double max_impulse)
      : btMultiBodyJointMotor(body, link, 0, 0.0, max_impulse) {}

  /// The servo seeks qd_target + ... as World::SetJointMotor states; max_impulse = torque x step.
  void Aim(double q_target, double qd_target, double kp, double kd, double max_impulse);
  /// The joint's velocity after one step of `step_s` from (q, qd) when nothing resists it: the
  /// velocity the solver's converged servo row gives, kp (q_target - q) / step + qd +
  /// kd (qd_target - qd). Gravity and the links' coupling are what the servo's torque absorbs.
  double FreeVelocity(double q, double qd, double step_s) const;

 /// While false the drive adds no solver row (the world moves the joint itself).
  void SetSolved(bool solved) { solved_ = solved; }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (solved_) btMultiBodyJointMotor::createConstraintRows(rows, data, info);
  }

 private:
  double q_target_ = 0.0, qd_target_ = 0.0, kp_ = 0.2, kd_ = 1.0;
  bool solved_ = true;
};

}  // namespace kittwin::physics
