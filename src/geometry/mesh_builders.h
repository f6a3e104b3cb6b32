// Builders of closed triangle meshes (geometry/mesh.h) in metres: extruded outlines, boxes,
// cylinders and spheres, all watertight with counter-clockwise triangles seen from outside
// (outward normals). Plus transforms, concatenation and the checks tests rely on.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "common/pose.h"
#include "geometry/mesh.h"
#include "geometry/polygon.h"
#include "geometry/prism.h"

namespace kittwin::geometry {

/// The polygon (holes allowed) extruded from z0 to z1 (z1 > z0): caps from Triangulate(),
/// one quad per ring edge. Vertices are shared, so the mesh is closed. Throws InputError if
/// z1 <= z0 or the polygon cannot be triangulated.
TriangleMesh Extrude(const Polygon& polygon, double z0, double z1);

/// The prism as a closed mesh (Extrude of its outline from z_min to z_max).
TriangleMesh PrismMesh(const ConvexPrism& prism);

/// A box of the given full size, centred at the origin, axis aligned.
TriangleMesh MakeBox(const Eigen::Vector3d& size);

/// A cylinder of `radius` and full `length`, centred at the origin, axis along z, with
/// `segments` (>= 3) vertices per circle (on the circle).
TriangleMesh MakeCylinder(double radius, double length, int segments);

/// A UV sphere of radius r centred at the origin, `n` (>= 3) segments around, n/2 rings.
TriangleMesh MakeSphere(double r, int n);

/// Applies X to every vertex of `mesh` (X_AM: vertices in M become vertices in A).
void Transform(TriangleMesh& mesh, const Pose& X);

/// Appends `src`'s vertices and triangles to `dst`.
void Append(TriangleMesh& dst, const TriangleMesh& src);

/// Signed volume (m^3): positive for a closed mesh with outward normals.
double SignedVolume(const TriangleMesh& mesh);

/// True if every directed edge occurs exactly once and its reverse exactly once (closed,
/// consistently oriented, edge-manifold).
bool IsClosedManifold(const TriangleMesh& mesh);

/// Axis-aligned bounds of the vertices (empty box for an empty mesh).
Eigen::AlignedBox3d Bounds(const TriangleMesh& mesh);

}  // namespace kittwin::geometry
