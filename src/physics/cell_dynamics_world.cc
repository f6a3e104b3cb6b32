#include "physics/cell_dynamics_world.h"

namespace kittwin::physics {

void ContactIslandManager::updateActivationState(btCollisionWorld* world,
                                                 btDispatcher* dispatcher) {
  int index = 0;
  btCollisionObjectArray& objects = world->getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    btCollisionObject* o = objects[i];
    if (!o->isStaticOrKinematicObject()) o->setIslandTag(index++);
    o->setCompanionId(-1);
    o->setHitFraction(1.0);
  }
  initUnionFind(index);
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* pm = dispatcher->getManifoldByIndexInternal(m);
    if (pm->getNumContacts() == 0) continue;
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    if (a && b && a->mergesSimulationIslands() && b->mergesSimulationIslands())
      getUnionFind().unite(a->getIslandTag(), b->getIslandTag());
  }
}

void CellDynamicsWorld::performDiscreteCollisionDetection() {
  if (normals_follow_bodies) turner_.Turn(*this);
  btMultiBodyDynamicsWorld::performDiscreteCollisionDetection();
  if (normals_follow_bodies) turner_.Remember(*this);
  if (after_narrow_phase) after_narrow_phase();
}

CellDynamicsWorld::CellDynamicsWorld(btDispatcher* d, btBroadphaseInterface* b,
                                     btMultiBodyConstraintSolver* s, btCollisionConfiguration* c,
                                     bool contact_islands)
    : btMultiBodyDynamicsWorld(d, b, s, c) {
  if (!contact_islands) return;
  if (m_ownsIslandManager) {  // as btDiscreteDynamicsWorld allocated and will free it
    m_islandManager->~btSimulationIslandManager();
    btAlignedFree(m_islandManager);
  }
  void* mem = btAlignedAlloc(sizeof(ContactIslandManager), 16);
  m_islandManager = new (mem) ContactIslandManager();
  m_ownsIslandManager = true;
}

}  // namespace kittwin::physics
