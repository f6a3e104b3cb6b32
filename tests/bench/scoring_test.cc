#include "bench/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kittwin::bench {
namespace {

geometry::Polygon Square(double half) {
  geometry::Polygon p;
  p.outer = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  return p;
}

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
  EXPECT_TRUE(ScoreInPocket(f.part, f.Seated(0.0), f.pocket, X_WH).fully_inside);
  const PocketScore s = ScoreInPocket(f.part, f.Seated(0.002), f.pocket, X_WH);
  EXPECT_TRUE(s.fully_inside);
  EXPECT_NEAR(s.position_error_m, 0.002, 1e-12);
  EXPECT_LT(s.height_in_pocket_m, 0.0);
}

TEST(ScoringTest, ACornerBeyondTheOutlineIsOutUnlessWithinTheTolerance) {
  Fixture f;
  const Pose X_WH = Pose::Identity();
  const Pose shifted = f.Seated(0.0026);  // 0.35 mm beyond the 2.25 mm gap
  EXPECT_FALSE(ScoreInPocket(f.part, shifted, f.pocket, X_WH).fully_inside);
  EXPECT_TRUE(ScoreInPocket(f.part, shifted, f.pocket, X_WH, 0.0005).fully_inside);
  EXPECT_FALSE(ScoreInPocket(f.part, f.Seated(0.0035), f.pocket, X_WH, 0.0005).fully_inside);
}

TEST(ScoringTest, APartOnThePlateIsNotInside) {
  Fixture f;
  const Pose on_top = PoseFromXyzRpy(0.0, 0.0, 0.0001, 0.0, 0.0, 0.0);  // over the pocket, not in
  EXPECT_FALSE(ScoreInPocket(f.part, on_top, f.pocket, Pose::Identity(), 0.0005).fully_inside);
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
                ScoreInPocket(f.part, X_WP, f.pocket, X_WH, tol).fully_inside)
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
  const PocketScore turned = ScoreInPocket(f.part, f.Seated(0.0, 0.3), f.pocket, Pose::Identity());
  EXPECT_FALSE(turned.fits_at_this_yaw);
  EXPECT_NEAR(turned.angle_error_rad, 0.3, 1e-12);
  EXPECT_TRUE(ScoreInPocket(f.part, f.Seated(0.0, 0.02), f.pocket, Pose::Identity()).fits_at_this_yaw);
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

}  // namespace
}  // namespace kittwin::bench
