#include "scene/layout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "geometry/polygon_ops.h"

namespace kittwin::scene {
namespace {

TEST(LayoutTest, PaperLayoutsAreValid) {
  const Scene s = LoadScene("scenes/paper_cell.yaml");
  double min_yaw = 1e9, max_yaw = -1e9;
  for (int i = 0; i < 60; ++i) {
    Rng rng = Rng::ForIteration(s.seed, i).Derive("layout");
    const Layout L = SampleLayout(s, rng);
    EXPECT_EQ(CheckLayout(s, L, 0.03 - 1e-4), "") << "iteration " << i;
    const double yaw = Yaw(L.X_WB);
    min_yaw = std::min(min_yaw, yaw), max_yaw = std::max(max_yaw, yaw);
    // Every pocket pose is the box pose times the pocket's pose in the box.
    for (size_t p = 0; p < s.parts.size(); ++p) {
      const Pose X_WH = PocketPoseInWorld(s, L, static_cast<int>(p));
      EXPECT_TRUE(X_WH.isApprox(L.X_WB * s.box.pockets[PocketOfPart(s, static_cast<int>(p))].X_BH));
      EXPECT_NEAR(X_WH.translation().z(), s.box.size_m.z(), 1e-12);
    }
  }
  // Box yaws spread over the allowed range.
  EXPECT_LT(min_yaw, -20 * M_PI / 180);
  EXPECT_GT(max_yaw, 20 * M_PI / 180);
}

TEST(LayoutTest, SameRngSameLayoutDifferentIterationsDiffer) {
  const Scene s = LoadScene("tests/scenes/other_parts.yaml");
  Rng a(42), b(42), c(43);
  const Layout la = SampleLayout(s, a), lb = SampleLayout(s, b), lc = SampleLayout(s, c);
  for (size_t i = 0; i < s.parts.size(); ++i) {
    EXPECT_EQ(la.X_WP[i].matrix(), lb.X_WP[i].matrix());  // bit for bit
    EXPECT_FALSE(la.X_WP[i].isApprox(lc.X_WP[i]));
  }
  EXPECT_EQ(la.X_WB.matrix(), lb.X_WB.matrix());
  EXPECT_EQ(CheckLayout(s, lc, 0.03 - 1e-4), "");
}

TEST(LayoutTest, CheckLayoutFindsViolations) {
  const Scene s = LoadScene("tests/scenes/minimal.yaml");
  Rng rng(1);
  Layout L = SampleLayout(s, rng);
  ASSERT_EQ(CheckLayout(s, L, 0.03 - 1e-4), "");
  Layout overlap = L;
  overlap.X_WP[1] = overlap.X_WP[0];
  EXPECT_NE(CheckLayout(s, overlap, 0.03), "");
  Layout outside = L;
  outside.X_WP[0].translation().x() = 2.0;
  EXPECT_NE(CheckLayout(s, outside, 0.03), "");
  Layout box_out = L;
  box_out.X_WB.translation().y() = -0.4;
  EXPECT_NE(CheckLayout(s, box_out, 0.03), "");
}

TEST(LayoutTest, ImpossibleAreaIsAnInputError) {
  Scene s = LoadScene("tests/scenes/minimal.yaml");
  s.parts_area.max_xy = s.parts_area.min_xy + Eigen::Vector2d(0.09, 0.09);
  Rng rng(3);
  LayoutOptions o;
  o.restarts = 3;
  o.attempts_per_part = 20;
  EXPECT_THROW(SampleLayout(s, rng, o), InputError);
}

}  // namespace
}  // namespace kittwin::scene
