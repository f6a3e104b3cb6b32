// Conversions between Eigen (poses, vectors, rotations) and Bullet in double precision, and the
// principal frame of an inertia tensor, for the physics world's files only (Bullet stays inside
// src/physics). Pure functions: no units change, no throws.
#pragma once

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "common/pose.h"

namespace kittwin::physics {

static_assert(sizeof(btScalar) == sizeof(double), "kittwin needs Bullet in double precision");

inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btMatrix3x3 ToBt(const Eigen::Matrix3d& R) {
  return btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                     R(2, 2));
}
inline btTransform ToBt(const Pose& X) {
  return btTransform(ToBt(Eigen::Matrix3d(X.linear())), ToBt(Eigen::Vector3d(X.translation())));
}

inline Pose ToPose(const btTransform& t) {
  Pose X = Pose::Identity();
  const btMatrix3x3& b = t.getBasis();
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = b[r][c];
  X.linear() = R;
  X.translation() = ToEigen(t.getOrigin());
  return X;
}

inline btQuaternion ToBtQuat(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

/// A rotation whose columns are the principal axes of the symmetric `inertia` (right handed);
/// `diag` gets the principal moments.
inline Eigen::Matrix3d PrincipalFrame(const Eigen::Matrix3d& inertia, Eigen::Vector3d* diag) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (inertia + inertia.transpose()));
  Eigen::Matrix3d V = es.eigenvectors();
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  *diag = es.eigenvalues().cwiseMax(1e-12);
  return V;
}

}  // namespace kittwin::physics
