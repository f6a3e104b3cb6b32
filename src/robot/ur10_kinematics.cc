#include "robot/ur10_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kittwin::robot {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kVerifyTol = 1e-7;      // m and rad: a solution must reproduce the pose
constexpr double kSingularSin5 = 1e-6;  // |sin q5| below this: wrist singular
constexpr double kSingularShoulder = 1e-9;

Eigen::Matrix4d Dh(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d T;
  T << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return T;
}

Eigen::Matrix4d InverseRigid(const Eigen::Matrix4d& T) {
  Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  I.topLeftCorner<3, 3>() = T.topLeftCorner<3, 3>().transpose();
  I.topRightCorner<3, 1>() = -I.topLeftCorner<3, 3>() * T.topRightCorner<3, 1>();
  return I;
}

double WrapPi(double x) {
  x = std::remainder(x, kTwoPi);  // [-pi, pi]
  if (x <= -kPi) x += kTwoPi;
  return x;
}

// The representative theta + 2 pi k within [lo, hi] nearest `target`; NaN if none.
double NearestRepresentative(double theta, double lo, double hi, double target) {
  const double k0 = std::round((target - theta) / kTwoPi);
  double best = std::numeric_limits<double>::quiet_NaN();
  double best_dist = std::numeric_limits<double>::infinity();
  for (int dk = -2; dk <= 2; ++dk) {
    const double c = theta + (k0 + dk) * kTwoPi;
    if (c < lo - 1e-12 || c > hi + 1e-12) continue;
    const double dist = std::abs(c - target);
    if (dist < best_dist) {
      best_dist = dist;
      best = std::clamp(c, lo, hi);
    }
  }
  return best;
}

// acos with arguments a rounding error outside [-1, 1] accepted; NaN when truly outside.
double SafeAcos(double x) {
  if (x > 1.0 + 1e-12 || x < -1.0 - 1e-12) return std::numeric_limits<double>::quiet_NaN();
  return std::acos(std::clamp(x, -1.0, 1.0));
}

}  // namespace

Ur10Kinematics::Ur10Kinematics(const Ur10Limits& limits, const Ur10Dh& dh)
    : limits_(limits), dh_(dh) {}

std::array<Pose, 6> Ur10Kinematics::ForwardAll(const JointVector& q) const {
  std::array<Pose, 6> out;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) {
    T = T * Dh(q[i], dh_.d[i], dh_.a[i], dh_.alpha[i]);
    out[i].matrix() = T;
  }
  return out;
}

Pose Ur10Kinematics::Forward(const JointVector& q) const { return ForwardAll(q)[5]; }

bool Ur10Kinematics::WithinLimits(const JointVector& q) const {
  for (int j = 0; j < 6; ++j)
    if (!(q[j] >= limits_.lower[j] && q[j] <= limits_.upper[j])) return false;
  return true;
}

std::vector<JointVector> Ur10Kinematics::Analytic(const Pose& X_BF) const {
  std::vector<JointVector> out;
  const Eigen::Matrix4d T = X_BF.matrix();
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d p = T.topRightCorner<3, 1>();
  const auto& d = dh_.d;
  const auto& a = dh_.a;
  const auto& al = dh_.alpha;

  // q1: the wrist centre (frame 5 origin) must lie d4 off the base axis.
  const Eigen::Vector3d p05 = p - d[5] * R.col(2);
  const double r = std::hypot(p05.x(), p05.y());
  if (r < kSingularShoulder) return out;  // shoulder singular: q1 arbitrary
  const double phi = SafeAcos(d[3] / r);
  if (std::isnan(phi)) return out;
  const double psi = std::atan2(p05.y(), p05.x());
  for (double sign1 : {1.0, -1.0}) {
    const double q1 = psi + sign1 * phi + kPi / 2.0;
    const double s1 = std::sin(q1), c1 = std::cos(q1);
    // q5 from the flange position across the base axis.
    const double acos5 = SafeAcos((p.x() * s1 - p.y() * c1 - d[3]) / d[5]);
    if (std::isnan(acos5)) continue;
    for (double sign5 : {1.0, -1.0}) {
      const double q5 = sign5 * acos5;
      const double s5 = std::sin(q5);
      if (std::abs(s5) < kSingularSin5) continue;  // wrist singular: q6 arbitrary
      // q6 from the base axes seen in the flange frame (rows of R).
      const double sg = s5 > 0 ? 1.0 : -1.0;
      const double q6 = std::atan2(sg * (-R(0, 1) * s1 + R(1, 1) * c1),
                                   sg * (R(0, 0) * s1 - R(1, 0) * c1));
      // q2, q3, q4: a planar 3R chain in frame 1.
      const Eigen::Matrix4d T01 = Dh(q1, d[0], a[0], al[0]);
      const Eigen::Matrix4d T45 = Dh(q5, d[4], a[4], al[4]);
      const Eigen::Matrix4d T56 = Dh(q6, d[5], a[5], al[5]);
      const Eigen::Matrix4d T14 = InverseRigid(T01) * T * InverseRigid(T45 * T56);
      const Eigen::Vector4d P13h = T14 * Eigen::Vector4d(0.0, -d[3], 0.0, 1.0);
      const Eigen::Vector3d P13 = P13h.head<3>();
      const double L = P13.norm();
      const double acos3 = SafeAcos((L * L - a[1] * a[1] - a[2] * a[2]) / (2.0 * a[1] * a[2]));
      if (std::isnan(acos3) || L < 1e-12) continue;
      for (double sign3 : {1.0, -1.0}) {
        const double q3 = sign3 * acos3;
        const double as = std::clamp(a[2] * std::sin(q3) / L, -1.0, 1.0);
        const double q2 = -std::atan2(P13.y(), -P13.x()) + std::asin(as);
        const Eigen::Matrix4d T13 = Dh(q2, d[1], a[1], al[1]) * Dh(q3, d[2], a[2], al[2]);
        const Eigen::Matrix4d T34 = InverseRigid(T13) * T14;
        const double q4 = std::atan2(T34(1, 0), T34(0, 0));
        JointVector q;
        q << WrapPi(q1), WrapPi(q2), WrapPi(q3), WrapPi(q4), WrapPi(q5), WrapPi(q6);
        out.push_back(q);
      }
    }
  }
  return out;
}

std::vector<JointVector> Ur10Kinematics::InverseAll(const Pose& X_BF) const {
  std::vector<JointVector> out;
  if (!X_BF.matrix().allFinite()) return out;
  for (const JointVector& raw : Analytic(X_BF)) {
    // Verify: a solution that does not reproduce the pose (near-degenerate branches) is dropped.
    const Pose X = Forward(raw);
    if ((X.translation() - X_BF.translation()).norm() > kVerifyTol ||
        AngleBetween(X.linear(), X_BF.linear()) > kVerifyTol)
      continue;
    JointVector q;
    bool ok = true;
    for (int j = 0; j < 6 && ok; ++j) {
      q[j] = NearestRepresentative(raw[j], limits_.lower[j], limits_.upper[j], 0.0);
      ok = !std::isnan(q[j]);
    }
    if (!ok) continue;
    bool duplicate = false;
    for (const JointVector& o : out)
      if ((o - q).cwiseAbs().maxCoeff() < 1e-9) duplicate = true;
    if (!duplicate) out.push_back(q);
  }
  return out;
}

std::optional<JointVector> Ur10Kinematics::InverseNearest(const Pose& X_BF,
                                                          const JointVector& q_near) const {
  std::optional<JointVector> best;
  double best_dist = std::numeric_limits<double>::infinity();
  for (const JointVector& s : InverseAll(X_BF)) {
    JointVector q;
    bool ok = true;
    for (int j = 0; j < 6 && ok; ++j) {
      q[j] = NearestRepresentative(s[j], limits_.lower[j], limits_.upper[j], q_near[j]);
      ok = !std::isnan(q[j]);
    }
    if (!ok) continue;
    const double dist = (q - q_near).squaredNorm();
    if (dist < best_dist) {
      best_dist = dist;
      best = q;
    }
  }
  return best;
}

Pose DefaultCameraMount() {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.095, 0.035);
  return X;
}

}  // namespace kittwin::robot
