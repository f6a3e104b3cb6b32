// Orientation for grasping (paper 3.2): the principal axis of an outline in the table plane, from
// the second moments of the polygon's area (exact for the polygon, independent of how densely the
// contour is sampled). Near-circular outlines (minor/major eigenvalue ratio above
// max_axis_ratio) report no axis and angle 0, so the arm does not spin for a round part.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "common/params.h"

namespace kittwin::vision {

struct Axis {
  bool has_axis = false;
  double angle_rad = 0;  // of the major axis from W x, in (-pi/2, pi/2]; 0 without an axis
  double ratio = 1;      // minor / major eigenvalue, 0..1
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // area centroid, W xy, m
  double major_m = 0, minor_m = 0;                   // 2 sigma extents along the axes, m
};

class Pca {
 public:
  struct Params {
    double max_axis_ratio = 0.85;
    /// Declared key: pca_max_axis_ratio.
    static Params Read(const ParamSet& p);
  };
  Pca() = default;
  explicit Pca(Params p) : p_(p) {}
  /// Polygon in W xy (m), any orientation; fewer than 3 points gives no axis.
  Axis Compute(const std::vector<Eigen::Vector2d>& polygon_W) const;

 private:
  Params p_;
};

}  // namespace kittwin::vision
