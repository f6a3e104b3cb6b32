// 2D outlines in metres: an outer ring counter-clockwise, holes clockwise, no repeated last point.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kittwin::geometry {

using Ring = std::vector<Eigen::Vector2d>;

struct Polygon {
  Ring outer;               // counter-clockwise
  std::vector<Ring> holes;  // clockwise
};

}  // namespace kittwin::geometry
