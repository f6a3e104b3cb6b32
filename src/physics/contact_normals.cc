#include "physics/contact_normals.h"

#include <cmath>

namespace kittwin::physics {

namespace {
// A pair turned "as one" when the turn between them is under this share of B's turn.
constexpr double kCoMoving = 0.25;
double Angle(const btMatrix3x3& R) {  // of the rotation R, exact for small ones too
  const double c = 0.5 * (R[0][0] + R[1][1] + R[2][2] - 1.0);
  const double s = 0.5 * btVector3(R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]).length();
  return std::atan2(s, c);
}
}  // namespace

int64_t ContactNormalTurner::Turn(btCollisionWorld& world) const {
  int64_t turned = 0;
  btDispatcher* d = world.getDispatcher();
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
    if (pm->getNumContacts() == 0) continue;
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    // A static body never turns, and a sleeping pair has not moved: neither turned as one.
    if (a->isStaticOrKinematicObject() || b->isStaticOrKinematicObject()) continue;
    if (!a->isActive() && !b->isActive()) continue;
    const int ia = a->getWorldArrayIndex(), ib = b->getWorldArrayIndex();
    const int n = static_cast<int>(rotations_.size());
    if (ia < 0 || ib < 0 || ia >= n || ib >= n) continue;
    // Only a pair that turned as one body (a part held in the hand): then the contact, and its
    // normal, turn with it. Where one body turned against the other (a part rocking on the
    // table, a finger closing on a part) the narrow phase's own normal stands.
    const btMatrix3x3 dR = b->getWorldTransform().getBasis() * rotations_[ib].transpose();
    const btMatrix3x3 dR_a = a->getWorldTransform().getBasis() * rotations_[ia].transpose();
    const double turn = Angle(dR);
    if (turn < 1e-9 || Angle(dR_a.transpose() * dR) > kCoMoving * turn) continue;
    for (int c = 0; c < pm->getNumContacts(); ++c) {
      btManifoldPoint& cp = pm->getContactPoint(c);
      cp.m_normalWorldOnB = (dR * cp.m_normalWorldOnB).normalized();
      cp.m_lateralFrictionDir1 = dR * cp.m_lateralFrictionDir1;
      cp.m_lateralFrictionDir2 = dR * cp.m_lateralFrictionDir2;
      ++turned;
    }
  }
  return turned;
}

void ContactNormalTurner::Remember(const btCollisionWorld& world) {
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  rotations_.resize(objects.size());
  for (int i = 0; i < objects.size(); ++i) {
    rotations_[i] = objects[i]->getWorldTransform().getBasis();
  }
}

}  // namespace kittwin::physics
