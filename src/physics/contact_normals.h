#pragma once
// Contact normals that turn with their body, run around Bullet's narrow phase (world.cc).
//
// Bullet keeps a persistent contact point's normal in world coordinates: each step it refreshes
// the point's positions from the two bodies' poses but never its normal, and with friction
// anchors (CF_HAS_FRICTION_ANCHOR, which grasps need) a new point inside its friction cone does
// not replace the old one, normal included (btPersistentManifold::replaceContactPoint). A part
// held by the fingers while the wrist turns it up to half a turn onto its pocket so kept the pad
// normals of the grasp: they pointed where the pads had pointed, some of them into the part, and
// when the hand opened they pulled the part along with a finger and lifted it out of its pocket
// (docs/architecture.md, physics table, contact_normals_follow_bodies).

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <vector>

namespace kittwin::physics {

class ContactNormalTurner {
 public:
  /// Turns the normal (and the friction directions) of every persisting contact point between
  /// two bodies that turned as one since the last Remember() (their turn against each other
  /// under a quarter of the turn) by that turn; returns how many points it turned.
  int64_t Turn(btCollisionWorld& world) const;
  /// The current rotation of every collision object of `world`.
  void Remember(const btCollisionWorld& world);

 private:
  std::vector<btMatrix3x3> rotations_;  // by btCollisionObject::getWorldArrayIndex()
};

}  // namespace kittwin::physics
