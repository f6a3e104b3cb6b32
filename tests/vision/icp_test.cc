// ICP on artificial clouds from outlines: the robust mode recovers the rotation of a pocket
// relative to its part at any angle; the paper's single start locks into a wrong minimum for
// large rotations of an L; a round part is flagged symmetric with angle 0; a hexagon's
// through-hole and its pocket's pin tell apart the six turns its outer outline fits at.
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

// A hexagon 70 mm across corners with an off-centre 18 mm square hole; its pocket is the region
// grown by the clearance: the outline grown, the hole shrunk (the pin standing in the pocket).
testing::Ring Hexagon() {
  testing::Ring r;
  for (int k = 0; k < 6; ++k) r.emplace_back(0.035 * std::cos(k * M_PI / 3), 0.035 * std::sin(k * M_PI / 3));
  return r;
}
const testing::Ring kHexHole{{0, -0.009}, {0.018, -0.009}, {0.018, 0.009}, {0, 0.009}};

std::vector<std::vector<Eigen::Vector2d>> Loops(const testing::Ring& r) { return {V(r)}; }

TEST(IcpTest, HolesTellApartTheTurnsOfASymmetricOutline) {
  const auto pocket = testing::Offset(Hexagon(), 0.00225);
  const auto pin = testing::Offset(kHexHole, -0.00225);
  int outer_only_wrong = 0;
  for (double deg = -170; deg < 180; deg += 20) {
    const double a = deg * M_PI / 180;
    const auto part_W = V(testing::Transform(Hexagon(), 0.4, 0.1, 0.3));
    const auto hole_in_part_W = Loops(testing::Transform(kHexHole, 0.4, 0.1, 0.3));
    const auto pocket_W = V(testing::Transform(pocket, -0.3, 0.5, 0.3 + a));
    const auto pin_W = Loops(testing::Transform(pin, -0.3, 0.5, 0.3 + a));
    const auto r = Icp().Align(part_W, pocket_W, IcpMode::kRobust, hole_in_part_W, pin_W);
    EXPECT_NEAR(std::remainder(r.angle_rad - a, 2 * M_PI), 0, 0.5 * M_PI / 180) << deg;
    EXPECT_FALSE(r.symmetric);
    EXPECT_GT(r.inner_points, 40);
    EXPECT_LT(r.rms_m, 0.0005);
    // The outer outline alone fits at every sixth of a turn: right only modulo 60 degrees.
    const auto o = Icp().Align(part_W, pocket_W, IcpMode::kRobust);
    EXPECT_NEAR(std::remainder(o.angle_rad - a, M_PI / 3), 0, 0.5 * M_PI / 180) << deg;
    EXPECT_EQ(o.inner_points, 0);
    if (std::abs(std::remainder(o.angle_rad - a, 2 * M_PI)) > 0.1) ++outer_only_wrong;
    // Paper mode ignores the holes.
    const auto pp = Icp().Align(part_W, pocket_W, IcpMode::kPaper, hole_in_part_W, pin_W);
    const auto p0 = Icp().Align(part_W, pocket_W, IcpMode::kPaper);
    EXPECT_EQ(pp.angle_rad, p0.angle_rad);
    EXPECT_EQ(pp.inner_points, 0);
  }
  EXPECT_GT(outer_only_wrong, 0);
}

TEST(IcpTest, RoundOutlineWithAnOffCentreHoleIsNotSymmetric) {
  testing::Ring circle;
  for (int i = 0; i < 90; ++i) circle.emplace_back(0.035 * std::cos(i * M_PI / 45), 0.035 * std::sin(i * M_PI / 45));
  const double a = 1.1;
  const auto r = Icp().Align(V(circle), V(testing::Transform(testing::Offset(circle, 0.00225), 0, 0, a)),
                             IcpMode::kRobust, Loops(kHexHole),
                             Loops(testing::Transform(testing::Offset(kHexHole, -0.00225), 0, 0, a)));
  EXPECT_FALSE(r.symmetric);
  EXPECT_NEAR(std::remainder(r.angle_rad - a, 2 * M_PI), 0, 1.0 * M_PI / 180);
}

TEST(IcpTest, HolesOnOneSideOnlyAreLeftOut) {
  const auto part_W = V(L());
  const auto pocket_W = V(testing::Transform(testing::Offset(L(), 0.00225), 0, 0, 0.8));
  const auto with = Icp().Align(part_W, pocket_W, IcpMode::kRobust, Loops(kHexHole), {});
  const auto without = Icp().Align(part_W, pocket_W, IcpMode::kRobust);
  EXPECT_EQ(with.angle_rad, without.angle_rad);
  EXPECT_EQ(with.rms_m, without.rms_m);
  EXPECT_EQ(with.inner_points, 0);
}

TEST(IcpTest, ShrinkOutline) {
  const testing::Ring sq{{0, 0}, {0.02, 0}, {0.02, 0.02}, {0, 0.02}};
  const auto s = ShrinkOutline(V(sq), 0.002);
  double a = 0;
  for (size_t i = 0; i < s.size(); ++i) a += s[i].x() * s[(i + 1) % s.size()].y() - s[(i + 1) % s.size()].x() * s[i].y();
  a = std::abs(a) / 2;
  // Exact: 16 x 16 mm; the traced raster sits half a cell (0.2 mm) inside.
  EXPECT_NEAR(a, 0.016 * 0.016, 1.5e-5);
  EXPECT_TRUE(ShrinkOutline(V(sq), 0.011).empty());  // nothing left
  EXPECT_EQ(ShrinkOutline(V(sq), 0.0).size(), 4u);   // no shrink: as given
}

TEST(IcpTest, DegenerateInput) {
  const auto r = Icp().Align({{0, 0}}, V(L()), IcpMode::kRobust);
  EXPECT_FALSE(std::isfinite(r.rms_m));
  EXPECT_THROW(ParseIcpMode("fast"), InputError);
}

}  // namespace
}  // namespace kittwin::vision
