#include "mesh_io/mesh_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "geometry/mesh_builders.h"
#include "geometry/polygon_ops.h"
#include "../geometry/test_shapes.h"

namespace kittwin::geometry {
namespace {

using testing::Circle;
using testing::Gear;
using testing::LShape;
using testing::Reversed;

std::filesystem::path TempDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kittwin_mesh_io_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

double SymmetricDifferenceArea(const Polygon& a, const Polygon& b) {
  double s = 0;
  for (const auto& p : Difference({a}, {b})) s += Area(p);
  for (const auto& p : Difference({b}, {a})) s += Area(p);
  return s;
}

class MeshIoTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshIoTest, RoundTripKeepsTheSolid) {
  const Polygon gear{Gear(0.03, 0.04, 9), {Reversed(Circle(0, 0, 0.01, 20))}};
  const TriangleMesh m = Extrude(gear, 0.0, 0.025);
  const auto path = TempDir() / ("gear" + GetParam());
  SaveMesh(m, path, 1000.0);  // millimetres in the file
  const TriangleMesh back = LoadMesh(path, 0.001);
  EXPECT_EQ(back.triangles.size(), m.triangles.size());
  EXPECT_EQ(back.vertices.size(), m.vertices.size());  // welded again
  EXPECT_TRUE(IsClosedManifold(back));
  // Float files: relative precision ~1e-7 of millimetre values.
  EXPECT_NEAR(SignedVolume(back), SignedVolume(m), 1e-6 * SignedVolume(m));
  const Eigen::AlignedBox3d b0 = Bounds(m), b1 = Bounds(back);
  EXPECT_LT((b0.min() - b1.min()).norm(), 1e-8);
  EXPECT_LT((b0.max() - b1.max()).norm(), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshIoTest, ::testing::Values(".stl", ".obj", ".ply"));

TEST(MeshIoErrorsTest, MissingAndBadFilesAreInputErrors) {
  EXPECT_THROW(LoadMesh("/nonexistent/part.stl"), InputError);
  const auto bad = TempDir() / "bad.stl";
  std::ofstream(bad) << "this is not a mesh";
  EXPECT_THROW(LoadMesh(bad), InputError);
  EXPECT_THROW(SaveMesh(MakeBox({1, 1, 1}), TempDir() / "x.xyz"), InputError);
  try {
    LoadMesh("/nonexistent/part.stl");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/part.stl"), std::string::npos);
  }
}

TEST(FootprintTest, FootprintOfAnExtrusionIsItsOutline) {
  const std::vector<Polygon> shapes{
      Polygon{LShape(0.09, 0.06, 0.025), {}},
      Polygon{Gear(0.03, 0.04, 12), {Reversed(Circle(0.002, 0, 0.01, 24))}},
  };
  for (const Polygon& p : shapes) {
    const Polygon f = FootprintOfMesh(Extrude(p, 0, 0.03));
    // Clipper's 10 nm grid: area errors ~ perimeter x 1e-8 m.
    EXPECT_NEAR(Area(f), Area(p), 1e-9);
    EXPECT_EQ(f.holes.size(), p.holes.size());
    EXPECT_LT(SymmetricDifferenceArea(f, p), 1e-9);
  }
  // A cylinder standing up: footprint is its n-gon; lying down: a rectangle.
  TriangleMesh cyl = MakeCylinder(0.04, 0.03, 48);
  EXPECT_NEAR(Area(FootprintOfMesh(cyl)), 0.5 * 48 * 0.0016 * std::sin(2 * M_PI / 48), 1e-9);
  Transform(cyl, PoseFromXyzRpy(0, 0, 0, M_PI / 2, 0, 0));
  EXPECT_NEAR(Area(FootprintOfMesh(cyl)), 0.08 * 0.03, 1e-9);
}

TEST(FootprintTest, FootprintSurvivesAFileRoundTrip) {
  const Polygon l{LShape(0.09, 0.06, 0.025), {}};
  const auto path = TempDir() / "l.stl";
  SaveMesh(Extrude(l, 0, 0.03), path, 1000.0);
  const Polygon f = FootprintOfMesh(LoadMesh(path, 0.001));
  EXPECT_NEAR(Area(f), Area(l), 1e-9);
  EXPECT_LT(SymmetricDifferenceArea(f, l), 1e-9);
}

}  // namespace
}  // namespace kittwin::geometry
