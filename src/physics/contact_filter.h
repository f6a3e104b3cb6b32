#pragma once
// Contact points whose normal is reversed: a filter run after Bullet's narrow phase.
//
// Bullet's GJK/EPA turns a contact normal the wrong way in some near-degenerate contacts (its
// own btGjkPairDetector calls it an unresolved EPA degeneracy and patches some cases), and the
// persistent manifold keeps such a point for as long as the two bodies hold still relative to
// each other. Between a finger and a held part that is the whole grasp: the point then pulls the
// part toward the finger instead of pushing it away, and when the hand opens it drags the part
// along and lifts it out of its pocket (docs/architecture.md, "Reversed contact normals").

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <functional>

namespace kittwin::physics {

/// True if `n` (the contact normal on B, pointing toward A) points the long way through the two
/// convex pieces: A would have to move farther along n than against it to clear B.
bool NormalPointsThrough(const btConvexShape& a, const btTransform& X_WA, const btConvexShape& b,
                         const btTransform& X_WB, const btVector3& n);

/// The convex piece of `o` that a contact point's child index refers to (a compound's child, or
/// the shape itself), with its pose in W in *X_WS; null when it is not convex.
const btConvexShape* ContactPiece(const btCollisionObject& o, int child_index, btTransform* X_WS);

/// Removes, from every manifold between an object `selected` accepts and one it does not, the
/// points whose normal NormalPointsThrough. Returns how many it removed.
int64_t RemoveReversedNormals(btDispatcher& dispatcher,
                              const std::function<bool(const btCollisionObject*)>& selected);

}  // namespace kittwin::physics
