// The pose arithmetic of the kitting strategy, free of hardware: flange poses that put the camera
// or the tool point above a point looking/approaching straight down, the grasp yaw across a
// principal axis, the carried offset of a part between the grasping and the placing pose (the
// paper's "axis swap", for any pair of yaws), yaw wrapping and widths. Metres, radians, W. (Hulls
// and grown outlines are geometry/polygon_ops.h's.)
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "common/pose.h"

namespace kittwin::task {

/// Rotation of a flange pointing straight down (F z = -W z) with F x at `yaw` from W x.
Eigen::Matrix3d DownRotation(double yaw);

/// The flange pose whose camera (mounted at X_FC) is at p_WC with the flange at DownRotation(yaw).
Pose FlangeForCamera(const Eigen::Vector3d& p_WC, double yaw, const Pose& X_FC);

/// The flange pose whose tool point (mounted at X_FT) is at p_WT, flange at DownRotation(yaw).
Pose FlangeForTool(const Eigen::Vector3d& p_WT, double yaw, const Pose& X_FT);

/// `angle` + k * period nearest `reference`.
double WrapNear(double angle, double reference, double period);

/// Flange yaw that closes the fingers (along flange `closing_axis`, "x" or "y") across the
/// principal axis at `principal_rad`, the representative (mod pi) nearest `near_yaw`. Without an
/// axis (a round part), `near_yaw`.
double GraspYaw(std::optional<double> principal_rad, const std::string& closing_axis,
                double near_yaw);

/// Where the part's centroid sits relative to the tool point at the placing yaw, given its offset
/// at the grasping yaw: the offset turns with the tool, Rz(yaw_place - yaw_grasp) * offset. With a
/// -90 degree turn this is the paper's axis swap (x offset corrects along y and y along -x).
Eigen::Vector2d CarriedOffset(const Eigen::Vector2d& offset_at_grasp_W, double yaw_grasp,
                              double yaw_place);

/// Extent of `outline` across the axis at `axis_rad` (along its normal, the direction the fingers
/// close in a grasp across the axis); 0 for an empty outline.
double WidthAcross(const std::vector<Eigen::Vector2d>& outline, double axis_rad);

}  // namespace kittwin::task
