#include "physics/contact_filter.h"

#include <gtest/gtest.h>

#include <memory>

#include "physics/prism_shapes.h"

namespace kittwin::physics {
namespace {

// A part-like prism hull (a 40 x 40 x 20 mm block around the origin) and a finger-like box
// (18 mm thick along x) pressed 0.2 mm into its +x face.
struct Pair {
  std::unique_ptr<btConvexHullShape> part = MakePrismHull(
      {{{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}}, 0.0, 0.02}, 0.0005);
  btBoxShape finger{btVector3(0.009, 0.015, 0.0155)};
  btTransform X_WP = btTransform::getIdentity();
  btTransform X_WF{btQuaternion::getIdentity(), btVector3(0.02 + 0.009 - 0.0002, 0.0, 0.01)};
};

TEST(ContactFilter, TheNormalOutOfTheFaceIsKeptAndItsReverseIsNot) {
  Pair p;
  // The normal on the finger (B) toward the part (A) points along -x.
  EXPECT_FALSE(NormalPointsThrough(*p.part, p.X_WP, p.finger, p.X_WF, btVector3(-1, 0, 0)));
  EXPECT_TRUE(NormalPointsThrough(*p.part, p.X_WP, p.finger, p.X_WF, btVector3(1, 0, 0)));
  // Tilted by 30 degrees it still points out of the face.
  EXPECT_FALSE(
      NormalPointsThrough(*p.part, p.X_WP, p.finger, p.X_WF, btVector3(-0.866, 0.5, 0)));
  EXPECT_TRUE(NormalPointsThrough(*p.part, p.X_WP, p.finger, p.X_WF, btVector3(0.866, -0.5, 0)));
}

TEST(ContactFilter, ReversedPointsLeaveTheSelectedPairsOnly) {
  Pair p;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  // The finger as a robot link: a compound of one box, offset in its body frame.
  btCompoundShape finger_compound;
  btTransform X_BF(btQuaternion::getIdentity(), btVector3(0.0175, 0, 0));
  finger_compound.addChildShape(X_BF, &p.finger);
  btCollisionObject part, finger, other_part;
  part.setCollisionShape(p.part.get());
  part.setWorldTransform(p.X_WP);
  finger.setCollisionShape(&finger_compound);
  finger.setWorldTransform(p.X_WF * X_BF.inverse());
  other_part.setCollisionShape(p.part.get());
  other_part.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0.08, 0, 0)));

  auto point = [](const btVector3& n) {
    btManifoldPoint cp(btVector3(0.02, 0, 0.01), btVector3(0.0202, 0, 0.01), n, -0.0002);
    cp.m_positionWorldOnA = cp.m_localPointA;
    cp.m_positionWorldOnB = cp.m_localPointB;
    cp.m_index0 = cp.m_index1 = 0;
    return cp;
  };
  btPersistentManifold* held = dispatcher.getNewManifold(&part, &finger);
  held->addManifoldPoint(point(btVector3(-1, 0, 0)));
  held->addManifoldPoint(point(btVector3(0.99, 0.14, 0)));  // reversed
  // Between two parts the filter does not look (neither is a robot link).
  btPersistentManifold* parts = dispatcher.getNewManifold(&part, &other_part);
  parts->addManifoldPoint(point(btVector3(1, 0, 0)));

  const auto is_robot = [&](const btCollisionObject* o) { return o == &finger; };
  EXPECT_EQ(RemoveReversedNormals(dispatcher, is_robot), 1);
  ASSERT_EQ(held->getNumContacts(), 1);
  EXPECT_DOUBLE_EQ(held->getContactPoint(0).m_normalWorldOnB.x(), -1.0);
  EXPECT_EQ(parts->getNumContacts(), 1);
  // Nothing left to remove.
  EXPECT_EQ(RemoveReversedNormals(dispatcher, is_robot), 0);
  dispatcher.releaseManifold(held);
  dispatcher.releaseManifold(parts);
}

TEST(ContactFilter, AChildIndexOutOfTheCompoundIsNoPiece) {
  btBoxShape a(btVector3(0.01, 0.01, 0.01)), b(btVector3(0.01, 0.01, 0.01));
  btCompoundShape c;
  c.addChildShape(btTransform::getIdentity(), &a);
  c.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0.02, 0, 0)), &b);
  btCollisionObject o;
  o.setCollisionShape(&c);
  btTransform X;
  EXPECT_EQ(ContactPiece(o, 1, &X), &b);
  EXPECT_DOUBLE_EQ(X.getOrigin().x(), 0.02);
  EXPECT_EQ(ContactPiece(o, 2, &X), nullptr);
  EXPECT_EQ(ContactPiece(o, -1, &X), nullptr);
}

}  // namespace
}  // namespace kittwin::physics
