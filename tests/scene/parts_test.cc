#include "scene/parts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "geometry/mesh_builders.h"
#include "mesh_io/mesh_io.h"
#include "geometry/polygon_ops.h"

namespace kittwin::scene {
namespace {

using geometry::Polygon;

double PiecesArea(const PartSpec& p) {
  double a = 0;
  for (const auto& piece : p.pieces) a += geometry::SignedArea(piece.outline);
  return a;
}

TEST(PartsTest, OutlinePartIsCentredExtrudedAndSplit) {
  // An L drawn far from the origin.
  Polygon l{{{0.1, 0.1}, {0.17, 0.1}, {0.17, 0.125}, {0.125, 0.125}, {0.125, 0.16}, {0.1, 0.16}},
            {}};
  const PartSpec p = MakePartFromOutline("ell", l, 0.025, 0.04, 0.45, false, "test");
  EXPECT_LT(geometry::Centroid(p.footprint).norm(), 1e-12);
  EXPECT_NEAR(geometry::Area(p.footprint), geometry::Area(l), 1e-15);
  EXPECT_TRUE(geometry::IsClosedManifold(p.mesh));
  EXPECT_NEAR(geometry::SignedVolume(p.mesh), geometry::Area(l) * 0.025, 1e-12);
  EXPECT_NEAR(geometry::Bounds(p.mesh).min().z(), 0.0, 1e-15);
  ASSERT_EQ(p.pieces.size(), 2u);
  EXPECT_NEAR(PiecesArea(p), geometry::Area(l), 1e-12);
  for (const auto& piece : p.pieces) {
    EXPECT_TRUE(geometry::IsConvex(piece.outline));
    EXPECT_EQ(piece.z_min, 0.0);
    EXPECT_EQ(piece.z_max, 0.025);
  }
}

TEST(PartsTest, BadOutlinesAndValuesAreInputErrors) {
  Polygon bowtie{{{0, 0}, {0.05, 0.05}, {0.05, 0}, {0, 0.05}}, {}};
  EXPECT_THROW(MakePartFromOutline("x", bowtie, 0.02, 0.01, 0.4, false, "t"), InputError);
  Polygon sq{{{0, 0}, {0.05, 0}, {0.05, 0.05}, {0, 0.05}}, {}};
  EXPECT_THROW(MakePartFromOutline("x", sq, 0.0, 0.01, 0.4, false, "t"), InputError);
  EXPECT_THROW(MakePartFromOutline("x", sq, 0.02, 0.0, 0.4, false, "t"), InputError);
  // A square is not rotationally symmetric.
  EXPECT_THROW(MakePartFromOutline("x", sq, 0.02, 0.01, 0.4, true, "t"), InputError);
}

TEST(PartsTest, MeshPartTakesItsFootprintFromTheMesh) {
  const PartSpec p =
      MakePartFromMesh("star", geometry::LoadMesh("tests/scenes/meshes/star5.stl", 0.001), 0.025,
                       0.45, false, "star5.stl");
  EXPECT_NEAR(p.height_m, 0.022, 1e-6);
  EXPECT_LT(geometry::Centroid(p.footprint).norm(), 1e-9);
  EXPECT_NEAR(geometry::Bounds(p.mesh).min().z(), 0.0, 1e-9);
  EXPECT_EQ(p.footprint.outer.size(), 10u);
  // Star with tips at 32 mm and valleys at 14 mm: area = 10 * 0.5 * 32 * 14 * sin(36 deg).
  EXPECT_NEAR(geometry::Area(p.footprint), 10 * 0.5 * 0.032 * 0.014 * std::sin(M_PI / 5), 1e-9);
  EXPECT_NEAR(PiecesArea(p), geometry::Area(p.footprint), 1e-12);
  EXPECT_GE(p.pieces.size(), 5u);
}

TEST(PartsTest, PaperSetMatchesTheIssue) {
  const std::vector<PartSpec> parts = LoadPartSet("assets/parts/paper_set.yaml");
  ASSERT_EQ(parts.size(), 7u);
  std::map<std::string, const PartSpec*> by_name;
  for (const PartSpec& p : parts) by_name[p.name] = &p;
  for (const PartSpec& p : parts) {
    const Eigen::AlignedBox2d b = geometry::Bounds(p.footprint);
    const auto axes = geometry::ComputePrincipalAxes(p.footprint);
    SCOPED_TRACE(p.name);
    // Footprints about 40-110 mm, heights 20-40 mm.
    EXPECT_GE(b.sizes().minCoeff(), 0.040);
    EXPECT_LE(b.sizes().maxCoeff(), 0.110);
    EXPECT_GE(p.height_m, 0.020);
    EXPECT_LE(p.height_m, 0.040);
    // Graspable across the minor axis: the 3-finger gripper opens about 155 mm.
    EXPECT_LT(axes.minor_width_m, 0.100);
    // PLA at 1.24 g/cm^3 and 0.5 effective fill.
    EXPECT_NEAR(p.mass_kg, geometry::Area(p.footprint) * p.height_m * 1240 * 0.5, 0.0002);
    EXPECT_TRUE(geometry::IsClosedManifold(p.mesh));
    EXPECT_NEAR(PiecesArea(p), geometry::Area(p.footprint), 1e-12);
  }
  const double a3 = geometry::Area(by_name["No.3"]->footprint);
  EXPECT_TRUE(by_name["No.3"]->rotationally_symmetric);
  for (const PartSpec& p : parts) {
    if (p.name != "No.3") {
      EXPECT_FALSE(p.rotationally_symmetric) << p.name;
    }
    EXPECT_LE(geometry::Area(p.footprint), a3 * 1.0001) << "No.3 is the largest";
  }
  // No.2 and No.5 small and detailed: many outline points.
  for (const char* n : {"No.2", "No.5"}) {
    EXPECT_LE(geometry::Bounds(by_name[n]->footprint).sizes().maxCoeff(), 0.050) << n;
    EXPECT_GE(by_name[n]->footprint.outer.size(), 30u) << n;
  }
  EXPECT_GE(by_name["No.1"]->footprint.outer.size(), 40u);
  // No.4 and No.7: similar shapes (principal-axis aspect within 5 %), clearly different areas.
  const auto ax4 = geometry::ComputePrincipalAxes(by_name["No.4"]->footprint);
  const auto ax7 = geometry::ComputePrincipalAxes(by_name["No.7"]->footprint);
  EXPECT_NEAR(ax4.minor_width_m / ax4.major_width_m, ax7.minor_width_m / ax7.major_width_m, 0.05);
  EXPECT_GT(geometry::Area(by_name["No.4"]->footprint) / geometry::Area(by_name["No.7"]->footprint),
            1.25);
}

TEST(PartsTest, TheFamilyKeyIsOptional) {
  const std::filesystem::path file =
      std::filesystem::path(KITTWIN_BINARY_DIR) / "tests" / "parts_test_family.yaml";
  std::ofstream(file) << "parts:\n"
                         "  - name: a\n    family: gear\n    height_mm: 20\n    mass_g: 20\n"
                         "    friction: 0.45\n    rotationally_symmetric: false\n"
                         "    outline_mm: [[0, 0], [40, 0], [40, 30], [0, 30]]\n"
                         "  - name: b\n    height_mm: 20\n    mass_g: 20\n"
                         "    friction: 0.45\n    rotationally_symmetric: false\n"
                         "    outline_mm: [[0, 0], [40, 0], [40, 30], [0, 30]]\n";
  const std::vector<PartSpec> parts = LoadPartSet(file);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].family, "gear");
  EXPECT_EQ(parts[1].family, "");
  for (const PartSpec& p : LoadPartSet("assets/parts/paper_set.yaml")) EXPECT_EQ(p.family, "");
}

TEST(PartsTest, RoundnessOfACircleAndOfASquare) {
  Polygon c;
  for (int k = 0; k < 64; ++k)
    c.outer.emplace_back(0.04 * std::cos(2 * M_PI * k / 64), 0.04 * std::sin(2 * M_PI * k / 64));
  EXPECT_NEAR(RoundnessError(c), 0.04 * (1 - std::cos(M_PI / 64)), 1e-12);  // chord sag
  Polygon sq{{{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}}, {}};
  EXPECT_NEAR(RoundnessError(sq), 0.02 * std::sqrt(2.0) - 0.02, 1e-12);
}

}  // namespace
}  // namespace kittwin::scene
