#include "vision/pca.h"

#include <cmath>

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
  // Area moments by Green's theorem, relative to the first vertex for precision.
  const Eigen::Vector2d o = poly[0];
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m02 = 0, m11 = 0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p = poly[i] - o, q = poly[(i + 1) % n] - o;
    const double c = p.x() * q.y() - q.x() * p.y();
    m00 += c;
    m10 += c * (p.x() + q.x());
    m01 += c * (p.y() + q.y());
    m20 += c * (p.x() * p.x() + p.x() * q.x() + q.x() * q.x());
    m02 += c * (p.y() * p.y() + p.y() * q.y() + q.y() * q.y());
    m11 += c * (2 * p.x() * p.y() + p.x() * q.y() + q.x() * p.y() + 2 * q.x() * q.y());
  }
  m00 /= 2;
  if (std::abs(m00) < 1e-15) return a;
  m10 /= 6;
  m01 /= 6;
  m20 /= 12;
  m02 /= 12;
  m11 /= 24;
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
