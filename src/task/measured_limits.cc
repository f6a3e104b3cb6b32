#include "task/measured_limits.h"

#include <algorithm>
#include <cmath>

namespace kittwin::task {

double SettledShift(double pixel_m) { return std::sqrt(2.0) * std::max(0.0, pixel_m); }

double DriftFraction(const Eigen::Vector2d& moved, const Eigen::Vector2d& before) {
  if (before.norm() <= 0) return 0.0;
  return std::clamp(moved.norm() / before.norm(), 0.0, 1.0);
}

}  // namespace kittwin::task
