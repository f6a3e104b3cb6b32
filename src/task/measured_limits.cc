#include "task/measured_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kittwin::task {

double SettledShift(double pixel_m) { return std::sqrt(2.0) * std::max(0.0, pixel_m); }

double DriftFraction(const Eigen::Vector2d& moved, const Eigen::Vector2d& before) {
  if (before.norm() <= 0) return 0.0;
  return std::clamp(moved.norm() / before.norm(), 0.0, 1.0);
}

double PlaceShiftTolerance(double expected_gap_m) { return 0.5 * std::max(0.0, expected_gap_m); }

double PlaceTurnTolerance(double shift_m, const std::vector<Eigen::Vector2d>& outline,
                          const Eigen::Vector2d& centroid) {
  double reach = 0.0;
  for (const Eigen::Vector2d& q : outline) reach = std::max(reach, (q - centroid).norm());
  if (reach <= 0) return std::numeric_limits<double>::infinity();
  return std::atan2(std::max(0.0, shift_m), reach);
}

}  // namespace kittwin::task
