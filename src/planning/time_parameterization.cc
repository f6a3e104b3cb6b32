#include "planning/time_parameterization.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace kittwin::planning {

using robot::JointVector;

TimingParams TimingParams::FromParams(const ParamSet& p) {
  TimingParams o;
  o.max_velocity = JointVector::Constant(p.Double("max_joint_velocity", 1.05, 1e-3, 3.15));
  o.max_acceleration = JointVector::Constant(p.Double("max_joint_acceleration", 1.4, 1e-3, 40.0));
  o.sample_dt_s = p.Double("sample_dt", o.sample_dt_s, 1e-4, 0.1);
  o.corner_tolerance_rad = p.Double("corner_tolerance", o.corner_tolerance_rad, 0.0, 3.2);
  return o;
}

namespace {

// The largest flange distance per joint-space arc length along the section (sampled every 5 mrad
// of arc: the chord of so short a step is the arc to well under a per mille).
double MaxFlangeRatio(const std::vector<JointVector>& pts, const TimingParams& prm) {
  double worst = 0;
  for (size_t k = 0; k + 1 < pts.size(); ++k) {
    const double len = (pts[k + 1] - pts[k]).norm();
    const int m = std::max(1, static_cast<int>(std::ceil(len / 0.005)));
    Eigen::Vector3d p = prm.flange_position(pts[k]);
    for (int i = 1; i <= m; ++i) {
      const Eigen::Vector3d p1 = prm.flange_position(pts[k] + (pts[k + 1] - pts[k]) * i / m);
      worst = std::max(worst, (p1 - p).norm() / (len / m));
      p = p1;
    }
  }
  return worst;
}

// One section: waypoints joined by straight segments, at rest at both ends.
void AppendSection(const std::vector<JointVector>& pts, const TimingParams& prm,
                   robot::JointTrajectory* traj) {
  const size_t n = pts.size();
  std::vector<double> cum(n, 0.0);
  std::vector<JointVector> dir(n - 1);
  double vmax = 1e300, amax = 1e300;
  for (size_t k = 0; k + 1 < n; ++k) {
    const JointVector d = pts[k + 1] - pts[k];
    const double len = d.norm();
    cum[k + 1] = cum[k] + len;
    dir[k] = d / len;
    for (int j = 0; j < 6; ++j) {
      const double u = std::abs(dir[k][j]);
      if (u > 1e-12) {
        vmax = std::min(vmax, prm.max_velocity[j] / u);
        amax = std::min(amax, prm.max_acceleration[j] / u);
      }
    }
  }
  // At an interior waypoint the velocity turns by the corner angle. The polyline stands for the
  // smooth curve it samples (a Cartesian line in joint space), whose curvature there is about
  // turn / length: sections with corners keep 20% of the acceleration for the centripetal part,
  // speed^2 * turn / length <= 0.2 a_min, and change speed with 80% of the bound.
  if (n > 2) {
    amax *= 0.8;
    const double a_min = prm.max_acceleration.minCoeff();
    for (size_t k = 1; k + 1 < n; ++k) {
      const double turn = std::acos(std::clamp(dir[k - 1].dot(dir[k]), -1.0, 1.0));
      const double len = std::min(cum[k] - cum[k - 1], cum[k + 1] - cum[k]);
      if (turn > 1e-12) vmax = std::min(vmax, std::sqrt(0.2 * a_min * len / turn));
    }
  }
  if (prm.max_flange_speed_m_s > 0 && prm.flange_position) {
    const double ratio = MaxFlangeRatio(pts, prm);
    if (ratio > 1e-12) vmax = std::min(vmax, prm.max_flange_speed_m_s / ratio);
  }
  const double S = cum.back();
  // Trapezoid (or triangle) in arc length s.
  double v = vmax;
  double ta = v / amax;
  double sa = 0.5 * amax * ta * ta;
  if (2 * sa > S) {
    v = std::sqrt(S * amax);
    ta = v / amax;
    sa = 0.5 * S;
  }
  const double tc = (S - 2 * sa) / v;
  const double T = 2 * ta + tc;
  auto profile = [&](double t, double* s, double* sd) {
    if (t <= ta) {
      *s = 0.5 * amax * t * t;
      *sd = amax * t;
    } else if (t <= ta + tc) {
      *s = sa + v * (t - ta);
      *sd = v;
    } else {
      const double r = std::max(0.0, T - t);
      *s = S - 0.5 * amax * r * r;
      *sd = amax * r;
    }
  };
  const double t0 = traj->empty() ? 0.0 : traj->t_s.back();
  const bool skip_first = !traj->empty();
  const int steps = static_cast<int>(std::floor(T / prm.sample_dt_s));
  size_t seg = 0;
  for (int i = skip_first ? 1 : 0; i <= steps + 1; ++i) {
    double t = std::min(i * prm.sample_dt_s, T);
    if (i == steps + 1) {
      if (T - steps * prm.sample_dt_s < 1e-9 * std::max(1.0, T)) break;  // already at T
      t = T;
    }
    double s, sd;
    profile(t, &s, &sd);
    s = std::clamp(s, 0.0, S);
    while (seg + 2 < n && s > cum[seg + 1]) ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double f = std::clamp((s - cum[seg]) / len, 0.0, 1.0);
    JointVector q = pts[seg] + f * (pts[seg + 1] - pts[seg]);
    JointVector qd = dir[seg] * sd;
    if (t == T) {
      q = pts.back();
      qd.setZero();
    }
    traj->t_s.push_back(t0 + t);
    traj->q.push_back(q);
    traj->qd.push_back(qd);
  }
}

}  // namespace

robot::JointTrajectory TimeParameterize(const std::vector<JointVector>& path_in,
                                        const TimingParams& prm) {
  KITTWIN_DEMAND(prm.sample_dt_s > 0.0);
  KITTWIN_DEMAND(prm.max_velocity.minCoeff() > 0.0 && prm.max_acceleration.minCoeff() > 0.0);
  robot::JointTrajectory traj;
  std::vector<JointVector> path;
  for (const JointVector& q : path_in)
    if (path.empty() || (q - path.back()).norm() > 1e-12) path.push_back(q);
  if (path.empty()) return traj;
  if (path.size() == 1) {
    traj.t_s.push_back(0.0);
    traj.q.push_back(path[0]);
    traj.qd.push_back(JointVector::Zero());
    return traj;
  }
  std::vector<JointVector> section{path[0], path[1]};
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    const JointVector a = (path[k] - path[k - 1]).normalized();
    const JointVector b = (path[k + 1] - path[k]).normalized();
    const double turn = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    if (turn > prm.corner_tolerance_rad) {
      AppendSection(section, prm, &traj);
      section = {path[k]};
    }
    section.push_back(path[k + 1]);
  }
  AppendSection(section, prm, &traj);
  return traj;
}

}  // namespace kittwin::planning
