// UR10 (CB3) kinematics from the published DH table, in double precision: forward kinematics of
// the flange F in the base frame B (= world W when the robot stands at the origin) and the
// analytic inverse (Hawkins 2013: up to 8 solutions). Radians, metres. Frames: B = DH frame 0
// (z up), F = DH frame 6 (z out of the flange). Tool point T and camera C are fixed in F: the
// helpers take X_FT / X_FC. Singular (wrist, shoulder) or unreachable poses yield no solution.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "common/pose.h"
#include "robot/joint_trajectory.h"

namespace kittwin::robot {

/// The UR10's DH parameters (m, rad) as published by Universal Robots.
struct Ur10Dh {
  std::array<double, 6> d{0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922};
  std::array<double, 6> a{0.0, -0.612, -0.5723, 0.0, 0.0, 0.0};
  std::array<double, 6> alpha{1.5707963267948966, 0.0, 0.0, 1.5707963267948966,
                              -1.5707963267948966, 0.0};
};

/// Joint position limits (rad). Data sheet: +-360 deg, elbow +-180 deg.
struct Ur10Limits {
  JointVector lower = (JointVector() << -2, -2, -1, -2, -2, -2).finished() * 3.141592653589793;
  JointVector upper = (JointVector() << 2, 2, 1, 2, 2, 2).finished() * 3.141592653589793;
  /// Data sheet joint speed limits (rad/s): 120 deg/s base and shoulder, 180 deg/s others.
  JointVector velocity = (JointVector() << 120, 120, 180, 180, 180, 180).finished() *
                         (3.141592653589793 / 180.0);
  /// Data sheet efforts (N m).
  JointVector effort = (JointVector() << 330, 330, 150, 56, 56, 56).finished();
};

class Ur10Kinematics {
 public:
  explicit Ur10Kinematics(const Ur10Limits& limits = Ur10Limits(), const Ur10Dh& dh = Ur10Dh());

  const Ur10Limits& limits() const { return limits_; }
  const Ur10Dh& dh() const { return dh_; }

  /// X_BF: the flange in the base frame.
  Pose Forward(const JointVector& q) const;
  /// X_B<i> of DH frames 1..6 (frame 6 = flange).
  std::array<Pose, 6> ForwardAll(const JointVector& q) const;

  /// All distinct solutions (up to 8) whose forward kinematics reproduces X_BF within 1e-9 m and
  /// rad, each joint wrapped into the limits (the representative of theta + 2 pi k nearest 0);
  /// solutions with a joint that fits no representative are dropped. Empty when X_BF is
  /// unreachable or the wrist (sin q5 ~ 0) or shoulder is singular.
  std::vector<JointVector> InverseAll(const Pose& X_BF) const;

  /// The solution nearest q_near (Euclidean in joint space; each joint takes the representative
  /// theta + 2 pi k within limits nearest q_near), or nullopt when there is none.
  std::optional<JointVector> InverseNearest(const Pose& X_BF, const JointVector& q_near) const;

  /// Tool-point (X_BT) and camera (X_BC) versions: X_BF = X_BT * X_FT^-1.
  Pose ForwardTool(const JointVector& q, const Pose& X_FT) const { return Forward(q) * X_FT; }
  std::vector<JointVector> InverseAllTool(const Pose& X_BT, const Pose& X_FT) const {
    return InverseAll(X_BT * X_FT.inverse());
  }
  std::optional<JointVector> InverseNearestTool(const Pose& X_BT, const Pose& X_FT,
                                                const JointVector& q_near) const {
    return InverseNearest(X_BT * X_FT.inverse(), q_near);
  }

  /// True when every joint is within limits.
  bool WithinLimits(const JointVector& q) const;

 private:
  // Raw analytic solutions with angles in (-pi, pi], before limit handling and verification.
  std::vector<JointVector> Analytic(const Pose& X_BF) const;
  Ur10Limits limits_;
  Ur10Dh dh_;
};

/// The default camera mount X_FC (CONTRACTS.md): translation (0, 0.095, 0.035) m, identity.
Pose DefaultCameraMount();

}  // namespace kittwin::robot
