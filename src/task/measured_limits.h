// Limits the improved strategy derives from what the wrist camera resolves, what its looks
// measured and how the box is made, where a fixed threshold would be sized on one part set: when
// a part has settled in the grasp, how far it drifts on in the next one, and how far off its
// hole a placed part may be left. Metres and radians; nothing throws.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kittwin::task {

/// The smallest move two looks tell from none: each centroid is good to about one pixel's
/// footprint `pixel_m` (the range over fx), so their difference to sqrt(2) of it.
double SettledShift(double pixel_m);

/// The fraction of its last move `moved` a part that each grasp still moves is expected to move
/// on by in the next grasp: the ratio of the last two moves (a move that shrinks geometrically),
/// in [0, 1]; 0 when there is no earlier move (`before` zero).
double DriftFraction(const Eigen::Vector2d& moved, const Eigen::Vector2d& before);

/// How far off its hole's centroid a placed part that is not seated may be left: half the
/// clearance per side the box is made with (`expected_gap_m`), so that the other half stays for
/// the looks' error and the part still clears the pocket's nearer wall.
double PlaceShiftTolerance(double expected_gap_m);

/// How far a placed part that is not seated may be left turned: the turn that moves the
/// `outline`'s farthest point from `centroid` by `shift_m` (a large part's corners reach the
/// wall at a smaller turn than a small one's). Infinity for an empty outline.
double PlaceTurnTolerance(double shift_m, const std::vector<Eigen::Vector2d>& outline,
                          const Eigen::Vector2d& centroid);

}  // namespace kittwin::task
