#include "physics/contact_normals.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kittwin::physics {
namespace {

// Two boxes in a collision world, one contact point between them added by hand: when both turn
// as one (a part held in the hand), the point's normal turns with them; when one turns against
// the other (a part rocking on the table, a finger closing), or nothing turns, it stays.
struct TwoBodies {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  btBoxShape box{btVector3(0.01, 0.01, 0.01)};
  btCollisionObject a, b;
  btPersistentManifold* manifold = nullptr;
  TwoBodies() {
    a.setCollisionShape(&box);
    b.setCollisionShape(&box);
    // Moving bodies (a part and a finger), not btCollisionObject's default static ones.
    for (btCollisionObject* o : {&a, &b})
      o->setCollisionFlags(o->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT);
    a.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.02, 0, 0)));
    b.setWorldTransform(btTransform::getIdentity());
    world.addCollisionObject(&a);
    world.addCollisionObject(&b);
    manifold = dispatcher.getNewManifold(&a, &b);
    btManifoldPoint cp(btVector3(-0.01, 0, 0), btVector3(0.01, 0, 0), btVector3(1, 0, 0), 0.0);
    cp.m_lateralFrictionDir1 = btVector3(0, 1, 0);
    manifold->addManifoldPoint(cp);
  }
  ~TwoBodies() {
    dispatcher.releaseManifold(manifold);
    world.removeCollisionObject(&a);
    world.removeCollisionObject(&b);
  }
  const btManifoldPoint& point() { return manifold->getContactPoint(0); }
  static void TurnAboutZ(btCollisionObject& o, double rad) {
    btTransform X = o.getWorldTransform();
    X.setBasis(btMatrix3x3(btQuaternion(btVector3(0, 0, 1), rad)) * X.getBasis());
    o.setWorldTransform(X);
  }
};

TEST(ContactNormals, ANormalTurnsWithAPairThatTurnsAsOne) {
  TwoBodies t;
  ContactNormalTurner turner;
  turner.Remember(t.world);
  EXPECT_EQ(turner.Turn(t.world), 0);  // nothing moved
  TwoBodies::TurnAboutZ(t.a, M_PI / 2);
  TwoBodies::TurnAboutZ(t.b, M_PI / 2);
  EXPECT_EQ(turner.Turn(t.world), 1);
  EXPECT_NEAR(t.point().m_normalWorldOnB.x(), 0.0, 1e-12);
  EXPECT_NEAR(t.point().m_normalWorldOnB.y(), 1.0, 1e-12);
  EXPECT_NEAR(t.point().m_lateralFrictionDir1.x(), -1.0, 1e-12);
  // The next turn counts from the last Remember().
  turner.Remember(t.world);
  TwoBodies::TurnAboutZ(t.a, 1e-4);
  TwoBodies::TurnAboutZ(t.b, 1e-4);
  turner.Turn(t.world);
  EXPECT_NEAR(t.point().m_normalWorldOnB.x(), -1e-4, 1e-12);
}

TEST(ContactNormals, OneBodyTurningAgainstTheOtherLeavesTheNormal) {
  for (const bool turn_b : {false, true}) {
    TwoBodies t;
    ContactNormalTurner turner;
    turner.Remember(t.world);
    TwoBodies::TurnAboutZ(turn_b ? t.b : t.a, 0.3);
    EXPECT_EQ(turner.Turn(t.world), 0) << turn_b;
    EXPECT_DOUBLE_EQ(t.point().m_normalWorldOnB.x(), 1.0) << turn_b;
  }
}

TEST(ContactNormals, NothingRememberedNothingTurned) {
  TwoBodies t;
  ContactNormalTurner turner;
  TwoBodies::TurnAboutZ(t.a, 1.0);
  TwoBodies::TurnAboutZ(t.b, 1.0);
  EXPECT_EQ(turner.Turn(t.world), 0);
  EXPECT_DOUBLE_EQ(t.point().m_normalWorldOnB.x(), 1.0);
}

}  // namespace
}  // namespace kittwin::physics
