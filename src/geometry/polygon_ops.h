// Operations on 2D outlines (geometry/polygon.h), metres. Offsets, unions and differences go
// through Clipper on a 1 nm integer grid; the convex partition is exact (ear-clipping
// triangulation with hole bridging, then Hertel-Mehlhorn merging). Bad outlines throw InputError.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/polygon.h"

namespace kittwin::geometry {

/// Signed area (m^2) of a ring: positive when counter-clockwise.
double SignedArea(const Ring& ring);

/// Area (m^2) of a polygon: |outer| minus |holes|, whatever the ring orientations.
double Area(const Polygon& polygon);

/// Area centroid of a polygon (holes subtracted). The polygon must have non-zero area.
Eigen::Vector2d Centroid(const Polygon& polygon);

/// Returns a copy with the outer ring counter-clockwise and every hole clockwise, consecutive
/// duplicate points and a repeated closing point removed.
Polygon Normalized(const Polygon& polygon);

/// Checks that `polygon` is usable: >= 3 points per ring, non-zero area, no self-intersection,
/// holes strictly inside the outer ring and disjoint. Returns "" when fine, else the reason.
std::string ValidatePolygon(const Polygon& polygon);

/// Offsets a polygon by `delta_m` (outward when > 0, inward when < 0) with round joins whose
/// chords deviate at most `arc_tolerance_m` from the true arc (arc vertices lie on the arc, so
/// the result lies inside the exact offset by at most that). Holes shrink when delta_m > 0.
/// If the result falls apart into several polygons, the one with the largest area is returned;
/// if nothing is left, an empty Polygon (no outer points).
Polygon Offset(const Polygon& polygon, double delta_m, double arc_tolerance_m = 1e-5);

/// As Offset, but returns every resulting polygon (largest first).
std::vector<Polygon> OffsetAll(const Polygon& polygon, double delta_m,
                               double arc_tolerance_m = 1e-5);

/// Douglas-Peucker simplification of every ring: removes points so that each removed point lies
/// within `tolerance_m` of the simplified ring (so the boundary moves at most that far, both
/// ways). A ring that would become invalid (fewer than 3 points, self-intersecting) is kept.
Polygon Simplified(const Polygon& polygon, double tolerance_m);

/// Union of polygons (non-zero fill), as outer rings with their holes, largest first.
std::vector<Polygon> Union(const std::vector<Polygon>& polygons);

/// `subject` minus the union of `clips`, largest first.
std::vector<Polygon> Difference(const std::vector<Polygon>& subject,
                                const std::vector<Polygon>& clips);

/// Intersection of `a` and `b`, largest first.
std::vector<Polygon> Intersection(const std::vector<Polygon>& a, const std::vector<Polygon>& b);

/// Triangulation of a polygon (holes allowed) by ear clipping with hole bridging. Each triangle
/// is three indices, counter-clockwise, into PolygonVertices(polygon) (the outer ring's points,
/// then each hole's in order). Throws InputError if the polygon cannot be triangulated.
std::vector<Eigen::Vector3i> Triangulate(const Polygon& polygon);

/// The outer ring's points followed by each hole's points: the index space of Triangulate.
std::vector<Eigen::Vector2d> PolygonVertices(const Polygon& polygon);

/// An exact partition of the polygon (holes allowed) into convex, counter-clockwise rings:
/// the pieces do not overlap and their union is the polygon (their areas sum to Area()).
/// Triangulate, then merge neighbours greedily (longest shared diagonal first) while the merge
/// stays convex (Hertel-Mehlhorn: at most 4x the minimum number of pieces).
std::vector<Ring> ConvexPieces(const Polygon& polygon);

/// True if the ring is convex (collinear points allowed) and counter-clockwise.
bool IsConvex(const Ring& ring, double tolerance_m = 1e-12);

/// True if `point` lies inside the polygon or on its boundary (inside outer, outside holes).
bool Contains(const Polygon& polygon, const Eigen::Vector2d& point);

/// True if every point of `inner` is inside `outer` (Contains) and no edge of `inner` crosses
/// the boundary of `outer`.
bool RingInside(const Ring& inner, const Polygon& outer);

/// Distance (m) from `point` to the nearest point of the polygon's boundary (any ring).
double DistanceToBoundary(const Polygon& polygon, const Eigen::Vector2d& point);

/// The polygon moved by the planar rigid transform X (rotation then translation).
Polygon Transformed(const Polygon& polygon, const Eigen::Isometry2d& X);
Ring Transformed(const Ring& ring, const Eigen::Isometry2d& X);

/// Planar rigid transform from a translation (m) and a yaw (rad).
Eigen::Isometry2d Pose2(double x, double y, double yaw);

/// Axis-aligned bounds of a polygon's outer ring.
Eigen::AlignedBox2d Bounds(const Polygon& polygon);

/// Area moments of a ring about `origin` by Green's theorem: m00 the area (m^2), m10 and m01 the
/// first moments (m^3), m20, m02 and m11 the second ones (m^4), all signed by the ring's
/// orientation (positive counter-clockwise), so a clockwise hole's moments subtract when added.
/// Taken about a point near the ring (e.g. its first vertex) they keep their precision.
struct AreaMoments {
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m02 = 0, m11 = 0;
};
AreaMoments RingMoments(const Ring& ring, const Eigen::Vector2d& origin);

/// Principal axes of the polygon's area (second moments about the centroid): `major_angle_rad`
/// is the direction of largest extent; `major_width_m` and `minor_width_m` are the polygon's
/// extents along the major and minor axes (the minor one is what a gripper closes across).
/// Its moment sums are its own, not RingMoments': the two orders of summation differ in the last
/// bits, and the widths `kittwin validate` and `kittwin assets` print (79.9 or 80.0 mm for No.1)
/// as well as the vision outputs depend on their own order (measured 2026-12-21).
struct PrincipalAxes {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double major_angle_rad = 0.0;
  double major_width_m = 0.0;
  double minor_width_m = 0.0;
};
PrincipalAxes ComputePrincipalAxes(const Polygon& polygon);

/// The yaw (rad, in [0, pi/2)) that makes the polygon's axis-aligned bounding box smallest in
/// area, found over the outer ring's convex-hull edge directions.
double MinAreaRectangleYaw(const Polygon& polygon);

/// Convex hull of points, counter-clockwise, without collinear points (monotone chain); fewer
/// than 3 distinct points are returned as they are, sorted.
Ring ConvexHull(const std::vector<Eigen::Vector2d>& points);

/// The largest n <= kMaxSymmetryOrder such that turning the polygon by 2 pi / n about its area
/// centroid maps it onto itself, holes included, within `tol_m` (every vertex of each turned ring
/// within tol_m of the matching ring's boundary, both ways); 1 when no turn does. 0 means
/// continuous: every ring lies in an annulus about the centroid no wider than tol_m (a cylinder),
/// so any turn fits. Throws InputError if the polygon has no area or tol_m < 0.
constexpr int kMaxSymmetryOrder = 64;
int RotationalSymmetryOrder(const Polygon& outline, double tol_m);

/// `angle_rad` reduced by a symmetry of order `order` (RotationalSymmetryOrder's value): the
/// representative of angle modulo 2 pi / order nearest 0, in [-pi/order, pi/order]; 0 when
/// order is 0 (continuous). Order 1 wraps to [-pi, pi]. Throws InputError if order < 0.
double AngleModuloSymmetry(double angle_rad, int order);

/// A counter-clockwise ring grown outwards by `margin_m` with mitred joins: each vertex pushed
/// along its corner's bisector by margin_m / cos(half the turn), the cosine clamped at `min_cos`
/// so a sharp corner moves at most margin_m / min_cos. Fewer than 3 points: returned as they are.
/// (Offset is the round-joined, exact grow of any polygon.)
Ring GrowMitred(const Ring& ring, double margin_m, double min_cos = 0.2);

}  // namespace kittwin::geometry
