#include "vision/pca.h"

#include <cmath>

#include "geometry/polygon_ops.h"

namespace kittwin::vision {

Pca::Params Pca::Params::Read(const ParamSet& s) {
  Params p;
  p.max_axis_ratio = s.Double("pca_max_axis_ratio", p.max_axis_ratio, 0.0, 1.0);
  return p;
}

Axis Pca::Compute(const std::vector<Eigen::Vector2d>& poly) const {
  Axis a;
  const size_t n = poly.size();
  if (n < 3) return a;
  // Area moments relative to the first vertex for precision.
  const Eigen::Vector2d o = poly[0];
  const geometry::AreaMoments m = geometry::RingMoments(poly, o);
  if (std::abs(m.m00) < 1e-15) return a;
  const double m00 = m.m00, m10 = m.m10, m01 = m.m01, m20 = m.m20, m02 = m.m02, m11 = m.m11;
  const double cx = m10 / m00, cy = m01 / m00;
  const double mu20 = m20 / m00 - cx * cx, mu02 = m02 / m00 - cy * cy,
               mu11 = m11 / m00 - cx * cy;
  a.centre = o + Eigen::Vector2d(cx, cy);
  const double mean = 0.5 * (mu20 + mu02);
  const double d = std::sqrt(0.25 * (mu20 - mu02) * (mu20 - mu02) + mu11 * mu11);
  const double l1 = mean + d, l2 = std::max(0.0, mean - d);
  a.ratio = l1 > 0 ? l2 / l1 : 1;
  a.major_m = 2 * std::sqrt(l1);
  a.minor_m = 2 * std::sqrt(l2);
  a.has_axis = a.ratio < p_.max_axis_ratio;
  if (a.has_axis) {
    double ang = 0.5 * std::atan2(2 * mu11, mu20 - mu02);
    if (ang <= -M_PI / 2) ang += M_PI;
    if (ang > M_PI / 2) ang -= M_PI;
    a.angle_rad = ang;
  }
  return a;
}

}  // namespace kittwin::vision
