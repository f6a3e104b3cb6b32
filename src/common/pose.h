// Pose helpers. Poses are Eigen::Isometry3d named for their frames: X_WC is the pose of frame C
// in frame W; p_WB a position. Units SI (m, rad). Row-major 16-number form is what JSON files use.
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace kittwin {

using Pose = Eigen::Isometry3d;

/// Pose from translation (m) and roll-pitch-yaw (rad), R = Rz(yaw) Ry(pitch) Rx(roll).
Pose PoseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);

/// Roll, pitch, yaw (rad) of a rotation, inverse of PoseFromXyzRpy's convention.
Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R);

/// The 4x4 matrix as 16 numbers, row-major.
std::array<double, 16> ToRowMajor(const Pose& X);
Pose FromRowMajor(const std::array<double, 16>& m);

/// Yaw (rad, in [-pi, pi]) of a rotation about W z: the angle of its x axis in the xy plane,
/// atan2(R(1,0), R(0,0)). The one definition the task, the scene and the scoring use.
double Yaw(const Eigen::Matrix3d& R);
double Yaw(const Pose& X);

/// Rotation angle (rad) between two rotations.
double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace kittwin
