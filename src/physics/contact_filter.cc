#include "physics/contact_filter.h"

namespace kittwin::physics {

namespace {
// How far A must move along n to clear B: B's farthest extent along n minus A's nearest.
double ExtentOverlap(const btConvexShape& a, const btTransform& X_WA, const btConvexShape& b,
                     const btTransform& X_WB, const btVector3& n) {
  const btVector3 pa = X_WA(a.localGetSupportingVertex((-n) * X_WA.getBasis()));
  const btVector3 pb = X_WB(b.localGetSupportingVertex(n * X_WB.getBasis()));
  return (pb - pa).dot(n);
}
}  // namespace

bool NormalPointsThrough(const btConvexShape& a, const btTransform& X_WA, const btConvexShape& b,
                         const btTransform& X_WB, const btVector3& n) {
  return ExtentOverlap(a, X_WA, b, X_WB, n) > ExtentOverlap(a, X_WA, b, X_WB, -n);
}

const btConvexShape* ContactPiece(const btCollisionObject& o, int child_index, btTransform* X_WS) {
  const btCollisionShape* s = o.getCollisionShape();
  *X_WS = o.getWorldTransform();
  if (s->isCompound()) {
    const auto* c = static_cast<const btCompoundShape*>(s);
    if (c->getNumChildShapes() == 1) child_index = 0;  // Bullet leaves it unset then
    if (child_index < 0 || child_index >= c->getNumChildShapes()) return nullptr;
    *X_WS = *X_WS * c->getChildTransform(child_index);
    s = c->getChildShape(child_index);
  }
  return s->isConvex() ? static_cast<const btConvexShape*>(s) : nullptr;
}

int64_t RemoveReversedNormals(btDispatcher& dispatcher,
                              const std::function<bool(const btCollisionObject*)>& selected) {
  int64_t removed = 0;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
    if (pm->getNumContacts() == 0) continue;
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    if (selected(a) == selected(b)) continue;
    for (int i = pm->getNumContacts() - 1; i >= 0; --i) {
      const btManifoldPoint& cp = pm->getContactPoint(i);
      btTransform X_WA, X_WB;
      const btConvexShape* sa = ContactPiece(*a, cp.m_index0, &X_WA);
      const btConvexShape* sb = ContactPiece(*b, cp.m_index1, &X_WB);
      if (!sa || !sb) continue;
      if (NormalPointsThrough(*sa, X_WA, *sb, X_WB, cp.m_normalWorldOnB)) {
        pm->removeContactPoint(i);
        ++removed;
      }
    }
  }
  return removed;
}

}  // namespace kittwin::physics
