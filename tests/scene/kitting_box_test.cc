#include "scene/kitting_box.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "geometry/mesh_builders.h"
#include "geometry/polygon_ops.h"
#include "scene/parts.h"

namespace kittwin::scene {
namespace {

using geometry::Polygon;
using geometry::Ring;

Polygon InBox(const Polygon& p, const Pose& X_BA) {
  const double yaw = Yaw(X_BA);
  return geometry::Transformed(
      p, geometry::Pose2(X_BA.translation().x(), X_BA.translation().y(), yaw));
}

// Points along every edge of every ring (n per edge, plus the vertices).
std::vector<Eigen::Vector2d> Samples(const Polygon& p, int n) {
  std::vector<Eigen::Vector2d> out;
  std::vector<const Ring*> rings{&p.outer};
  for (const Ring& h : p.holes) rings.push_back(&h);
  for (const Ring* r : rings)
    for (size_t i = 0; i < r->size(); ++i)
      for (int k = 0; k < n; ++k)
        out.push_back((*r)[i] + ((*r)[(i + 1) % r->size()] - (*r)[i]) * k / n);
  return out;
}

double Distance(const Polygon& a, const Polygon& b) {
  double d = 1e300;
  for (const auto& p : Samples(a, 4)) d = std::min(d, geometry::DistanceToBoundary(b, p));
  for (const auto& p : Samples(b, 4)) d = std::min(d, geometry::DistanceToBoundary(a, p));
  return d;
}

std::vector<PartSpec> OtherShapes() {
  std::vector<PartSpec> parts;
  parts.push_back(MakePartFromOutline("tee",
                                      Polygon{{{-0.04, 0},
                                               {0.04, 0},
                                               {0.04, 0.022},
                                               {0.011, 0.022},
                                               {0.011, 0.072},
                                               {-0.011, 0.072},
                                               {-0.011, 0.022},
                                               {-0.04, 0.022}},
                                              {}},
                                      0.024, 0.04, 0.45, false, "tee"));
  parts.push_back(MakePartFromOutline(
      "frame",
      Polygon{{{0, 0}, {0.06, 0}, {0.06, 0.05}, {0, 0.05}},
              {{{0.015, 0.015}, {0.015, 0.035}, {0.045, 0.035}, {0.045, 0.015}}}},
      0.03, 0.04, 0.45, false, "frame"));
  Polygon disc;
  for (int k = 0; k < 48; ++k)
    disc.outer.emplace_back(0.03 * std::cos(2 * M_PI * k / 48), 0.03 * std::sin(2 * M_PI * k / 48));
  parts.push_back(MakePartFromOutline("disc", disc, 0.02, 0.03, 0.45, true, "disc"));
  return parts;
}

// The properties every generated box must have.
void ExpectValidBox(const std::vector<PartSpec>& parts, const BoxOptions& o) {
  const BoxSpec box = MakeKittingBox(parts, o);
  ASSERT_EQ(box.pockets.size(), parts.size());
  const double d = o.clearance_m / 2;
  const double below = o.arc_tolerance_m + o.simplify_tolerance_m + 1e-7;
  const double above = o.simplify_tolerance_m + 1e-7;
  const double hx = box.size_m.x() / 2, hy = box.size_m.y() / 2;
  const Polygon plate{{{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}, {}};
  double max_depth = 0;
  std::vector<Polygon> pockets_B;
  for (size_t i = 0; i < parts.size(); ++i) {
    const Pocket& k = box.pockets[i];
    SCOPED_TRACE(parts[i].name);
    EXPECT_EQ(k.part, static_cast<int>(i));
    EXPECT_NEAR(k.depth_m, o.depth_fraction * parts[i].height_m, 1e-12);
    max_depth = std::max(max_depth, k.depth_m);
    // H at the pocket outline's centroid, on the top face.
    EXPECT_LT(geometry::Centroid(k.outline).norm(), 1e-9);
    EXPECT_NEAR(k.X_BH.translation().z(), box.size_m.z(), 1e-12);
    // The seated part: X_HP on the floor; every point of the pocket wall is clearance/2 from it.
    EXPECT_NEAR(k.X_HP.translation().z(), -k.depth_m, 1e-12);
    const Polygon pocket = InBox(k.outline, k.X_BH);
    const Polygon part = InBox(parts[i].footprint, k.X_BH * k.X_HP);
    for (const auto& p : Samples(pocket, 3)) {
      EXPECT_FALSE(geometry::Contains(part, p) && geometry::DistanceToBoundary(part, p) > 1e-9);
      const double g = geometry::DistanceToBoundary(part, p);
      EXPECT_GE(g, d - below);
      EXPECT_LE(g, d + above);
    }
    // Every point of the part is at least the gap from the pocket's wall (more near the part's
    // concave corners, where the offset is sharp).
    for (const auto& p : Samples(part, 3)) {
      EXPECT_TRUE(geometry::Contains(pocket, p));
      EXPECT_GE(geometry::DistanceToBoundary(pocket, p), d - below);
    }
    // The seated part is inside its pocket; the same part moved by the full gap is not.
    EXPECT_TRUE(geometry::RingInside(part.outer, Polygon{pocket.outer, {}}));
    const Polygon shifted =
        InBox(parts[i].footprint, PoseFromXyzRpy(d + 0.001, 0, 0, 0, 0, 0) * k.X_BH * k.X_HP);
    EXPECT_FALSE(geometry::RingInside(shifted.outer, Polygon{pocket.outer, {}}));
    // Inside the plate with a full wall to the rim.
    for (const auto& p : pocket.outer) {
      EXPECT_LE(std::abs(p.x()), hx - o.wall_m + 1e-9);
      EXPECT_LE(std::abs(p.y()), hy - o.wall_m + 1e-9);
    }
    pockets_B.push_back(pocket);
  }
  EXPECT_NEAR(box.size_m.z(), o.floor_m + max_depth, 1e-12);
  // Pockets are at least a wall apart.
  for (size_t i = 0; i < pockets_B.size(); ++i)
    for (size_t j = i + 1; j < pockets_B.size(); ++j)
      EXPECT_GE(Distance(Polygon{pockets_B[i].outer, {}}, Polygon{pockets_B[j].outer, {}}),
                o.wall_m - 1e-9)
          << i << " " << j;

  // Pieces: convex prisms inside the plate that, with the pockets, tile it at every height.
  double volume = 0;
  for (const auto& piece : box.pieces) {
    EXPECT_TRUE(geometry::IsConvex(piece.outline));
    EXPECT_GE(piece.z_min, -1e-12);
    EXPECT_LE(piece.z_max, box.size_m.z() + 1e-12);
    EXPECT_TRUE(geometry::RingInside(piece.outline, plate));
    volume += geometry::SignedArea(piece.outline) * (piece.z_max - piece.z_min);
  }
  double pocket_volume = 0;
  for (size_t i = 0; i < parts.size(); ++i)
    pocket_volume += geometry::Area(box.pockets[i].outline) * box.pockets[i].depth_m;
  // Clipper's 10 nm grid: relative area errors ~1e-8.
  EXPECT_NEAR(volume, box.size_m.prod() - pocket_volume, 1e-7 * box.size_m.prod());
  for (double z :
       {o.floor_m * 0.5, box.size_m.z() - 0.5 * max_depth * 0.05, box.size_m.z() - 1e-4}) {
    // At height z: the pieces' cross sections do not overlap, and with the pockets open at z
    // they cover the plate exactly.
    std::vector<Polygon> solid;
    double area = 0;
    for (const auto& piece : box.pieces) {
      if (piece.z_min < z && z < piece.z_max) {
        solid.push_back(Polygon{piece.outline, {}});
        area += geometry::SignedArea(piece.outline);
      }
    }
    double open = 0;
    std::vector<Polygon> open_pockets;
    for (size_t i = 0; i < parts.size(); ++i) {
      if (z > box.size_m.z() - box.pockets[i].depth_m) {
        open += geometry::Area(pockets_B[i]);
        open_pockets.push_back(pockets_B[i]);
      }
    }
    SCOPED_TRACE("z = " + std::to_string(z));
    EXPECT_NEAR(area + open, geometry::Area(plate), 1e-7 * geometry::Area(plate));
    double u = 0;
    for (const auto& p : geometry::Union(solid)) u += geometry::Area(p);
    EXPECT_NEAR(u, area, 1e-7 * area);  // no overlaps
    // No piece intrudes into an open pocket.
    for (const auto& p : geometry::Intersection(solid, open_pockets))
      EXPECT_LT(geometry::Area(p), 1e-10);
  }
  // The visual mesh spans the plate.
  const Eigen::AlignedBox3d b = geometry::Bounds(box.mesh);
  EXPECT_NEAR(b.min().z(), 0.0, 1e-12);
  EXPECT_NEAR(b.max().z(), box.size_m.z(), 1e-12);
  EXPECT_NEAR(b.sizes().x(), box.size_m.x(), 1e-9);
}

TEST(KittingBoxTest, PaperSetBox) {
  ExpectValidBox(LoadPartSet("assets/parts/paper_set.yaml"), BoxOptions{});
}

TEST(KittingBoxTest, OtherShapesWithHolesAndOtherOptions) {
  BoxOptions o;
  o.clearance_m = 0.003;
  o.depth_fraction = 0.7;
  o.wall_m = 0.015;
  o.floor_m = 0.005;
  ExpectValidBox(OtherShapes(), o);
  o.tile_m = 0.012;  // tiles keep the partition exact
  o.align_pockets = false;
  ExpectValidBox(OtherShapes(), o);
}

TEST(KittingBoxTest, OnePartAndZeroClearance) {
  auto parts = OtherShapes();
  parts.resize(1);
  BoxOptions o;
  o.clearance_m = 0.0;
  ExpectValidBox(parts, o);
  const BoxSpec box = MakeKittingBox(parts, o);
  const Eigen::AlignedBox2d b = geometry::Bounds(box.pockets[0].outline);
  EXPECT_NEAR(box.size_m.x(), b.sizes().x() + 2 * o.wall_m, 1e-9);
}

TEST(KittingBoxTest, IslandsOfHoledPartsStandInThePocket) {
  const BoxSpec box = MakeKittingBox(OtherShapes(), BoxOptions{});
  const Pocket& k = box.pockets[1];  // the frame
  ASSERT_EQ(k.outline.holes.size(), 1u);
  // Hole 30 x 20 mm shrinks by 2.25 mm a side.
  EXPECT_NEAR(std::abs(geometry::SignedArea(k.outline.holes[0])), 0.0255 * 0.0155, 1e-9);
}

TEST(KittingBoxTest, BadOptionsAreInputErrors) {
  BoxOptions o;
  EXPECT_THROW(MakeKittingBox({}, o), InputError);
  o.depth_fraction = 1.0;
  EXPECT_THROW(MakeKittingBox(OtherShapes(), o), InputError);
  o = BoxOptions{};
  o.wall_m = 0.0;
  EXPECT_THROW(MakeKittingBox(OtherShapes(), o), InputError);
}

}  // namespace
}  // namespace kittwin::scene
