#include "geometry/polygon_ops.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "common/rng.h"
#include "test_shapes.h"

namespace kittwin::geometry {
namespace {

using testing::Circle;
using testing::Gear;
using testing::LShape;
using testing::Reversed;
using testing::Square;

double Perimeter(const Ring& r) {
  double p = 0;
  for (size_t i = 0; i < r.size(); ++i) p += (r[(i + 1) % r.size()] - r[i]).norm();
  return p;
}

// Random star-shaped polygon around the origin (always simple).
Ring Star(Rng& rng, int n, double r_min, double r_max) {
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * (k + rng.Uniform(0.1, 0.9)) / n;
    const double r = rng.Uniform(r_min, r_max);
    ring.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return ring;
}

// Asserts that `pieces` are convex, do not overlap and cover `polygon` exactly.
void ExpectExactConvexPartition(const Polygon& polygon, const std::vector<Ring>& pieces) {
  const double area = Area(polygon);
  double sum = 0;
  std::vector<Polygon> as_polygons;
  for (const Ring& r : pieces) {
    EXPECT_TRUE(IsConvex(r, 1e-12)) << "piece with " << r.size() << " points is not convex";
    EXPECT_GT(SignedArea(r), 0) << "piece is not counter-clockwise";
    sum += SignedArea(r);
    as_polygons.push_back(Polygon{r, {}});
  }
  EXPECT_NEAR(sum, area, 1e-12 + 1e-9 * area);
  // Union of the pieces = the polygon (symmetric difference has no area).
  const std::vector<Polygon> u = Union(as_polygons);
  double missing = 0, extra = 0;
  for (const Polygon& p : Difference({polygon}, u)) missing += Area(p);
  for (const Polygon& p : Difference(u, {polygon})) extra += Area(p);
  EXPECT_LT(missing, 1e-10 * std::max(area, 1e-6));
  EXPECT_LT(extra, 1e-10 * std::max(area, 1e-6));
  // Pairwise overlaps have no area.
  double overlap = 0;
  for (size_t i = 0; i < as_polygons.size(); ++i)
    for (size_t j = i + 1; j < as_polygons.size(); ++j)
      for (const Polygon& p : Intersection({as_polygons[i]}, {as_polygons[j]})) overlap += Area(p);
  EXPECT_LT(overlap, 1e-10 * std::max(area, 1e-6));
}

void ExpectTriangulationCovers(const Polygon& polygon) {
  const auto tris = Triangulate(polygon);
  const auto v = PolygonVertices(polygon);
  double sum = 0;
  for (const auto& t : tris) {
    const double a = SignedArea({v[t[0]], v[t[1]], v[t[2]]});
    EXPECT_GT(a, 0) << "triangle not counter-clockwise";
    sum += a;
  }
  EXPECT_NEAR(sum, Area(polygon), 1e-12 + 1e-9 * Area(polygon));
}

TEST(PolygonOpsTest, SignedAreaAndOrientation) {
  const Ring sq = Square(0, 0, 0.1);
  EXPECT_NEAR(SignedArea(sq), 0.01, 1e-15);
  EXPECT_NEAR(SignedArea(Reversed(sq)), -0.01, 1e-15);
  Polygon p{sq, {Reversed(Square(0, 0, 0.04))}};
  EXPECT_NEAR(Area(p), 0.01 - 0.0016, 1e-15);
  // Wrong orientations are normalised.
  Polygon q{Reversed(sq), {Square(0, 0, 0.04)}};
  EXPECT_NEAR(Area(q), 0.0084, 1e-15);
  const Polygon n = Normalized(q);
  EXPECT_GT(SignedArea(n.outer), 0);
  EXPECT_LT(SignedArea(n.holes[0]), 0);
}

TEST(PolygonOpsTest, CentroidOfAnLAndOfAPlateWithAHole) {
  // L = 0.1 x 0.02 (centroid (0.05, 0.01)) + 0.02 x 0.06 above it (centroid (0.01, 0.05)).
  Polygon l{LShape(0.1, 0.08, 0.02), {}};
  const double a1 = 0.1 * 0.02, a2 = 0.02 * 0.06;
  const Eigen::Vector2d expected =
      (a1 * Eigen::Vector2d(0.05, 0.01) + a2 * Eigen::Vector2d(0.01, 0.05)) / (a1 + a2);
  EXPECT_LT((Centroid(l) - expected).norm(), 1e-12);
  // Off-centre hole moves the centroid away from it.
  Polygon h{Square(0, 0, 0.1), {Reversed(Square(0.02, 0, 0.02))}};
  const double c = -(0.0004 * 0.02) / (0.01 - 0.0004);
  EXPECT_NEAR(Centroid(h).x(), c, 1e-12);
  EXPECT_NEAR(Centroid(h).y(), 0.0, 1e-12);
}

TEST(PolygonOpsTest, OffsetOfASquareHasTheAnalyticArea) {
  const double s = 0.08, d = 0.00225, tol = 1e-6;
  Polygon sq{Square(0.01, -0.02, s), {}};
  // Steiner: A + P d + pi d^2, minus at most (arc chord error) x (arc length).
  const Polygon out = Offset(sq, d, tol);
  const double exact = s * s + 4 * s * d + M_PI * d * d;
  EXPECT_LE(Area(out), exact + 1e-10);
  EXPECT_GE(Area(out), exact - tol * 2 * M_PI * d - 1e-10);
  EXPECT_TRUE(out.holes.empty());
  // Inward: a smaller square with sharp corners.
  const Polygon in = Offset(sq, -d, tol);
  EXPECT_NEAR(Area(in), (s - 2 * d) * (s - 2 * d), 1e-10);
}

TEST(PolygonOpsTest, OffsetOfACircleHasTheAnalyticArea) {
  const double r = 0.04, d = 0.003;
  Polygon c{Circle(0, 0, r, 720), {}};
  const Polygon out = Offset(c, d, 1e-7);
  // A convex polygon's outward offset: A + P d + pi d^2 (Steiner).
  const double exact = Area(c) + Perimeter(c.outer) * d + M_PI * d * d;
  EXPECT_NEAR(Area(out), exact, 2e-7 * 2 * M_PI * (r + d) + 1e-10);
  EXPECT_NEAR(Area(out), M_PI * (r + d) * (r + d), 1e-6);
  const Polygon in = Offset(c, -d, 1e-7);
  EXPECT_NEAR(Area(in), M_PI * (r - d) * (r - d), 1e-6);
}

TEST(PolygonOpsTest, OffsetKeepsTheDistanceEverywhere) {
  const double d = 0.00225, tol = 1e-5;
  Polygon gear{Gear(0.03, 0.04, 12), {Reversed(Circle(0, 0, 0.01, 48))}};
  const Polygon out = Offset(gear, d, tol);
  ASSERT_EQ(out.holes.size(), 1u);
  // Every point of the offset boundary is d (minus the chord error) from the gear.
  for (const Ring* r : {&out.outer, &out.holes[0]}) {
    for (size_t i = 0; i < r->size(); ++i) {
      for (double t : {0.0, 0.5}) {
        const Eigen::Vector2d p = (1 - t) * (*r)[i] + t * (*r)[(i + 1) % r->size()];
        const double dist = DistanceToBoundary(gear, p);
        EXPECT_LE(dist, d + 1e-7);
        EXPECT_GE(dist, d - tol - 1e-7);
        EXPECT_FALSE(Contains(gear, p));
      }
    }
  }
  // And the gear's outline is inside its offset's outline; its hole's outline covers the
  // offset's smaller hole, so it is not inside the offset polygon.
  EXPECT_TRUE(RingInside(gear.outer, Polygon{out.outer, {}}));
  EXPECT_FALSE(RingInside(gear.outer, out));
  EXPECT_TRUE(RingInside(out.holes[0], Polygon{Reversed(gear.holes[0]), {}}));
}

TEST(PolygonOpsTest, OffsetThatSplitsReturnsTheLargestPiece) {
  // Two squares joined by a thin bridge: shrinking by more than half the bridge splits them.
  Ring dumbbell{{0, 0},       {0.04, 0},    {0.04, 0.018}, {0.06, 0.018}, {0.06, 0},    {0.09, 0},
                {0.09, 0.04}, {0.06, 0.04}, {0.06, 0.022}, {0.04, 0.022}, {0.04, 0.04}, {0, 0.04}};
  const auto all = OffsetAll(Polygon{dumbbell, {}}, -0.003);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_GT(Area(all[0]), Area(all[1]));
  EXPECT_NEAR(Area(Offset(Polygon{dumbbell, {}}, -0.003)), Area(all[0]), 1e-15);
  EXPECT_TRUE(Offset(Polygon{Square(0, 0, 0.01), {}}, -0.006).outer.empty());
}

TEST(PolygonOpsTest, BooleanOperations) {
  Polygon a{Square(0, 0, 0.1), {}};
  Polygon b{Square(0.05, 0, 0.1), {}};
  double u = 0;
  for (const auto& p : Union({a, b})) u += Area(p);
  EXPECT_NEAR(u, 0.015, 1e-12);
  double i = 0;
  for (const auto& p : Intersection({a}, {b})) i += Area(p);
  EXPECT_NEAR(i, 0.005, 1e-12);
  // A plate minus an inner square is one polygon with one hole.
  const auto d = Difference({a}, {Polygon{Square(0, 0, 0.02), {}}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].holes.size(), 1u);
  EXPECT_NEAR(Area(d[0]), 0.01 - 0.0004, 1e-12);
}

TEST(PolygonOpsTest, TriangulationCoversShapesWithHoles) {
  ExpectTriangulationCovers(Polygon{Square(0, 0, 0.1), {}});
  ExpectTriangulationCovers(Polygon{LShape(0.1, 0.07, 0.02), {}});
  ExpectTriangulationCovers(Polygon{Gear(0.03, 0.04, 16), {Reversed(Circle(0, 0, 0.01, 40))}});
  // Several holes, including holes whose rightmost points share an x.
  Polygon plate{Square(0, 0, 0.3), {}};
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) plate.holes.push_back(Reversed(Square(0.09 * i, 0.09 * j, 0.05)));
  ExpectTriangulationCovers(plate);
  // Rejects degenerate input.
  EXPECT_THROW(Triangulate(Polygon{{{0, 0}, {1, 0}}, {}}), InputError);
}

TEST(PolygonOpsTest, TriangulationOfRandomStarsWithHoles) {
  Rng rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    Polygon p{Star(rng, 8 + trial, 0.03, 0.06), {}};
    if (trial % 2) p.holes.push_back(Reversed(Circle(0.004, -0.003, 0.012, 7 + trial % 5)));
    ASSERT_EQ(ValidatePolygon(p), "") << "trial " << trial;
    ExpectTriangulationCovers(p);
  }
}

TEST(PolygonOpsTest, ConvexPiecesOfSimpleShapes) {
  const Polygon sq{Square(0, 0, 0.1), {}};
  auto pieces = ConvexPieces(sq);
  EXPECT_EQ(pieces.size(), 1u);
  ExpectExactConvexPartition(sq, pieces);

  const Polygon l{LShape(0.1, 0.07, 0.02), {}};
  pieces = ConvexPieces(l);
  EXPECT_EQ(pieces.size(), 2u);  // one reflex vertex: two pieces
  ExpectExactConvexPartition(l, pieces);

  const Polygon frame{Square(0, 0, 0.1), {Reversed(Square(0, 0, 0.04))}};
  pieces = ConvexPieces(frame);
  EXPECT_LE(pieces.size(), 4u);
  ExpectExactConvexPartition(frame, pieces);

  const Polygon disc{Circle(0, 0, 0.04, 64), {}};
  EXPECT_EQ(ConvexPieces(disc).size(), 1u);
}

TEST(PolygonOpsTest, ConvexPiecesOfAGearWithAHole) {
  const Polygon gear{Gear(0.03, 0.04, 12), {Reversed(Circle(0, 0, 0.01, 32))}};
  const auto pieces = ConvexPieces(gear);
  ExpectExactConvexPartition(gear, pieces);
  // Hertel-Mehlhorn bound: at most 4x the optimum; the optimum needs at least one piece per
  // tooth plus the ring, so a generous upper bound is a sanity check that merging happened.
  EXPECT_LT(pieces.size(), 80u);
  EXPECT_GE(pieces.size(), 12u);
}

TEST(PolygonOpsTest, ConvexPiecesOfRandomPolygonsWithHoles) {
  Rng rng(11);
  for (int trial = 0; trial < 25; ++trial) {
    Polygon p{Star(rng, 10 + trial, 0.035, 0.07), {}};
    if (trial % 3 != 0) p.holes.push_back(Reversed(Circle(-0.005, 0.0, 0.01, 9)));
    if (trial % 3 == 2) p.holes.push_back(Reversed(Square(0.018, 0.0, 0.01)));
    ASSERT_EQ(ValidatePolygon(p), "") << "trial " << trial;
    ExpectExactConvexPartition(p, ConvexPieces(p));
  }
}

TEST(PolygonOpsTest, ConvexPiecesOfAnOffsetPlate) {
  // The shape the kitting box needs: a plate minus round-cornered pockets.
  Polygon plate{Square(0, 0, 0.3), {}};
  std::vector<Polygon> pockets;
  pockets.push_back(Offset(Polygon{Gear(0.03, 0.04, 10), {}}, 0.00225, 2e-5));
  pockets.push_back(Offset(Polygon{LShape(0.08, 0.06, 0.02), {}}, 0.00225, 2e-5));
  pockets[1] = Transformed(pockets[1], Pose2(0.03, -0.12, 0.3));
  pockets[0] = Transformed(pockets[0], Pose2(-0.07, 0.06, 0.0));
  const auto region = Difference({plate}, pockets);
  ASSERT_EQ(region.size(), 1u);
  EXPECT_EQ(region[0].holes.size(), 2u);
  ExpectExactConvexPartition(region[0], ConvexPieces(region[0]));
}

TEST(PolygonOpsTest, ContainsAndRingInside) {
  const Polygon frame{Square(0, 0, 0.1), {Reversed(Square(0, 0, 0.04))}};
  EXPECT_TRUE(Contains(frame, {0.04, 0.0}));
  EXPECT_FALSE(Contains(frame, {0.0, 0.0}));   // in the hole
  EXPECT_FALSE(Contains(frame, {0.06, 0.0}));  // outside
  EXPECT_TRUE(Contains(frame, {0.05, 0.0}));   // on the boundary
  EXPECT_TRUE(Contains(frame, {0.02, 0.0}));   // on the hole's boundary
  EXPECT_TRUE(RingInside(Square(0.035, 0.0, 0.02), frame));
  EXPECT_FALSE(RingInside(Square(0.03, 0.0, 0.03), frame));  // overlaps the hole
  EXPECT_FALSE(RingInside(Square(0.0, 0.0, 0.08), frame));   // covers the hole
  // An L's notch: a square whose corners are all inside but an edge crosses the notch.
  const Polygon l{LShape(0.1, 0.1, 0.02), {}};
  EXPECT_FALSE(
      RingInside({{0.01, 0.01}, {0.09, 0.01}, {0.09, 0.015}, {0.015, 0.09}, {0.01, 0.09}}, l));
  EXPECT_NEAR(DistanceToBoundary(frame, {0.03, 0.0}), 0.01, 1e-15);
}

TEST(PolygonOpsTest, ValidatePolygonReportsTheProblem) {
  EXPECT_EQ(ValidatePolygon(Polygon{Square(0, 0, 0.1), {Reversed(Square(0, 0, 0.02))}}), "");
  EXPECT_NE(ValidatePolygon(Polygon{{{0, 0}, {0.1, 0.1}, {0.1, 0}, {0, 0.1}}, {}}), "");  // bow tie
  EXPECT_NE(ValidatePolygon(Polygon{Square(0, 0, 0.1), {Reversed(Square(0.2, 0, 0.02))}}), "");
  EXPECT_NE(ValidatePolygon(Polygon{Square(0, 0, 0.1), {Reversed(Square(0.05, 0, 0.02))}}), "");
  EXPECT_NE(ValidatePolygon(Polygon{{{0, 0}, {0.1, 0}}, {}}), "");
}

TEST(PolygonOpsTest, PrincipalAxesOfARotatedRectangle) {
  const Ring rect{{-0.05, -0.02}, {0.05, -0.02}, {0.05, 0.02}, {-0.05, 0.02}};
  const Polygon p = Transformed(Polygon{rect, {}}, Pose2(0.1, 0.2, 0.5));
  const PrincipalAxes axes = ComputePrincipalAxes(p);
  EXPECT_LT((axes.centroid - Eigen::Vector2d(0.1, 0.2)).norm(), 1e-12);
  EXPECT_NEAR(std::remainder(axes.major_angle_rad - 0.5, M_PI), 0.0, 1e-9);
  EXPECT_NEAR(axes.major_width_m, 0.1, 1e-9);
  EXPECT_NEAR(axes.minor_width_m, 0.04, 1e-9);
  // Turning by MinAreaRectangleYaw makes it axis aligned.
  const double yaw = MinAreaRectangleYaw(p);
  const Eigen::AlignedBox2d b = Bounds(Transformed(p, Pose2(0, 0, yaw)));
  EXPECT_NEAR(b.sizes().prod(), 0.004, 1e-9);
}

TEST(PolygonOpsTest, ConvexHull) {
  std::vector<Eigen::Vector2d> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}};
  const Ring hull = ConvexHull(pts);
  EXPECT_EQ(hull.size(), 4u);
  EXPECT_NEAR(SignedArea(hull), 1.0, 1e-15);
  // Repeated and interior points drop out; two distinct points come back sorted.
  EXPECT_EQ(ConvexHull({{1, 0}, {0, 0}, {1, 0}}), (Ring{{0, 0}, {1, 0}}));
}

TEST(PolygonOpsTest, RingMomentsAboutAnOrigin) {
  // A 2 x 1 rectangle with its corner at the origin: area 2, centroid (1, 0.5), second moments
  // int x^2 = 8/3, int y^2 = 2/3, int xy = 1.
  const Ring r{{2, 3}, {4, 3}, {4, 4}, {2, 4}};
  const AreaMoments m = RingMoments(r, {2, 3});
  EXPECT_NEAR(m.m00, 2.0, 1e-12);
  EXPECT_NEAR(m.m10 / m.m00, 1.0, 1e-12);
  EXPECT_NEAR(m.m01 / m.m00, 0.5, 1e-12);
  EXPECT_NEAR(m.m20, 8.0 / 3, 1e-12);
  EXPECT_NEAR(m.m02, 2.0 / 3, 1e-12);
  EXPECT_NEAR(m.m11, 1.0, 1e-12);
  // Clockwise, every moment changes sign (a hole subtracts).
  const AreaMoments cw = RingMoments(Ring(r.rbegin(), r.rend()), {2, 3});
  EXPECT_NEAR(cw.m00, -2.0, 1e-12);
  EXPECT_NEAR(cw.m11, -1.0, 1e-12);
}

TEST(PolygonOpsTest, GrowMitredPushesCornersAlongTheirBisectors) {
  const Ring square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Ring grown = GrowMitred(square, 0.1);
  ASSERT_EQ(grown.size(), 4u);
  for (const auto& p : grown) {
    EXPECT_NEAR(std::abs(p.x() - 0.5), 0.6, 1e-12);
    EXPECT_NEAR(std::abs(p.y() - 0.5), 0.6, 1e-12);
  }
  // A needle's tip moves by margin / min_cos at most, not by the full mitre.
  const Ring needle{{0, 0}, {10, 0.5}, {0, 1}};
  EXPECT_NEAR((GrowMitred(needle, 0.1)[1] - needle[1]).norm(), 0.1 / 0.2, 1e-12);
  EXPECT_NEAR((GrowMitred(needle, 0.1, 0.5)[1] - needle[1]).norm(), 0.1 / 0.5, 1e-12);
  EXPECT_EQ(GrowMitred({{0, 0}, {1, 0}}, 0.1).size(), 2u);
}

// A regular star with `points` tips at r_tip and valleys at r_valley, turned by `yaw`.
Ring RegularStar(int points, double r_tip, double r_valley, double yaw = 0.0) {
  Ring ring;
  for (int k = 0; k < 2 * points; ++k) {
    const double a = yaw + M_PI * k / points;
    const double r = k % 2 == 0 ? r_tip : r_valley;
    ring.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return ring;
}

Polygon Moved(const Polygon& p, double x, double y, double yaw) {
  return Transformed(p, Pose2(x, y, yaw));
}

TEST(PolygonOpsTest, RotationalSymmetryOrderOfSimpleShapes) {
  const double tol = 0.0005;
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{RegularStar(5, 0.032, 0.014), {}}, tol), 5);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{Gear(0.030, 0.036, 12), {}}, tol), 12);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{LShape(0.07, 0.06, 0.025), {}}, tol), 1);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{Square(0, 0, 0.05), {}}, tol), 4);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{{{0, 0}, {0.08, 0}, {0.08, 0.03}, {0, 0.03}}, {}}, tol),
            2);
  // A hexagon of 20 mm radius is 2.7 mm from round: order 6, not continuous.
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{Circle(0, 0, 0.020, 6), {}}, tol), 6);
  // Anywhere in the plane and at any yaw, clockwise or not: the same order.
  EXPECT_EQ(RotationalSymmetryOrder(Moved(Polygon{RegularStar(5, 0.032, 0.014), {}}, 0.3, -0.2,
                                          0.7), tol), 5);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{Reversed(Gear(0.030, 0.036, 12)), {}}, tol), 12);
}

TEST(PolygonOpsTest, RotationalSymmetryOrderOfACylinderIsContinuous) {
  // 64 points on a 40 mm circle are 0.05 mm from round: any turn fits (order 0).
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{Circle(0.1, 0.2, 0.040, 64), {}}, 0.0005), 0);
  // A ring (a washer) too; with a tolerance under the chords' sagitta it is the 64-gon it is.
  const Polygon washer{Circle(0, 0, 0.040, 64), {Reversed(Circle(0, 0, 0.015, 64))}};
  EXPECT_EQ(RotationalSymmetryOrder(washer, 0.0005), 0);
  EXPECT_EQ(RotationalSymmetryOrder(washer, 1e-6), 64);
}

TEST(PolygonOpsTest, RotationalSymmetryOrderCountsTheHoles) {
  const double tol = 0.0005;
  const Ring gear = Gear(0.030, 0.036, 12);
  // A centred square hole keeps 4 of the 12; an off-centre one keeps none; a round one all 12.
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{gear, {Reversed(Square(0, 0, 0.01))}}, tol), 4);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{gear, {Reversed(Square(0.01, 0, 0.006))}}, tol), 1);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{gear, {Reversed(Circle(0, 0, 0.01, 48))}}, tol), 12);
  // Three equal round holes at 120 deg: order 3 of a round plate.
  Polygon plate{Circle(0, 0, 0.04, 96), {}};
  for (int k = 0; k < 3; ++k)
    plate.holes.push_back(Reversed(Circle(0.02 * std::cos(2 * M_PI * k / 3),
                                          0.02 * std::sin(2 * M_PI * k / 3), 0.005, 12)));
  EXPECT_EQ(RotationalSymmetryOrder(plate, tol), 3);
}

TEST(PolygonOpsTest, RotationalSymmetryOrderHonoursTheTolerance) {
  // A square with one corner pulled out 0.3 mm: a square within 0.5 mm, not within 0.1 mm.
  Ring sq = Square(0, 0, 0.05);
  sq[2] += Eigen::Vector2d(0.0003, 0.0);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{sq, {}}, 0.0005), 4);
  EXPECT_EQ(RotationalSymmetryOrder(Polygon{sq, {}}, 0.0001), 1);
}

TEST(PolygonOpsTest, RotationalSymmetryOrderRejectsBadInput) {
  EXPECT_THROW(RotationalSymmetryOrder(Polygon{Square(0, 0, 0.05), {}}, -1e-3), InputError);
  EXPECT_THROW(RotationalSymmetryOrder(Polygon{{{0, 0}, {1, 0}}, {}}, 1e-3), InputError);
  EXPECT_THROW(RotationalSymmetryOrder(Polygon{{{0, 0}, {1, 0}, {2, 0}}, {}}, 1e-3), InputError);
}

TEST(PolygonOpsTest, AngleModuloSymmetryTakesTheNearestTurn) {
  EXPECT_NEAR(AngleModuloSymmetry(2 * M_PI / 5 + 0.01, 5), 0.01, 1e-12);
  EXPECT_NEAR(AngleModuloSymmetry(-2 * M_PI / 12 * 3 - 0.02, 12), -0.02, 1e-12);
  EXPECT_NEAR(AngleModuloSymmetry(M_PI / 2 + 0.1, 4), 0.1, 1e-12);
  EXPECT_NEAR(AngleModuloSymmetry(M_PI / 2 + 0.1, 1), M_PI / 2 + 0.1, 1e-12);
  EXPECT_NEAR(AngleModuloSymmetry(2 * M_PI - 0.1, 1), -0.1, 1e-12);
  EXPECT_EQ(AngleModuloSymmetry(1.3, 0), 0.0);
  EXPECT_LE(std::abs(AngleModuloSymmetry(M_PI / 5 * 0.999, 5)), M_PI / 5);
  EXPECT_THROW(AngleModuloSymmetry(0.1, -2), InputError);
}

}  // namespace
}  // namespace kittwin::geometry
