// The cell's Bullet dynamics world: Bullet's multibody world with two changes to its step. Its
// simulation islands are joined by contact points only (ContactIslandManager), and before each
// narrow phase the persisting contact normals may turn with their bodies (contact_normals.h).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <functional>

#include "physics/contact_normals.h"

namespace kittwin::physics {

// Islands joined by contact only. Bullet's island manager unites every pair whose AABBs overlap,
// so a resting part under the moving arm's (large, rotated) link AABBs, or near a part that is
// woken, joins the robot's island: it can never sleep, and its table contacts are solved with
// the robot's 50 iterations every step. Here bodies are united only through a manifold that has
// contact points (speculative ones included), so a part sleeps until something actually reaches
// it; a new contact with an active body unites the islands in the same step, before the solver
// runs, and wakes it. Bodies in separate islands share no solver row, so solving them apart
// changes nothing for the awake ones.
class ContactIslandManager : public btSimulationIslandManager {
 public:
  void updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) override;
};

class CellDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  /// Before each narrow phase the persisting contact normals turn with their body
  /// (contact_normals.h; WorldOptions::contact_normals_follow_bodies).
  bool normals_follow_bodies = true;
  void performDiscreteCollisionDetection() override;
  /// Called after each narrow phase, before the solver (the world's free-motion decision).
  std::function<void()> after_narrow_phase;

  /// `contact_islands`: a ContactIslandManager in place of Bullet's own.
  CellDynamicsWorld(btDispatcher* d, btBroadphaseInterface* b, btMultiBodyConstraintSolver* s,
                    btCollisionConfiguration* c, bool contact_islands);

 private:
  ContactNormalTurner turner_;
};

}  // namespace kittwin::physics
