#include "geometry/mesh_builders.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "geometry/polygon_ops.h"
#include "test_shapes.h"

namespace kittwin::geometry {
namespace {

using testing::Circle;
using testing::Gear;
using testing::LShape;
using testing::Reversed;
using testing::Square;

// Every triangle's normal points away from the solid: a point just outside along the normal
// from the triangle's centre is outside the extruded polygon or above/below it.
void ExpectOutwardNormals(const TriangleMesh& mesh, const Polygon& polygon, double z0, double z1) {
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d centre = (a + b + c) / 3;
    const Eigen::Vector3d out = centre + 1e-5 * n, in = centre - 1e-5 * n;
    auto inside = [&](const Eigen::Vector3d& p) {
      return p.z() > z0 && p.z() < z1 && Contains(polygon, p.head<2>());
    };
    EXPECT_FALSE(inside(out)) << "normal points inward";
    EXPECT_TRUE(inside(in)) << "normal does not point outward";
  }
}

TEST(MeshBuildersTest, ExtrudedShapesAreClosedWithOutwardNormals) {
  const std::vector<Polygon> shapes{
      Polygon{Square(0, 0, 0.05), {}},
      Polygon{LShape(0.09, 0.06, 0.025), {}},
      Polygon{Gear(0.03, 0.04, 10), {Reversed(Circle(0, 0, 0.01, 24))}},
      // Input orientation does not matter.
      Polygon{Reversed(Square(0, 0, 0.05)), {Square(0, 0, 0.02)}},
  };
  for (const Polygon& p : shapes) {
    const TriangleMesh m = Extrude(p, 0.01, 0.035);
    EXPECT_TRUE(IsClosedManifold(m));
    EXPECT_NEAR(SignedVolume(m), Area(p) * 0.025, 1e-12);
    ExpectOutwardNormals(m, Normalized(p), 0.01, 0.035);
    const Eigen::AlignedBox3d b = Bounds(m);
    EXPECT_NEAR(b.min().z(), 0.01, 1e-15);
    EXPECT_NEAR(b.max().z(), 0.035, 1e-15);
  }
  EXPECT_THROW(Extrude(shapes[0], 0.02, 0.02), InputError);
}

TEST(MeshBuildersTest, PrimitivesHaveTheirVolumes) {
  const TriangleMesh box = MakeBox({0.1, 0.2, 0.3});
  EXPECT_TRUE(IsClosedManifold(box));
  EXPECT_NEAR(SignedVolume(box), 0.006, 1e-15);
  EXPECT_LT((Bounds(box).center()).norm(), 1e-15);

  const int n = 64;
  const TriangleMesh cyl = MakeCylinder(0.04, 0.03, n);
  EXPECT_TRUE(IsClosedManifold(cyl));
  // Inscribed n-gon prism: (n/2) r^2 sin(2 pi / n) h.
  EXPECT_NEAR(SignedVolume(cyl), 0.5 * n * 0.04 * 0.04 * std::sin(2 * M_PI / n) * 0.03, 1e-12);
  EXPECT_NEAR(Bounds(cyl).min().z(), -0.015, 1e-15);

  const TriangleMesh sphere = MakeSphere(0.05, 48);
  EXPECT_TRUE(IsClosedManifold(sphere));
  const double v = SignedVolume(sphere);
  EXPECT_GT(v, 0);
  EXPECT_NEAR(v, 4.0 / 3 * M_PI * std::pow(0.05, 3), 0.01 * 4.0 / 3 * M_PI * std::pow(0.05, 3));
}

TEST(MeshBuildersTest, TransformAndAppend) {
  TriangleMesh a = MakeBox({0.1, 0.1, 0.1});
  TriangleMesh b = MakeBox({0.1, 0.1, 0.1});
  Transform(b, PoseFromXyzRpy(1, 0, 0, 0, 0, 0.3));
  Append(a, b);
  EXPECT_TRUE(IsClosedManifold(a));
  EXPECT_NEAR(SignedVolume(a), 0.002, 1e-15);
  EXPECT_NEAR(Bounds(a).max().x(), 1 + 0.05 * (std::cos(0.3) + std::sin(0.3)), 1e-12);
}

TEST(MeshBuildersTest, PrismMesh) {
  ConvexPrism prism{Square(0, 0, 0.02), 0.0, 0.01};
  const TriangleMesh m = PrismMesh(prism);
  EXPECT_TRUE(IsClosedManifold(m));
  EXPECT_NEAR(SignedVolume(m), 4e-6, 1e-15);
}

}  // namespace
}  // namespace kittwin::geometry
