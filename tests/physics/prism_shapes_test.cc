#include "physics/prism_shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kittwin::physics {
namespace {

geometry::ConvexPrism Square(double half, double z0, double z1) {
  return {{{-half, -half}, {half, -half}, {half, half}, {-half, half}}, z0, z1};
}

TEST(PrismShapes, ShrinkMovesEveryEdgeInward) {
  const auto r = ShrinkConvexRing(Square(0.01, 0, 1).outline, 0.001);
  ASSERT_EQ(r.size(), 4u);
  for (const auto& v : r) {
    EXPECT_NEAR(std::abs(v.x()), 0.009, 1e-12);
    EXPECT_NEAR(std::abs(v.y()), 0.009, 1e-12);
  }
  EXPECT_TRUE(ShrinkConvexRing(Square(0.001, 0, 1).outline, 0.0011).empty());
}

TEST(PrismShapes, HullPlusMarginIsThePrism) {
  // A triangle prism: hull + margin must reach exactly to the prism's faces (GJK sees that).
  geometry::ConvexPrism p{{{0, 0}, {0.04, 0}, {0, 0.03}}, 0.0, 0.02};
  auto hull = MakePrismHull(p, 0.0005);
  EXPECT_DOUBLE_EQ(hull->getMargin(), 0.0005);
  auto support = [&](const btVector3& d) { return hull->localGetSupportingVertex(d).dot(d); };
  EXPECT_NEAR(support(btVector3(0, 0, 1)), 0.02, 1e-9);
  EXPECT_NEAR(support(btVector3(0, 0, -1)), 0.0, 1e-9);
  EXPECT_NEAR(support(btVector3(0, -1, 0)), 0.0, 1e-9);
  EXPECT_NEAR(support(btVector3(-1, 0, 0)), 0.0, 1e-9);
  // The hypotenuse face: distance of the line 3x + 4y = 0.12 from the origin is 0.024.
  EXPECT_NEAR(support(btVector3(0.6, 0.8, 0)), 0.024, 1e-9);
  // The cached AABB must not hold Bullet's default 40 mm margin.
  btVector3 lo, hi;
  hull->getAabb(btTransform::getIdentity(), lo, hi);
  EXPECT_LT(hi.z(), 0.0206);
  EXPECT_GT(lo.z(), -0.0006);
}

TEST(PrismShapes, ThinPrismGetsASmallerMargin) {
  geometry::ConvexPrism thin{{{0, 0}, {0.0006, 0}, {0.0006, 0.01}, {0, 0.01}}, 0.0, 0.02};
  auto hull = MakePrismHull(thin, 0.0005);
  EXPECT_LT(hull->getMargin(), 0.0003);
  auto support = [&](const btVector3& d) { return hull->localGetSupportingVertex(d).dot(d); };
  EXPECT_NEAR(support(btVector3(1, 0, 0)), 0.0006, 1e-9);
}

TEST(PrismShapes, MassPropertiesOfABox) {
  // Two halves of a 0.04 x 0.02 x 0.01 box: same as the solid box.
  std::vector<geometry::ConvexPrism> pieces = {
      {{{0, 0}, {0.02, 0}, {0.02, 0.02}, {0, 0.02}}, 0, 0.01},
      {{{0.02, 0}, {0.04, 0}, {0.04, 0.02}, {0.02, 0.02}}, 0, 0.01}};
  const auto mp = PrismMassProperties(pieces, 0.5);
  EXPECT_NEAR(mp.volume_m3, 0.04 * 0.02 * 0.01, 1e-15);
  EXPECT_NEAR(mp.p_com.x(), 0.02, 1e-12);
  EXPECT_NEAR(mp.p_com.y(), 0.01, 1e-12);
  EXPECT_NEAR(mp.p_com.z(), 0.005, 1e-12);
  const double a = 0.04, b = 0.02, c = 0.01, m = 0.5;
  EXPECT_NEAR(mp.inertia(0, 0), m * (b * b + c * c) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(1, 1), m * (a * a + c * c) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(2, 2), m * (a * a + b * b) / 12, 1e-12);
  EXPECT_NEAR(mp.inertia(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(mp.inertia(0, 2), 0.0, 1e-12);
}

}  // namespace
}  // namespace kittwin::physics
