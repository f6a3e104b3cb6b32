#include "bench/scoring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "geometry/polygon_ops.h"
#include "scene/parts.h"

namespace kittwin::bench {
namespace {

geometry::Polygon Square(double half) {
  geometry::Polygon p;
  p.outer = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  return p;
}

constexpr int kSquareOrder = 4;  // SymmetryOrderOf the fixture's square

// A 40 mm square part and its pocket with the default 4.5 mm total gap, 15 mm deep, at the origin.
struct Fixture {
  scene::PartSpec part;
  scene::Pocket pocket;
  Fixture() {
    part.name = "square";
    part.footprint = Square(0.020);
    part.height_m = 0.03;
    pocket.part = 0;
    pocket.outline = Square(0.02225);
    pocket.depth_m = 0.015;
    pocket.X_HP.translation() = Eigen::Vector3d(0, 0, -0.015);
  }
  // The part seated on the floor, shifted by dx and turned by yaw.
  Pose Seated(double dx, double yaw = 0.0) const {
    return PoseFromXyzRpy(dx, 0.0, -0.015, 0.0, 0.0, yaw);
  }
};

TEST(ScoringTest, ASeatedPartIsInsideWithinItsGap) {
  Fixture f;
  const Pose X_WH = Pose::Identity();
  EXPECT_TRUE(ScoreInPocket(f.part, f.Seated(0.0), f.pocket, X_WH, 0.0, kSquareOrder).fully_inside);
  const PocketScore s = ScoreInPocket(f.part, f.Seated(0.002), f.pocket, X_WH, 0.0, kSquareOrder);
  EXPECT_TRUE(s.fully_inside);
  EXPECT_NEAR(s.position_error_m, 0.002, 1e-12);
  EXPECT_LT(s.height_in_pocket_m, 0.0);
}

TEST(ScoringTest, ACornerBeyondTheOutlineIsOutUnlessWithinTheTolerance) {
  Fixture f;
  const Pose X_WH = Pose::Identity();
  const Pose shifted = f.Seated(0.0026);  // 0.35 mm beyond the 2.25 mm gap
  EXPECT_FALSE(ScoreInPocket(f.part, shifted, f.pocket, X_WH, 0.0, kSquareOrder).fully_inside);
  EXPECT_TRUE(ScoreInPocket(f.part, shifted, f.pocket, X_WH, 0.0005, kSquareOrder).fully_inside);
  EXPECT_FALSE(ScoreInPocket(f.part, f.Seated(0.0035), f.pocket, X_WH, 0.0005, kSquareOrder).fully_inside);
}

TEST(ScoringTest, APartOnThePlateIsNotInside) {
  Fixture f;
  const Pose on_top = PoseFromXyzRpy(0.0, 0.0, 0.0001, 0.0, 0.0, 0.0);  // over the pocket, not in
  EXPECT_FALSE(ScoreInPocket(f.part, on_top, f.pocket, Pose::Identity(), 0.0005, kSquareOrder).fully_inside);
}

// The one placed rule: FullyInPocket is ScoreInPocket's fully_inside, in a box moved and turned
// in W, and a part whose bottom is level with the box top still counts as in.
TEST(ScoringTest, FullyInPocketIsTheScoresRuleInAnyBoxPose) {
  Fixture f;
  const Pose X_WH = PoseFromXyzRpy(0.4, -0.2, 0.75, 0.0, 0.0, 1.1);
  for (const double dx : {0.0, 0.002, 0.0026, 0.0035}) {
    const Pose X_WP = X_WH * f.Seated(dx);
    for (const double tol : {0.0, 0.0005})
      EXPECT_EQ(FullyInPocket(f.part, X_WP, f.pocket, X_WH, tol),
                ScoreInPocket(f.part, X_WP, f.pocket, X_WH, tol, kSquareOrder).fully_inside)
          << dx << " " << tol;
  }
  EXPECT_TRUE(FullyInPocket(f.part, X_WH * f.Seated(0.002), f.pocket, X_WH));
  EXPECT_FALSE(FullyInPocket(f.part, X_WH * f.Seated(0.0035), f.pocket, X_WH, 0.0005));
  // The bottom level with the top face (z = 0 in H) is in.
  EXPECT_TRUE(FullyInPocket(f.part, Pose::Identity(), f.pocket, Pose::Identity()));
  EXPECT_FALSE(FullyInPocket(f.part, X_WH * PoseFromXyzRpy(0, 0, 1e-4, 0, 0, 0), f.pocket, X_WH));
}

TEST(ScoringTest, TheAngleDecidesWhetherItCouldFitAtAll) {
  Fixture f;
  const PocketScore turned =
      ScoreInPocket(f.part, f.Seated(0.0, 0.3), f.pocket, Pose::Identity(), 0.0, kSquareOrder);
  EXPECT_FALSE(turned.fits_at_this_yaw);
  EXPECT_NEAR(turned.angle_error_rad, 0.3, 1e-12);
  EXPECT_TRUE(ScoreInPocket(f.part, f.Seated(0.0, 0.02), f.pocket, Pose::Identity(), 0.0,
                            kSquareOrder)
                  .fits_at_this_yaw);
}

TEST(ScoringTest, CausesInThePapersOrder) {
  PocketScore in;
  in.fully_inside = true;
  EXPECT_EQ(ClassifyAttempt(true, "grasp_lost", in), FailureCause::kNone);  // it is in: success
  PocketScore out;
  out.position_error_m = 0.005;
  out.fits_at_this_yaw = true;
  EXPECT_EQ(ClassifyAttempt(true, "planner", out), FailureCause::kPlanner);
  EXPECT_EQ(ClassifyAttempt(false, "placed", out), FailureCause::kMismatch);
  EXPECT_EQ(ClassifyAttempt(true, "placed", out), FailureCause::kPosition);
  out.fits_at_this_yaw = false;
  EXPECT_EQ(ClassifyAttempt(true, "placed", out), FailureCause::kAngle);
  out.position_error_m = 0.05;
  EXPECT_EQ(ClassifyAttempt(true, "placed", out), FailureCause::kGraspLost);
  EXPECT_EQ(ClassifyAttempt(true, "not_seen", out), FailureCause::kOther);
}

// JudgePhysics: the peaks over every part, a fault when any part breaks either bound, and a note
// naming the part, the bound it broke and when.
TEST(ScoringTest, APartFasterOrDeeperThanTheBoundsIsAPhysicsFault) {
  PhysicsBounds bounds;
  bounds.max_part_speed_m_s = 4.0;
  bounds.max_penetration_m = 0.004;
  physics::PartWatch calm, fast, deep;
  calm.max_speed_m_s = 1.2;
  calm.max_penetration_m = 0.0008;
  fast.max_speed_m_s = 9.5;
  fast.max_speed_t_s = 12.3;
  deep.max_penetration_m = 0.011;
  deep.max_penetration_t_s = 3.5;
  deep.deepest_into = "table";
  AttemptRecord r;
  JudgePhysics({{"a", calm}}, bounds, &r);
  EXPECT_FALSE(r.physics_fault);
  EXPECT_EQ(r.physics_fault_note, "");
  EXPECT_DOUBLE_EQ(r.peak_part_speed_m_s, 1.2);
  EXPECT_DOUBLE_EQ(r.peak_penetration_m, 0.0008);
  AttemptRecord f;
  JudgePhysics({{"a", calm}, {"b", fast}, {"c", deep}}, bounds, &f);
  EXPECT_TRUE(f.physics_fault);
  EXPECT_DOUBLE_EQ(f.peak_part_speed_m_s, 9.5);
  EXPECT_DOUBLE_EQ(f.peak_penetration_m, 0.011);
  EXPECT_EQ(f.physics_fault_note, "b at 9.5 m/s at t = 12.3 s; c 11 mm into table at t = 3.5 s");
}

// The default bounds are the robot's and gravity's (docs/benchmark.md): above what a carry and a
// fall from the transit height give, far below what a solver's kick gives.
TEST(ScoringTest, TheDefaultPhysicsBoundsLieBetweenACarryAndAKick) {
  const PhysicsBounds b = DefaultPhysicsBounds();
  EXPECT_GT(b.max_part_speed_m_s, 1.0 + std::sqrt(2 * 9.81 * 0.3));
  EXPECT_LT(b.max_part_speed_m_s, 10.0);
  EXPECT_GE(b.max_penetration_m, 0.002);
  EXPECT_LE(b.max_penetration_m, 0.005);
}

// Regular rings about the origin: `n` points alternating between radii r0 and r1 (a star when
// they differ, a polygon when equal), or a gear of `teeth` with flanks between r_root and r_tip.
geometry::Ring Alternating(int n, double r0, double r1) {
  geometry::Ring ring;
  for (int k = 0; k < n; ++k) {
    const double r = k % 2 == 0 ? r0 : r1;
    ring.emplace_back(r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n));
  }
  return ring;
}
geometry::Ring Gear(int teeth, double r_root, double r_tip) {
  geometry::Ring ring;
  for (int k = 0; k < teeth; ++k)
    for (const auto& [f, r] : {std::pair{0.0, r_root}, {0.3, r_tip}, {0.5, r_tip}, {0.8, r_root}}) {
      const double a = 2 * M_PI * (k + f) / teeth;
      ring.emplace_back(r * std::cos(a), r * std::sin(a));
    }
  return ring;
}
scene::PartSpec PartOf(geometry::Ring outer) {
  scene::PartSpec p;
  p.footprint.outer = std::move(outer);
  p.height_m = 0.02;
  return p;
}

TEST(ScoringTest, SymmetryOrderOfOtherShapes) {
  EXPECT_EQ(SymmetryOrderOf(PartOf(Alternating(10, 0.032, 0.014))), 5);  // a 5-pointed star
  EXPECT_EQ(SymmetryOrderOf(PartOf(Gear(12, 0.033, 0.040))), 12);
  EXPECT_EQ(SymmetryOrderOf(PartOf({{0, 0}, {0.08, 0}, {0.08, 0.03}, {0.03, 0.03}, {0.03, 0.06},
                                    {0, 0.06}})),
            1);  // an L
  EXPECT_EQ(SymmetryOrderOf(Fixture().part), kSquareOrder);
  // A cylinder drawn as a 48-gon: round within the tolerance, whatever it is declared as.
  scene::PartSpec cylinder = PartOf(Alternating(48, 0.04, 0.04));
  EXPECT_EQ(SymmetryOrderOf(cylinder), 0);
  cylinder.rotationally_symmetric = true;
  EXPECT_EQ(SymmetryOrderOf(cylinder), 0);
}

// The paper's set (assets/README.md): No.1 a 12-tooth gear with a bore, No.2 a 10-tooth sprocket,
// No.3 the cylinder, No.4 and No.7 Ls, No.5 a scalloped hexagon, No.6 a rounded rectangle.
TEST(ScoringTest, SymmetryOrderOfThePapersParts) {
  std::map<std::string, int> order;
  for (const scene::PartSpec& p : scene::LoadPartSet("assets/parts/paper_set.yaml"))
    order[p.name] = SymmetryOrderOf(p);
  const std::map<std::string, int> expected = {{"No.1", 12}, {"No.2", 10}, {"No.3", 0},
                                               {"No.4", 1},  {"No.5", 6},  {"No.6", 2},
                                               {"No.7", 1}};
  EXPECT_EQ(order, expected);
}

// A gear seated turned by one tooth (and a little) is where it should be: the angle error is the
// little, and it fits, as the fit test (which turns the outline itself) already said.
TEST(ScoringTest, AGearTurnedByOneToothHasNoAngleError) {
  scene::PartSpec gear = PartOf(Gear(12, 0.033, 0.040));
  const int order = SymmetryOrderOf(gear);
  ASSERT_EQ(order, 12);
  scene::Pocket pocket;
  pocket.part = 0;
  pocket.outline = geometry::Offset(gear.footprint, 0.00225);
  pocket.depth_m = 0.011;
  pocket.X_HP.translation() = Eigen::Vector3d(0, 0, -0.011);
  const Pose X_WH = PoseFromXyzRpy(0.4, -0.2, 0.75, 0.0, 0.0, 1.1);
  for (const double extra : {0.0, 0.01, -0.01}) {
    const double yaw = 2 * M_PI / 12 + extra;
    const Pose X_WP = X_WH * PoseFromXyzRpy(0, 0, -0.011, 0, 0, yaw);
    const PocketScore s = ScoreInPocket(gear, X_WP, pocket, X_WH, 0.0005, order);
    EXPECT_NEAR(s.angle_error_rad, extra, 1e-9) << yaw;
    EXPECT_TRUE(s.fits_at_this_yaw) << yaw;
    EXPECT_TRUE(s.fully_inside) << yaw;
    // Without the symmetry it reads a whole tooth off.
    EXPECT_NEAR(ScoreInPocket(gear, X_WP, pocket, X_WH, 0.0005, 1).angle_error_rad, yaw, 1e-9);
  }
  // Half a tooth off is the most it can read: the gear does not fit there.
  const Pose half = X_WH * PoseFromXyzRpy(0, 0, -0.011, 0, 0, M_PI / 12);
  const PocketScore s = ScoreInPocket(gear, half, pocket, X_WH, 0.0005, order);
  EXPECT_NEAR(std::abs(s.angle_error_rad), M_PI / 12, 1e-9);
  EXPECT_FALSE(s.fits_at_this_yaw);
}

}  // namespace
}  // namespace kittwin::bench
