// What the kitting task knows about its cell, as a real integrator would write it down: robot
// mount, table, the coarse areas where parts and the box lie, camera views and mounts, and the
// stage parameters. Plain data filled by the app from the scene file; never part meshes or true
// poses (the task must not see ground truth). Metres, radians, frame W (the UR10 base, z up).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "common/depth_frame.h"
#include "common/params.h"
#include "common/pose.h"

namespace kittwin::task {

/// An axis-aligned region of the table in W (x, y).
struct AreaXY {
  Eigen::Vector2d min_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d max_xy = Eigen::Vector2d::Zero();
  Eigen::Vector2d center() const { return 0.5 * (min_xy + max_xy); }
  Eigen::Vector2d size() const { return max_xy - min_xy; }
};

struct CellDescription {
  Pose X_WR = Pose::Identity();                  // robot base in W
  Eigen::Vector3d table_size_m = Eigen::Vector3d::Zero();
  Pose X_WT = Pose::Identity();                  // centre of the table's top face
  AreaXY parts_area, box_area;
  std::map<std::string, Pose> views;             // named camera poses X_WC (optional)
  Pose X_FC = Pose::Identity();                  // camera in the flange frame (hand-eye)
  // The real cell's motion caps (0 / unset = none), so that a plan is one the real backend takes:
  // joint and flange speeds as planned (the arm's time_scale already applied), and a box the
  // flange origin stays in (robot base frame, m).
  double max_joint_speed_rad_s = 0;
  double max_flange_speed_m_s = 0;
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> flange_box_B;
  Pose X_FT = Pose::Identity();                  // tool point in the flange frame
  CameraIntrinsics K;
  double expected_gap_m = 0.00225;               // clearance per side the box is made with
  std::filesystem::path arm_urdf, gripper_urdf;  // for the planner's collision model
  ParamSet vision, strategy, planning;

  double table_top_z() const { return X_WT.translation().z(); }
};

}  // namespace kittwin::task
