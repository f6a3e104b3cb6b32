#include "scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "geometry/polygon_ops.h"

namespace kittwin::scene {
namespace {

constexpr double kDeg = M_PI / 180;

// Pixel of a world point seen from X_WC with intrinsics K (false if behind the camera).
bool Project(const CameraIntrinsics& K, const Pose& X_WC, const Eigen::Vector3d& p_W,
             Eigen::Vector2d& uv) {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  if (p_C.z() <= 0) return false;
  uv = {K.fx * p_C.x() / p_C.z() + K.cx, K.fy * p_C.y() / p_C.z() + K.cy};
  return true;
}

TEST(SceneTest, PaperCellHoldsTheCell) {
  const Scene s = LoadScene("scenes/paper_cell.yaml");
  EXPECT_EQ(s.name, "paper_cell");
  EXPECT_EQ(s.iterations, 50);
  EXPECT_EQ(s.backend, "sim");
  EXPECT_TRUE(s.X_WR.isApprox(Pose::Identity()));
  EXPECT_NEAR(s.table_top_z(), 0.0, 1e-15);
  EXPECT_EQ(s.arm_urdf.filename(), "ur10.urdf");
  EXPECT_EQ(s.gripper_urdf.filename(), "robotiq_3f.urdf");
  ASSERT_EQ(s.parts.size(), 7u);
  EXPECT_EQ(s.box.pockets.size(), 7u);
  EXPECT_NEAR(s.box.clearance_m, 0.0045, 1e-12);
  EXPECT_NEAR(s.box.depth_fraction, 0.55, 1e-12);
  // Camera: 57.5 x 45 degrees, principal point at the centre, mount from CONTRACTS.md.
  const CameraSpec& c = s.camera;
  EXPECT_EQ(c.K.width, 640);
  EXPECT_EQ(c.K.height, 480);
  EXPECT_NEAR(2 * std::atan(320 / c.K.fx) / kDeg, 57.5, 0.05);
  EXPECT_NEAR(2 * std::atan(240 / c.K.fy) / kDeg, 45.0, 0.05);
  EXPECT_NEAR(c.K.cx, 319.5, 1e-12);
  EXPECT_NEAR(c.K.cy, 239.5, 1e-12);
  EXPECT_LT((c.X_FC.translation() - Eigen::Vector3d(0, 0.095, 0.035)).norm(), 1e-12);
  EXPECT_TRUE(c.X_FC.linear().isApprox(Eigen::Matrix3d::Identity()));
  EXPECT_NEAR(c.min_range_m, 0.35, 1e-12);
  EXPECT_NEAR(c.max_range_m, 1.4, 1e-12);
  EXPECT_NEAR(c.baseline_m, 0.075, 1e-12);
  EXPECT_TRUE(c.noise.enabled && c.noise.quantization && c.noise.axial && c.noise.lateral &&
              c.noise.shadows);
  // Stage sections are flattened text for their consumers.
  EXPECT_EQ(s.vision.values().at("near_cut_m"), "0.55");
  EXPECT_EQ(s.vision.values().at("beyond_first_m"), "0.15");
  EXPECT_EQ(s.planning.values().at("planner"), "RRTConnect");
  EXPECT_TRUE(s.physics.Has("step_s"));
}

TEST(SceneTest, OverviewsSeeTheirWholeAreaAndLookStraightDown) {
  const Scene s = LoadScene("scenes/paper_cell.yaml");
  struct Case {
    const char* view;
    const Area* area;
    double height;
  };
  for (const Case& k :
       {Case{"parts_overview", &s.parts_area, 0.80}, Case{"box_overview", &s.box_area, 0.80},
        Case{"close_top", &s.parts_area, 0.62}}) {
    SCOPED_TRACE(k.view);
    const View* v = s.FindView(k.view);
    ASSERT_NE(v, nullptr);
    EXPECT_NEAR(v->X_WC.linear().col(2).z(), -1.0, 1e-12);  // straight down
    EXPECT_NEAR(v->X_WC.translation().z(), k.height, 1e-12);
    EXPECT_LT((v->X_WC.translation().head<2>() - k.area->center()).norm(), 1e-9);
    EXPECT_NEAR(v->X_WC.linear().determinant(), 1.0, 1e-12);
    if (std::string(k.view) == "close_top") continue;  // a close look need not see everything
    for (double x : {k.area->min_xy.x(), k.area->max_xy.x()}) {
      for (double y : {k.area->min_xy.y(), k.area->max_xy.y()}) {
        Eigen::Vector2d uv;
        ASSERT_TRUE(Project(s.camera.K, v->X_WC, {x, y, 0.0}, uv));
        EXPECT_GE(uv.x(), 0);
        EXPECT_LE(uv.x(), s.camera.K.width);
        EXPECT_GE(uv.y(), 0);
        EXPECT_LE(uv.y(), s.camera.K.height);
      }
    }
  }
  EXPECT_EQ(s.FindView("nope"), nullptr);
}

TEST(SceneTest, MinimalSceneFlattensNestedParameters) {
  const Scene s = LoadScene("tests/scenes/minimal.yaml");
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_FALSE(s.camera.noise.axial);
  EXPECT_EQ(s.vision.values().at("nested.a"), "1");
  EXPECT_EQ(s.vision.values().at("nested.b"), "0.1,0.2,0.3");
  EXPECT_TRUE(s.strategy.values().empty());
  // Where each key came from is kept for the consumer's messages.
  try {
    s.vision.Double("nested.b", 0, 0, 1);
    FAIL() << "a list is not a number";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tests/scenes/minimal.yaml: vision (line 60)"),
              std::string::npos)
        << e.what();
  }
}

TEST(SceneTest, OtherPartsSceneGetsItsOwnBox) {
  const Scene s = LoadScene("tests/scenes/other_parts.yaml");
  ASSERT_EQ(s.parts.size(), 5u);
  EXPECT_EQ(s.parts[4].name, "star");
  EXPECT_EQ(s.parts[4].source.filename(), "star5.stl");
  EXPECT_NEAR(s.parts[4].height_m, 0.022, 1e-6);
  EXPECT_EQ(s.parts[1].footprint.holes.size(), 1u);
  ASSERT_EQ(s.box.pockets.size(), 5u);
  for (size_t i = 0; i < s.parts.size(); ++i) {
    // Pocket area = part area grown by clearance/2 (Steiner for the convex hexagon).
    EXPECT_GT(geometry::Area(s.box.pockets[i].outline), geometry::Area(s.parts[i].footprint));
  }
}

TEST(SceneTest, UrdfsMayBeOptionalForSceneOnlyTests) {
  LoadOptions o;
  o.require_urdfs = false;
  EXPECT_NO_THROW(LoadScene("tests/scenes/broken/missing_file.yaml", o));
  EXPECT_THROW(LoadScene("tests/scenes/broken/missing_file.yaml"), InputError);
}

}  // namespace
}  // namespace kittwin::scene
