// Limits the improved strategy derives from what the wrist camera resolves and what its looks
// measured, where a fixed threshold would be sized on one part set: when a part has settled in
// the grasp, and how far it drifts on in the next one. Metres; nothing throws.
#pragma once

#include <Eigen/Core>

namespace kittwin::task {

/// The smallest move two looks tell from none: each centroid is good to about one pixel's
/// footprint `pixel_m` (the range over fx), so their difference to sqrt(2) of it.
double SettledShift(double pixel_m);

/// The fraction of its last move `moved` a part that each grasp still moves is expected to move
/// on by in the next grasp: the ratio of the last two moves (a move that shrinks geometrically),
/// in [0, 1]; 0 when there is no earlier move (`before` zero).
double DriftFraction(const Eigen::Vector2d& moved, const Eigen::Vector2d& before);

}  // namespace kittwin::task
