// Convex prisms as Bullet collision shapes with the collision margin handled exactly: each hull
// is the prism shrunk inward by the margin on every face, so hull + margin (what GJK sees) is the
// prism itself with edges rounded by the margin. Metres, in the owner's frame. Does not throw.
#pragma once

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "geometry/prism.h"

namespace kittwin::physics {

/// The convex counter-clockwise `ring` offset inward by `d` metres (each edge moved in by d);
/// empty when nothing is left.
geometry::Ring ShrinkConvexRing(const geometry::Ring& ring, double d);

/// A hull shape for `prism` with collision margin `margin_m` (or less where the prism is thinner
/// than two margins: the margin is halved until the shrunk prism keeps a positive size).
std::unique_ptr<btConvexHullShape> MakePrismHull(const geometry::ConvexPrism& prism,
                                                 double margin_m);

/// Mass properties of a solid of uniform density made of the union of `pieces` (disjoint
/// prisms) and total mass `mass_kg`: centre of mass and inertia about it (kg m^2), in the
/// pieces' frame.
struct MassProperties {
  double mass_kg = 0.0;
  double volume_m3 = 0.0;
  Eigen::Vector3d p_com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};
MassProperties PrismMassProperties(const std::vector<geometry::ConvexPrism>& pieces,
                                   double mass_kg);

}  // namespace kittwin::physics
