#include "planning/cartesian.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace kittwin::planning {

CartesianParams CartesianParams::FromParams(const ParamSet& p) {
  CartesianParams o;
  o.step_m = p.Double("cartesian_step", o.step_m, 1e-4, 0.1);
  o.step_rad = p.Double("cartesian_rot_step", o.step_rad, 1e-4, 0.5);
  o.max_joint_step_rad = p.Double("cartesian_max_joint_step", o.max_joint_step_rad, 1e-3, 1.0);
  o.check_collisions = p.Bool("cartesian_check", o.check_collisions);
  return o;
}

Pose ToolPose(const CollisionScene& scene, const robot::Ur10Kinematics& kin,
              const robot::JointVector& q, const Pose& X_FT) {
  return scene.X_WR() * kin.Forward(q) * X_FT;
}

CartesianResult PlanCartesian(CollisionScene* scene, const robot::Ur10Kinematics& kin,
                              const robot::JointVector& start, const Pose& X_WT_goal,
                              const Pose& X_FT, const CartesianParams& params) {
  CartesianResult r;
  if (params.check_collisions ? !scene->IsValid(start) : !scene->WithinLimits(start)) {
    r.status = PlanStatus::kInvalidStart;
    r.message = "start state is invalid";
    return r;
  }
  const Pose X_WT0 = ToolPose(*scene, kin, start, X_FT);
  const Eigen::Vector3d p0 = X_WT0.translation(), p1 = X_WT_goal.translation();
  const Eigen::Quaterniond r0(X_WT0.linear()), r1(X_WT_goal.linear());
  const double dist = (p1 - p0).norm();
  const double angle = r0.angularDistance(r1);
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(dist / params.step_m,
                                                                 angle / params.step_rad))));
  const Pose X_RW = scene->X_WR().inverse();
  const Pose X_TF = X_FT.inverse();
  r.path.push_back(start);
  robot::JointVector prev = start;
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    Pose X_WT = Pose::Identity();
    X_WT.linear() = r0.slerp(s, r1).toRotationMatrix();
    X_WT.translation() = p0 + s * (p1 - p0);
    if (i == n) X_WT = X_WT_goal;
    const auto q = kin.InverseNearest(X_RW * X_WT * X_TF, prev);
    std::ostringstream where;
    where << "step " << i << "/" << n << " (" << 100.0 * (i - 1) / n << "% of the line)";
    if (!q) {
      r.status = PlanStatus::kIkFailed;
      r.message = "no inverse kinematics solution at " + where.str();
      return r;
    }
    const double jump = (*q - prev).cwiseAbs().maxCoeff();
    if (jump > params.max_joint_step_rad) {
      std::ostringstream ss;
      ss << "joint jump of " << jump << " rad at " << where.str() << " (singularity or a branch change)";
      r.status = PlanStatus::kIkFailed;
      r.message = ss.str();
      return r;
    }
    robot::JointVector bad;
    if (params.check_collisions &&
        !scene->IsSegmentValid(prev, *q, CollisionScene::kDenseStepRad, &bad)) {
      r.status = PlanStatus::kNoPath;
      r.message = "collision at " + where.str();
      r.colliding = bad;
      return r;
    }
    r.path.push_back(*q);
    r.fraction = s;
    prev = *q;
  }
  r.status = PlanStatus::kSolved;
  return r;
}

}  // namespace kittwin::planning
