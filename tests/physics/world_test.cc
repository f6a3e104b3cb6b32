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
#include "common/error.h"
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

// A part at rest in its pocket falls asleep: Bullet zeroes a sleeping body's velocities. With
// torsional friction on every contact (physics.torsion_robot_only false) the pockets' many
// contact points fed the solver's residual into turning about the vertical.
// Without friction anchors between part and box (the default), a part at rest in its pocket
// falls asleep (Bullet zeroes a sleeping body's velocities), so the solver leaves it alone until
// something reaches it. With them, the anchors' drift corrections keep some awake: printed.
TEST_F(WorldTest, WithoutPartAnchorsEveryPartAtRestInItsPocketFallsAsleep) {
  const scene::Scene& s = S();
  for (int k = 0; k < static_cast<int>(s.box.pockets.size()); ++k) {
    const int i = s.box.pockets[k].part;
    scene::Layout layout = ParkedLayout(s, BoxPose(s));
    Pose X_HP = s.box.pockets[k].X_HP;
    X_HP.translation().z() = 0.0;
    layout.X_WP[i] = layout.X_WB * s.box.pockets[k].X_BH *
                     PoseFromXyzRpy(0.001, -0.0005, 0.003, 0, 0, 0.02) * X_HP;
    for (const bool anchors : {false, true}) {
      WorldOptions o;
      o.only_parts = {i};
      o.part_friction_anchors = anchors;
      World w(s, layout, nullptr, nullptr, o);
      w.StepFor(8.0);
      const bool asleep =
          w.TruePartVelocity(i).norm() == 0.0 && w.TruePartAngularVelocity(i).norm() == 0.0;
      if (!anchors) {
        EXPECT_TRUE(asleep) << s.parts[i].name << " still awake after 8 s";
      } else if (!asleep) {
        std::printf("with part anchors %s is awake after 8 s in its pocket\n", s.parts[i].name.c_str());
      }
    }
  }
}

// The robot, its arm on a smooth joint motion and its fingers held, touches nothing: the drives'
// law in closed form moves it where the solved servo rows take it, step by step.
TEST_F(WorldTest, FreeMotionMovesTheRobotWhereTheSolvedDrivesDo) {
  const scene::Scene& s = S();
  const robot::RobotModel arm = robot::LoadUrdf(Asset("ur10.urdf"));
  const robot::RobotModel gripper = robot::LoadUrdf(Asset("robotiq_3f.urdf"));
  const robot::JointVector q0 =
      (robot::JointVector() << 0.3, -1.2, 1.0, -1.4, -1.57, 0.2).finished();
  WorldOptions free_options, solved_options;
  solved_options.free_motion = false;
  World free(s, ParkedLayout(s, BoxPose(s)), &arm, &gripper, free_options);
  World solved(s, ParkedLayout(s, BoxPose(s)), &arm, &gripper, solved_options);
  std::vector<double> q_hold;  // mid-range: the gripper's servo targets stay in range
  for (int j : free.gripper_joints())
    q_hold.push_back(0.5 * (free.joint(j).lower + free.joint(j).upper));
  for (World* w : {&free, &solved}) {
    for (int i = 0; i < 6; ++i) w->ResetJointPosition(w->arm_joints()[i], q0[i]);
    for (size_t g = 0; g < q_hold.size(); ++g) w->ResetJointPosition(w->gripper_joints()[g], q_hold[g]);
  }
  const double dt = free.options().step_s;
  auto offset = [](double t) { return 0.15 * (1 - std::cos(M_PI * t)); };  // 0.3 rad out and back
  double worst = 0.0;
  for (int n = 0; n < 480; ++n) {
    const double t = n * dt;
    for (World* w : {&free, &solved}) {
      for (int i = 0; i < 6; ++i)
        w->SetJointMotor(w->arm_joints()[i], q0[i] + offset(t), (offset(t + dt) - offset(t)) / dt,
                         0.5, 1.0, 300.0);
      for (size_t g = 0; g < q_hold.size(); ++g)
        w->SetJointMotor(w->gripper_joints()[g], q_hold[g], 0.0, 0.3, 1.0, 10.0);
      w->Step();
    }
    for (int j = 0; j < free.num_joints(); ++j)
      worst = std::max(worst, std::abs(free.JointPosition(j) - solved.JointPosition(j)));
  }
  std::printf("free motion against the solved drives over 2 s: worst joint %.3g rad, %lld free steps\n",
              worst, static_cast<long long>(free.free_motion_steps()));
  EXPECT_EQ(free.free_motion_steps(), 480);
  EXPECT_EQ(solved.free_motion_steps(), 0);
  EXPECT_LT(worst, 2e-4);
}

// Where a finger meets the table, the solver has the step: the table stops the finger and the
// drive's torque cap decides, never the free motion's law (which would pass through it).
TEST_F(WorldTest, ARobotLinkThatTouchesSomethingIsSolvedNotMovedFreely) {
  const scene::Scene& s = S();
  const robot::RobotModel arm = robot::LoadUrdf(Asset("ur10.urdf"));
  const robot::RobotModel gripper = robot::LoadUrdf(Asset("robotiq_3f.urdf"));
  World w(s, ParkedLayout(s, BoxPose(s)), &arm, &gripper, WorldOptions{});
  const robot::Ur10Kinematics kin;
  const int tool = w.FindLink("tool_point");
  const Pose X_FT = w.LinkPose(w.FindLink("flange")).inverse() * w.LinkPose(tool);
  robot::JointVector q = (robot::JointVector() << 0.0, -1.4, 1.6, -1.77, -1.57, 0.0).finished();
  int64_t touching_steps = 0, touching_free = 0;
  double lowest_link_z = 1e9;
  for (int n = 0; n < 720; ++n) {  // the tool point from 0.25 m to -0.05 m over the table in 3 s
    const double z = 0.25 - 0.30 * std::min(1.0, n / 600.0);
    const Pose X_BT = s.X_WR.inverse() * PoseFromXyzRpy(0.7, 0.3, z, M_PI, 0, 0);
    if (auto qn = kin.InverseNearestTool(X_BT, X_FT, q)) q = *qn;
    for (int i = 0; i < 6; ++i) w.SetJointMotor(w.arm_joints()[i], q[i], 0.0, 0.5, 1.0, 20.0);
    for (int j : w.gripper_joints()) w.SetJointMotor(j, 0.0, 0.0, 0.3, 1.0, 10.0);
    bool touching = false;
    for (int l = 0; l < w.num_links(); ++l) touching = touching || w.LinkTouches(l, -2, 0.0);
    const int64_t before = w.free_motion_steps();
    w.Step();
    if (touching) {
      ++touching_steps;
      touching_free += w.free_motion_steps() - before;
    }
    for (int l = 0; l < w.num_links(); ++l) lowest_link_z = std::min(lowest_link_z, w.LinkPose(l).translation().z());
  }
  std::printf("pressing on the table: %lld steps touching, %lld of them free; %lld free in all\n",
              static_cast<long long>(touching_steps), static_cast<long long>(touching_free),
              static_cast<long long>(w.free_motion_steps()));
  EXPECT_GT(touching_steps, 50);
  EXPECT_EQ(touching_free, 0);
  EXPECT_GT(w.free_motion_steps(), 100);  // the way down, in free space
}

// The parts' watch (World::PartWatchOf) and the benchmark's bounds on it: a part spawned 10 mm
// into the table reads that deep into "table" and is a physics fault; one dropped from 2.5 m
// reaches 7 m/s before it lands, faster than anything in the cell can make a part, and is one too.
TEST_F(WorldTest, ThePartWatchFlagsAPartSunkIntoTheTableAndAPartFallingTooFast) {
  const scene::Scene& s = S();
  const bench::PhysicsBounds bounds = bench::DefaultPhysicsBounds();
  const auto fault = [&](const PartWatch& pw) {
    bench::AttemptRecord r;
    bench::JudgePhysics({{s.parts[0].name, pw}}, bounds, &r);
    std::printf("%s: %s\n", s.parts[0].name.c_str(), r.physics_fault_note.c_str());
    return r.physics_fault;
  };
  scene::Layout sunk = ParkedLayout(s, BoxPose(s));
  sunk.X_WP[0] = PoseFromXyzRpy(-0.3, 0.2, s.table_top_z() - 0.010, 0, 0, 0.7);
  World w(s, sunk, nullptr, nullptr, OnlyPart(0));
  w.Step();
  PartWatch pw = w.PartWatchOf(0);
  EXPECT_NEAR(pw.max_penetration_m, 0.010, 0.001);
  EXPECT_EQ(pw.deepest_into, "table");
  EXPECT_DOUBLE_EQ(pw.max_penetration_t_s, 0.0);  // the first narrow phase saw it
  EXPECT_TRUE(fault(pw));
  w.StepFor(1.0);  // pushed out; the watch keeps the worst until it is reset
  EXPECT_NEAR(w.PartWatchOf(0).max_penetration_m, 0.010, 0.001);
  w.ResetPartWatches();
  w.StepFor(1.0);
  EXPECT_LT(w.PartWatchOf(0).max_penetration_m, 5e-4);  // at rest on the table again
  EXPECT_FALSE(fault(w.PartWatchOf(0)));

  scene::Layout high = ParkedLayout(s, BoxPose(s));
  high.X_WP[0] = PoseFromXyzRpy(-0.3, 0.2, s.table_top_z() + 2.5, 0, 0, 0.7);
  World fall(s, high, nullptr, nullptr, OnlyPart(0));
  fall.StepFor(0.1);
  EXPECT_FALSE(fault(fall.PartWatchOf(0)));  // 1 m/s after 0.1 s
  fall.StepFor(1.0);
  pw = fall.PartWatchOf(0);
  EXPECT_GT(pw.max_speed_m_s, 0.98 * std::sqrt(2 * 9.81 * 2.5));
  EXPECT_TRUE(fault(pw));
  EXPECT_THROW(fall.PartWatchOf(1), InputError);  // left out by only_parts
}

}  // namespace
}  // namespace kittwin::physics
