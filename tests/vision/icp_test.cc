// ICP on artificial clouds from outlines: the robust mode recovers the rotation of a pocket
// relative to its part at any angle; the paper's single start locks into a wrong minimum for
// large rotations of an L; a round part is flagged symmetric with angle 0.
#include "vision/icp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "synthetic_scene.h"

namespace kittwin::vision {
namespace {

std::vector<Eigen::Vector2d> V(const testing::Ring& r) { return {r.begin(), r.end()}; }

testing::Ring L() {
  return testing::Transform({{0, 0}, {0.09, 0}, {0.09, 0.03}, {0.03, 0.03}, {0.03, 0.06}, {0, 0.06}},
                            -0.035, -0.022, 0);
}

TEST(IcpTest, RobustRecoversAnyRotation) {
  const auto part = L();
  const auto pocket = testing::Offset(part, 0.00225);
  for (double deg = -175; deg < 180; deg += 25) {
    const double a = deg * M_PI / 180;
    const auto r = Icp().Align(V(testing::Transform(part, 0.4, 0.1, 0.2)),
                               V(testing::Transform(pocket, -0.3, 0.5, 0.2 + a)), IcpMode::kRobust);
    EXPECT_NEAR(std::remainder(r.angle_rad - a, 2 * M_PI), 0, 0.2 * M_PI / 180) << deg;
    EXPECT_FALSE(r.symmetric);
    EXPECT_LT(r.rms_m, 0.0005);
  }
}

TEST(IcpTest, PaperModeCanLockInALocalMinimum) {
  const auto part = L();
  const auto pocket = testing::Offset(part, 0.00225);
  int wrong = 0, right_small = 0;
  for (double deg = -170; deg <= 170; deg += 20) {
    const double a = deg * M_PI / 180;
    const auto r = Icp().Align(V(part), V(testing::Transform(pocket, 0, 0, a)), IcpMode::kPaper);
    const bool ok = std::abs(std::remainder(r.angle_rad - a, 2 * M_PI)) < 0.02;
    if (!ok) ++wrong;
    if (ok && std::abs(deg) <= 30) ++right_small;
  }
  EXPECT_GT(wrong, 0);          // the paper's 9 angle errors
  EXPECT_EQ(right_small, 4);    // small rotations (+-10, +-30 deg) are fine
}

TEST(IcpTest, RoundPartIsSymmetricWithAngleZero) {
  testing::Ring circle;
  for (int i = 0; i < 90; ++i) circle.emplace_back(0.045 * std::cos(i * M_PI / 45), 0.045 * std::sin(i * M_PI / 45));
  const auto pocket = testing::Offset(circle, 0.00225);
  for (IcpMode mode : {IcpMode::kPaper, IcpMode::kRobust}) {
    const auto r = Icp().Align(V(circle), V(testing::Transform(pocket, 0.2, 0, 0.7)), mode);
    EXPECT_TRUE(r.symmetric);
    EXPECT_EQ(r.angle_rad, 0.0);
  }
}

TEST(IcpTest, GrowOutlineAndResample) {
  const testing::Ring sq{{0, 0}, {0.04, 0}, {0.04, 0.04}, {0, 0.04}};
  const auto g = GrowOutline(V(sq), 0.002);
  std::vector<Eigen::Vector3d> g3;
  for (const auto& p : g) g3.emplace_back(p.x(), p.y(), 0);
  double a = 0;
  for (size_t i = 0; i < g.size(); ++i) a += g[i].x() * g[(i + 1) % g.size()].y() - g[(i + 1) % g.size()].x() * g[i].y();
  a = std::abs(a) / 2;
  // Exact grown area: 0.04^2 + 4 * 0.04 * 0.002 + pi 0.002^2; the traced raster sits half a cell
  // inside.
  EXPECT_NEAR(a, 0.0016 + 0.00032 + M_PI * 4e-6, 6e-5);
  const auto pts = ResampleClosed(V(sq), 0.001);
  EXPECT_EQ(pts.size(), 160u);
}

TEST(IcpTest, DegenerateInput) {
  const auto r = Icp().Align({{0, 0}}, V(L()), IcpMode::kRobust);
  EXPECT_FALSE(std::isfinite(r.rms_m));
  EXPECT_THROW(ParseIcpMode("fast"), InputError);
}

}  // namespace
}  // namespace kittwin::vision
