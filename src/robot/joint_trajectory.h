// A timed joint-space trajectory of the 6-axis arm: knots with time (s from start), position
// (rad) and velocity (rad/s). Produced by planning, executed by an hw::Arm.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kittwin::robot {

using JointVector = Eigen::Matrix<double, 6, 1>;

struct JointTrajectory {
  std::vector<double> t_s;
  std::vector<JointVector> q;
  std::vector<JointVector> qd;

  bool empty() const { return t_s.empty(); }
  double duration_s() const { return t_s.empty() ? 0.0 : t_s.back(); }
};

}  // namespace kittwin::robot
