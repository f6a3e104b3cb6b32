// The physics world: parts rest on the table, seat in their own pockets within the clearance and
// stay out where they cannot fit, determinism, and the simulated arm's kinematics against the
// DH model. Numbers (drift, penetration, seating) are printed for docs/architecture.md.
#include "physics/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bench/scoring.h"
#include "common/rng.h"
#include "geometry/polygon_ops.h"
#include "physics_test_util.h"
#include "robot/ur10_kinematics.h"
#include "robot/urdf_loader.h"

namespace kittwin::physics {
namespace {

using testing::BoxPose;
using testing::ParkedLayout;
using testing::TestScene;

WorldOptions OnlyPart(int i) {
  WorldOptions o;
  o.only_parts = {i};
  o.allow_sleep = false;  // prove rest by physics, not by deactivation
  return o;
}

class WorldTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new scene::Scene(TestScene()); }
  static void TearDownTestSuite() { delete scene_; }
  static const scene::Scene& S() { return *scene_; }
  static scene::Scene* scene_;
};
scene::Scene* WorldTest::scene_ = nullptr;

TEST_F(WorldTest, EveryPartSettlesOnTheTableWithoutJitterOrPenetration) {
  const scene::Scene& s = S();
  for (int i = 0; i < static_cast<int>(s.parts.size()); ++i) {
    scene::Layout layout = ParkedLayout(s, BoxPose(s));
    layout.X_WP[i] = PoseFromXyzRpy(-0.3, 0.2, s.table_top_z() + 0.01, 0.02, -0.03, 0.7);
    World w(s, layout, nullptr, nullptr, OnlyPart(i));
    double peak = 0.0;
    while (w.time_s() < 1.0 - 1e-9) {
      w.Step();
      peak = std::max(peak, w.MaxPenetration(i));
    }
    const double v = w.TruePartVelocity(i).norm(), om = w.TruePartAngularVelocity(i).norm();
    EXPECT_LT(v, 1e-3) << s.parts[i].name << " still moving after 1 s";
    EXPECT_LT(om, 1e-2) << s.parts[i].name;
    const Pose X0 = w.TruePartPose(i);
    double rest_pen = 0.0;
    while (w.time_s() < 3.0 - 1e-9) {
      w.Step();
      rest_pen = std::max(rest_pen, w.MaxPenetration(i));
    }
    const Pose X1 = w.TruePartPose(i);
    const double drift = (X1.translation() - X0.translation()).norm();
    const double turn = AngleBetween(X0.linear(), X1.linear());
    const double height = X1.translation().z() - s.table_top_z();
    std::printf(
        "drop %-10s impact pen %.3f mm, rest pen %.4f mm, drift %.4f mm / %.4f deg, "
        "bottom at %+.4f mm\n",
        s.parts[i].name.c_str(), peak * 1e3, rest_pen * 1e3, drift * 1e3, turn * 180 / M_PI,
        height * 1e3);
    EXPECT_LT(drift, 1e-4) << s.parts[i].name;
    EXPECT_LT(rest_pen, 5e-4) << s.parts[i].name;
    EXPECT_LT(std::abs(height), 5e-4) << s.parts[i].name;
    EXPECT_NEAR(X1.linear()(2, 2), 1.0, 1e-4) << s.parts[i].name << " not upright";
  }
}

// Releases part `i` 3 mm above pocket `k`, offset (dx, dy) in H and turned by dyaw about the
// pocket's centre, lets it fall for 1.5 s and returns whether it ended fully inside. With
// `no_tipping` the part can only translate (World::LockPartRotation).
struct Drop {
  bool inside = false;
  double bottom_z_H = 0.0;  // lowest footprint corner in H at the end
  double rest_pen = 0.0;
  double max_tilt_rad = 0.0;  // largest tilt from upright during the fall
};

Drop DropInPocket(const scene::Scene& s, int i, int k, double dx, double dy, double dyaw,
                  bool no_tipping = false) {
  scene::Layout layout = ParkedLayout(s, BoxPose(s));
  const Pose X_WH = layout.X_WB * s.box.pockets[k].X_BH;
  Pose X_HP0 = s.box.pockets[k].X_HP;
  if (s.box.pockets[k].part != i) X_HP0 = Pose::Identity();  // another part: centred, aligned
  X_HP0.translation().z() = 0.0;
  layout.X_WP[i] = X_WH * PoseFromXyzRpy(dx, dy, 0.003, 0, 0, dyaw) * X_HP0;
  World w(s, layout, nullptr, nullptr, OnlyPart(i));
  if (no_tipping) w.LockPartRotation(i);
  Drop d;
  const double t_end = w.time_s() + 1.5;
  while (w.time_s() < t_end) {
    w.Step();
    const double up = std::clamp(w.TruePartPose(i).linear()(2, 2), -1.0, 1.0);
    d.max_tilt_rad = std::max(d.max_tilt_rad, std::acos(up));
  }
  d.inside = bench::FullyInPocket(s.parts[i], w.TruePartPose(i), s.box.pockets[k],
                                  w.TruePocketPose(k), w.options().margin_m);
  d.rest_pen = w.MaxPenetration(i);
  const Pose X_HP = w.TruePocketPose(k).inverse() * w.TruePartPose(i);
  d.bottom_z_H = 1e9;
  for (const auto& c : s.parts[i].footprint.outer)
    d.bottom_z_H = std::min(d.bottom_z_H, (X_HP * Eigen::Vector3d(c.x(), c.y(), 0)).z());
  return d;
}

TEST_F(WorldTest, EveryPartSeatsInItsPocketCentredAndWithinTheClearance) {
  const scene::Scene& s = S();
  for (int k = 0; k < static_cast<int>(s.box.pockets.size()); ++k) {
    const int i = s.box.pockets[k].part;
    const double d = 0.0015;
    const double offsets[][2] = {{0, 0}, {d, 0},  {-d, 0},
                                 {0, d}, {0, -d}, {d * M_SQRT1_2, -d * M_SQRT1_2}};
    for (const auto& o : offsets) {
      const Drop r = DropInPocket(s, i, k, o[0], o[1], 0.0);
      std::printf("seat %-10s offset (%+.1f, %+.1f) mm: %s, bottom %+.3f mm, rest pen %.4f mm\n",
                  s.parts[i].name.c_str(), o[0] * 1e3, o[1] * 1e3, r.inside ? "inside" : "OUT",
                  r.bottom_z_H * 1e3, r.rest_pen * 1e3);
      EXPECT_TRUE(r.inside) << s.parts[i].name << " offset " << o[0] << ", " << o[1];
      EXPECT_NEAR(r.bottom_z_H, -s.box.pockets[k].depth_m, 5e-4) << s.parts[i].name;
    }
  }
}

// The clearance is physical: shifted 4 mm (1.75 mm beyond the 2.25 mm gap on one side), no part
// passes the pocket's opening, round ones included, when it cannot tip. This is the geometry on
// its own; the free drops below add the dynamics.
TEST_F(WorldTest, EveryPartShifted4mmCannotPassItsPocketWithoutTipping) {
  const scene::Scene& s = S();
  const double d = 0.004;
  for (int k = 0; k < static_cast<int>(s.box.pockets.size()); ++k) {
    const int i = s.box.pockets[k].part;
    const double cases[][2] = {{d, 0}, {-d, 0}, {0, d}, {0, -d}};
    for (const auto& c : cases) {
      const Drop r = DropInPocket(s, i, k, c[0], c[1], 0.0, /*no_tipping=*/true);
      std::printf("upright %-10s shift (%+.1f, %+.1f) mm: %s, bottom %+.3f mm\n",
                  s.parts[i].name.c_str(), c[0] * 1e3, c[1] * 1e3, r.inside ? "INSIDE" : "out",
                  r.bottom_z_H * 1e3);
      EXPECT_FALSE(r.inside) << s.parts[i].name << " " << c[0] << " " << c[1];
      // It rests on the rim: its bottom at the plate's top (within the collision margin).
      EXPECT_GT(r.bottom_z_H, -0.001) << s.parts[i].name << " " << c[0] << " " << c[1];
    }
  }
}

// Free drops. Turned 10 degrees (unless round) a part stays out. Shifted 4 mm its centre of mass
// is over the pocket: it tips onto the rim, and a part whose rim contact is too steep for the
// friction (part 0.45 x box 0.6: mu 0.27 in Bullet's product, tan 15 deg) slides off it and
// seats, as a real one can (No.5 shifted -x, No.7 shifted +y and the round No.3 every way on the
// paper cell). What must not
// happen is a shifted part dropping in upright, which would mean the gap is wider than built: a
// part that ends inside must have tipped on the way (by more than 5 degrees).
TEST_F(WorldTest, EveryPartStaysOutTurned10DegreesAndEntersShiftedOnlyByTipping) {
  const scene::Scene& s = S();
  int tipped_in = 0;
  for (int k = 0; k < static_cast<int>(s.box.pockets.size()); ++k) {
    const int i = s.box.pockets[k].part;
    const double d = 0.004, t = 10 * M_PI / 180;
    const double cases[][3] = {{d, 0, 0}, {-d, 0, 0}, {0, d, 0}, {0, -d, 0}, {0, 0, t}, {0, 0, -t}};
    for (const auto& c : cases) {
      const bool turned = c[2] != 0.0;
      if (turned && s.parts[i].rotationally_symmetric) continue;  // turning a round part is nothing
      const Drop r = DropInPocket(s, i, k, c[0], c[1], c[2]);
      std::printf(
          "free %-10s shift (%+.1f, %+.1f) mm turn %+.0f deg: %s, bottom %+.3f mm, "
          "tilted up to %.1f deg\n",
          s.parts[i].name.c_str(), c[0] * 1e3, c[1] * 1e3, c[2] * 180 / M_PI,
          r.inside ? "INSIDE" : "out", r.bottom_z_H * 1e3, r.max_tilt_rad * 180 / M_PI);
      if (turned) {
        EXPECT_FALSE(r.inside) << s.parts[i].name << " turned " << c[2];
      } else if (r.inside) {
        ++tipped_in;
        EXPECT_GT(r.max_tilt_rad, 5 * M_PI / 180) << s.parts[i].name << " fell in upright";
      }
    }
  }
  std::printf("%d of the 4 mm shifts tipped in\n", tipped_in);
}

// A round part shifted 4 mm has its centre of mass over the pocket: it tips in and may seat,
// as a real one would. It truly cannot enter when its centre of mass rests on solid plate:
// shifted by more than the pocket's radius, the overhang is lighter than the part on the rim.
// (Turning it does nothing at all.)
TEST_F(WorldTest, RoundPartCannotEnterWithItsCentreOverTheRim) {
  const scene::Scene& s = S();
  for (int k = 0; k < static_cast<int>(s.box.pockets.size()); ++k) {
    const int i = s.box.pockets[k].part;
    if (!s.parts[i].rotationally_symmetric) continue;
    double r_pocket = 0.0;
    for (const auto& v : s.box.pockets[k].outline.outer) r_pocket = std::max(r_pocket, v.norm());
    for (double dir : {0.0, M_PI / 2, M_PI}) {
      const double sh = r_pocket + 0.004;
      const Drop r = DropInPocket(s, i, k, sh * std::cos(dir), sh * std::sin(dir), 0.0);
      std::printf("refuse %-10s (round) centre %.1f mm off, over the rim: %s, bottom %+.3f mm\n",
                  s.parts[i].name.c_str(), sh * 1e3, r.inside ? "INSIDE" : "out",
                  r.bottom_z_H * 1e3);
      EXPECT_FALSE(r.inside);
      EXPECT_GT(r.bottom_z_H, -0.002) << "a round part on the rim should not tip in";
    }
  }
}

// True if `part`'s footprint fits inside pocket `k`'s outline at some pose near the centre
// (yaw every 10 degrees, shifts up to 6 mm): a part that fits nowhere must be refused.
bool FitsSomewhere(const scene::Scene& s, int part, int k) {
  const auto& fp = s.parts[part].footprint;
  const auto& outline = s.box.pockets[k].outline;
  if (geometry::Area(fp) > geometry::Area(outline)) return false;
  for (int a = 0; a < 36; ++a)
    for (int ix = -3; ix <= 3; ++ix)
      for (int iy = -3; iy <= 3; ++iy) {
        const auto X = geometry::Pose2(0.002 * ix, 0.002 * iy, a * 10 * M_PI / 180);
        if (geometry::RingInside(geometry::Transformed(fp.outer, X), outline)) return true;
      }
  return false;
}

TEST_F(WorldTest, TheBoxRejectsOtherPartsWhereverTheyCannotFit) {
  const scene::Scene& s = S();
  int tested = 0;
  for (int k = 0; k < static_cast<int>(s.box.pockets.size()); ++k) {
    for (int j = 0; j < static_cast<int>(s.parts.size()); ++j) {
      if (j == s.box.pockets[k].part || FitsSomewhere(s, j, k)) continue;
      for (double yaw : {0.0}) {
        const Drop r = DropInPocket(s, j, k, 0, 0, yaw);
        ++tested;
        if (r.inside)
          std::printf("reject: %s went INTO the pocket of %s\n", s.parts[j].name.c_str(),
                      s.parts[s.box.pockets[k].part].name.c_str());
        EXPECT_FALSE(r.inside) << s.parts[j].name << " in pocket " << k;
      }
    }
  }
  std::printf("reject: %d drops of parts over pockets they cannot fit, all refused\n", tested);
  EXPECT_GT(tested, 0);
}

TEST_F(WorldTest, SameSceneAndLayoutGiveTheSameTrajectoryBitForBit) {
  const scene::Scene& s = S();
  scene::Layout layout = ParkedLayout(s, BoxPose(s));
  for (size_t i = 0; i < s.parts.size(); ++i)  // drop them all, some over the box
    layout.X_WP[i] = PoseFromXyzRpy(-0.3 + 0.12 * (i % 4), 0.1 * (i / 4), s.table_top_z() + 0.02,
                                    0.1 * i, 0.05, 0.3 * i);
  WorldOptions o;
  World a(s, layout, nullptr, nullptr, o), b(s, layout, nullptr, nullptr, o);
  for (int n = 0; n < 400; ++n) {
    a.Step();
    b.Step();
  }
  for (int i = 0; i < a.num_parts(); ++i) {
    const Pose pa = a.TruePartPose(i), pb = b.TruePartPose(i);
    EXPECT_EQ(std::memcmp(pa.matrix().data(), pb.matrix().data(), sizeof(double) * 16), 0)
        << s.parts[i].name;
  }
}

TEST_F(WorldTest, VisualBodiesCoverTableBoxAndParts) {
  const scene::Scene& s = S();
  World w(s, ParkedLayout(s, BoxPose(s)));
  const auto v = w.VisualBodies();
  EXPECT_EQ(v.size(), 2 + s.parts.size());
  for (const auto& b : v) EXPECT_FALSE(b.mesh->empty());
}

std::filesystem::path Asset(const char* name) {
  return std::filesystem::path(KITTWIN_SOURCE_DIR) / "assets" / "robots" / name;
}

TEST_F(WorldTest, SimulatedArmForwardKinematicsMatchesTheDhModel) {
  const scene::Scene& s = S();
  const robot::RobotModel arm = robot::LoadUrdf(Asset("ur10.urdf"));
  const robot::RobotModel gripper = robot::LoadUrdf(Asset("robotiq_3f.urdf"));
  World w(s, ParkedLayout(s, BoxPose(s)), &arm, &gripper, WorldOptions{});
  ASSERT_TRUE(w.has_robot());
  ASSERT_EQ(w.arm_joints().size(), 6u);
  EXPECT_EQ(w.gripper_joints().size(), 11u);  // 3 x 3 phalanges + 2 scissor joints
  const int flange = w.FindLink("flange");
  ASSERT_GE(flange, 0);
  const robot::Ur10Kinematics kin;
  Rng rng(7);
  double worst = 0.0, worst_rad = 0.0;
  for (int n = 0; n < 200; ++n) {
    robot::JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = rng.Uniform(-M_PI, M_PI);
    for (int i = 0; i < 6; ++i) w.ResetJointPosition(w.arm_joints()[i], q[i]);
    const Pose X_WF_sim = w.LinkPose(flange);
    const Pose X_WF_dh = s.X_WR * kin.Forward(q);
    worst = std::max(worst, (X_WF_sim.translation() - X_WF_dh.translation()).norm());
    worst_rad = std::max(worst_rad, AngleBetween(X_WF_sim.linear(), X_WF_dh.linear()));
  }
  std::printf("arm FK: Bullet multibody vs DH, worst %.3g m, %.3g rad over 200 configurations\n",
              worst, worst_rad);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_rad, 1e-6);
  // The tool point link sits where the gripper model says.
  const Pose X_WT = w.LinkPose(w.FindLink("tool_point"));
  const Pose X_WF = w.LinkPose(flange);
  EXPECT_LT(((X_WF.inverse() * X_WT).translation() - Eigen::Vector3d(0, 0, 0.1575)).norm(), 1e-6);
  // The robot's links are in the visual bodies, flagged as the robot's; the rest are not.
  const auto bodies = w.VisualBodies();
  EXPECT_GT(bodies.size(), 2 + s.parts.size() + 6);
  size_t robot = 0;
  for (const auto& b : bodies) robot += b.robot ? 1 : 0;
  EXPECT_GE(robot, 6u);
  EXPECT_EQ(bodies.size() - robot, 2 + s.parts.size());
}

}  // namespace
}  // namespace kittwin::physics
