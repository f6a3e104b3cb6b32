// The manifold visitor behind the world's contact queries: it visits the contact points of the
// pairs that hold the body (on either side) with the other body, all pairs for none, and stops
// when told to. Three spheres: A overlaps B by 2 mm, C stands far off.
#include "physics/contact_visitor.h"

#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>

#include <vector>

namespace kittwin::physics {
namespace {

class ThreeSpheres : public ::testing::Test {
 protected:
  ThreeSpheres() : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &config_) {
    Place(a_, 0.0);
    Place(b_, 0.098);  // radii 0.05: 2 mm deep
    Place(c_, 1.0);
    world_.performDiscreteCollisionDetection();
  }
  void Place(btCollisionObject& o, double x) {
    o.setCollisionShape(&sphere_);
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(x, 0, 0));
    o.setWorldTransform(t);
    world_.addCollisionObject(&o);
  }
  // The other bodies visited for `body`, one entry per contact point.
  std::vector<const btCollisionObject*> Others(const btCollisionObject* body) {
    std::vector<const btCollisionObject*> out;
    VisitContacts(dispatcher_, body, [&](const btCollisionObject* other, const btManifoldPoint&) {
      out.push_back(other);
      return true;
    });
    return out;
  }

  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  btSphereShape sphere_{0.05};
  btCollisionObject a_, b_, c_;
};

TEST_F(ThreeSpheres, EitherSideOfAPairSeesTheOther) {
  const auto of_a = Others(&a_);
  ASSERT_FALSE(of_a.empty());
  for (const auto* o : of_a) EXPECT_EQ(o, &b_);
  const auto of_b = Others(&b_);
  ASSERT_EQ(of_b.size(), of_a.size());
  for (const auto* o : of_b) EXPECT_EQ(o, &a_);
  EXPECT_TRUE(Others(&c_).empty());
}

TEST_F(ThreeSpheres, NoBodyVisitsEveryPointWithItsDistance) {
  EXPECT_EQ(Others(nullptr).size(), Others(&a_).size());
  double deepest = 0;
  VisitContacts(dispatcher_, nullptr, [&](const btCollisionObject*, const btManifoldPoint& p) {
    deepest = std::max(deepest, -static_cast<double>(p.getDistance()));
    return true;
  });
  EXPECT_NEAR(deepest, 0.002, 1e-9);
}

TEST_F(ThreeSpheres, TheWalkStopsWhenTheVisitSaysSo) {
  int visits = 0;
  VisitContacts(dispatcher_, &a_, [&](const btCollisionObject*, const btManifoldPoint&) {
    ++visits;
    return false;
  });
  EXPECT_EQ(visits, 1);
}

}  // namespace
}  // namespace kittwin::physics
