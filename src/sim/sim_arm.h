// The simulated UR10 behind hw::Arm: follows a timed joint trajectory with the physics world's
// joint motors (an implicit servo to the interpolated reference, torque limited to the data
// sheet's efforts), reports the state as the controller would (X_BF from the DH model of the
// measured joints, double precision). Radians, seconds, base frame B = the robot's mount.
#pragma once

#include "hw/arm.h"
#include "sim/sim_clock.h"
#include "physics/world.h"
#include "robot/ur10_kinematics.h"

namespace kittwin::sim {

struct SimArmOptions {
  double kp = 0.5;                 // position error corrected per step (fraction)
  double kd = 1.0;                 // velocity error corrected per step (fraction)
  double settle_timeout_s = 2.0;   // after the last knot: wait at most this to settle
  /// Settled: the flange within this distance and angle of the last knot's pose (0.02 mm and
  /// 1e-4 rad, i.e. 0.02 mm at a tool point 0.2 m beyond the flange). A joint-space 2e-5 rad
  /// was never reached by the wrist while the fingers squeezed (its steady error is 2-7e-5 rad,
  /// 0.01 mm at the tool), so 1 motion in 15 waited the whole timeout: 12 % of the benchmark's
  /// simulated time. The real cell's control script ends at 0.005 rad per joint.
  double settle_tolerance_m = 2e-5;
  double settle_tolerance_rad = 1e-4;
  double start_tolerance_rad = 0.02;  // the trajectory must start where the arm is
};

class SimArm : public hw::Arm {
 public:
  /// Drives world's arm joints; registers its servo with `clock`. Throws InputError if the world
  /// has no 6-joint arm.
  SimArm(physics::World& world, SimClock& clock, const SimArmOptions& options = {});

  /// Puts the arm at `q` at rest and holds it there (the initial state; not during a grasp).
  void ResetTo(const robot::JointVector& q);
  /// The measured joint positions.
  robot::JointVector JointPositions() const;
  const robot::Ur10Kinematics& kinematics() const { return kin_; }

 protected:
  hw::ArmState DoGetState() override;
  hw::MotionResult DoExecute(const robot::JointTrajectory& trajectory) override;
  void DoStop() override;

 private:
  void Servo(double t);
  physics::World& world_;
  SimClock& clock_;
  SimArmOptions options_;
  robot::Ur10Kinematics kin_;
  std::vector<int> joints_;
  robot::JointVector effort_;
  // The reference being tracked.
  const robot::JointTrajectory* trajectory_ = nullptr;
  double t0_ = 0.0;
  robot::JointVector hold_ = robot::JointVector::Zero();
};

/// The reference of `trajectory` at time t (s from its start): cubic Hermite between knots when
/// velocities are given, else linear; clamped to the ends. `qd` may be null.
robot::JointVector SampleTrajectory(const robot::JointTrajectory& trajectory, double t,
                                    robot::JointVector* qd);

}  // namespace kittwin::sim
