// The one walk over Bullet's contact manifolds behind the world's contact queries: every contact
// point (distance in m, < 0 = penetration; applied impulse in N s) of the manifolds that involve
// a body, in the dispatcher's order, with the other body of the pair. Reads only; no throws.
#pragma once

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

namespace kittwin::physics {

/// Calls visit(other, point) for each contact point of every manifold of `dispatcher` that has
/// `body` on either side (every manifold when `body` is null; `other` is then its second body).
/// The walk stops as soon as visit returns false.
template <typename Visit>
void VisitContacts(btDispatcher& dispatcher, const btCollisionObject* body, Visit visit) {
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* other = pm->getBody1();
    if (body && pm->getBody0() != body) {
      if (pm->getBody1() != body) continue;
      other = pm->getBody0();
    }
    for (int c = 0; c < pm->getNumContacts(); ++c)
      if (!visit(other, pm->getContactPoint(c))) return;
  }
}

}  // namespace kittwin::physics
