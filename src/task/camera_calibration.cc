#include "task/camera_calibration.h"

#include <cmath>

#include "common/log.h"

namespace kittwin::task {
namespace {

// Camera at `eye` looking at `target`; the image's up direction as near `up` as possible.
Pose LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d y = -(up - up.dot(z) * z).normalized();
  Pose X = Pose::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = eye;
  return X;
}

}  // namespace

std::vector<Pose> CalibrationViewPoses(const CalibrationPlan& plan, Rng& rng) {
  std::vector<Pose> out;
  const double spread = 0.25 * std::min(plan.board.cols, plan.board.rows) * plan.board.square_m;
  for (int k = 0; k < plan.poses; ++k) {
    const double azimuth = 2 * M_PI * k / plan.poses + rng.Uniform(-0.3, 0.3);
    const double tilt = plan.tilt_max_rad * rng.Uniform(0.3, 1.0);
    const double h = rng.Uniform(plan.height_min_m, plan.height_max_m);
    const double roll = rng.Uniform(-M_PI / 6, M_PI / 6);
    const Eigen::Vector3d target_P(rng.Uniform(-spread, spread), rng.Uniform(-spread, spread), 0);
    const Eigen::Vector3d eye_P = target_P + Eigen::Vector3d(h * std::tan(tilt) * std::cos(azimuth),
                                                             h * std::tan(tilt) * std::sin(azimuth),
                                                             h);
    // Image up along W x (away from the robot, as the task's views), turned by `roll` about z.
    const Eigen::Vector3d up_W(std::cos(roll), std::sin(roll), 0);
    out.push_back(LookAt(plan.X_WP * eye_P, plan.X_WP * target_P, up_W));
  }
  return out;
}

CalibrationRun RunCalibration(const CalibrationPlan& plan, const CellDescription& cell,
                              hw::Arm& arm, hw::RgbdCamera& camera, hw::Clock* clock,
                              Motion& motion, Rng rng) {
  CalibrationRun run;
  Rng view_rng = rng.Derive("views");
  Rng planner_rng = rng.Derive("planner");
  run.X_WC_planned = CalibrationViewPoses(plan, view_rng);
  motion.SetObstacles({});
  for (size_t k = 0; k < run.X_WC_planned.size(); ++k) {
    const Pose X_WF = run.X_WC_planned[k] * cell.X_FC.inverse();
    const MotionPlan p = motion.PlanTo(arm.GetState().q, X_WF, planner_rng.Next());
    if (!p.ok()) {
      ++run.plan_failures;
      KITTWIN_LOG(kInfo, "calibration view " << k << ": no plan (" << ToString(p.outcome) << ")");
      continue;
    }
    const hw::MotionResult r = arm.Execute(p.trajectory);
    if (!r.ok()) {
      ++run.arm_failures;
      KITTWIN_LOG(kWarn, "calibration view " << k << ": " << hw::ToString(r.status) << ": "
                                             << r.message);
      continue;
    }
    if (clock && plan.settle_s > 0) clock->Sleep(plan.settle_s);
    const DepthFrame frame = camera.Capture();
    const auto corners = vision::FindBoardCorners(frame, plan.board);
    if (!corners) {
      ++run.not_found;
      KITTWIN_LOG(kInfo, "calibration view " << k << ": the whole board is not in the image");
      continue;
    }
    if (run.views.empty()) run.first_frame = frame;
    run.views.push_back({arm.GetState().X_BF, *corners});
    run.used.push_back(static_cast<int>(k));
  }
  run.result = vision::CalibrateBoard(run.views, plan.board, camera.Intrinsics());
  return run;
}

}  // namespace kittwin::task
