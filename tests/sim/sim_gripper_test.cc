// The simulated 3-finger gripper: contact status on a part and none when closing on nothing, and
// friction grasps: each part grasped across its PCA axis from above, lifted 20 cm and carried
// 50 cm at 1 m/s tool speed, must move in the hand by < 2 mm and < 2 degrees. The slip at
// closure and during the carry is printed per part.
#include "sim/sim_gripper.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "../physics/physics_test_util.h"
#include "bench/scoring.h"
#include "geometry/polygon_ops.h"
#include "robot/gripper_geometry.h"
#include "sim_test_util.h"

namespace kittwin::sim {
namespace {

using testing::ArmModel;
using testing::DownTool;
using testing::GripperModel;
using testing::LineTrajectory;

const scene::Scene& S() {
  static const scene::Scene s = physics::testing::TestScene();
  return s;
}

struct Rig {
  std::unique_ptr<SimCell> cell;
  robot::Ur10Kinematics kin;
  Pose X_FT = robot::ToolPointInFlange();
  int tool_link = -1;

  Rig(const scene::Scene& s, const scene::Layout& layout, std::vector<int> parts) {
    physics::WorldOptions o = physics::WorldOptions::FromParams(s.physics);
    o.only_parts = std::move(parts);
    cell = std::make_unique<SimCell>(s, layout, ArmModel(), GripperModel(), o);
    tool_link = cell->world().FindLink("tool_point");
  }
  Pose Tool() { return cell->world().LinkPose(tool_link); }
  // Puts the arm at the IK solution for tool pose X_WT (test set-up, nothing in the hand).
  void StartAt(const Pose& X_WT) {
    // Of the IK solutions, the one nearest home whose elbow and wrist stay well above the table.
    const Pose X_RT = cell->world().LinkPose(0).inverse() * X_WT;
    std::optional<robot::JointVector> q;
    for (const auto& sol : kin.InverseAllTool(X_RT, X_FT)) {
      bool above = true;
      for (const Pose& X : kin.ForwardAll(sol)) above = above && X.translation().z() > 0.1;
      if (above && (!q || (sol - DefaultHomeConfiguration()).norm() <
                              (*q - DefaultHomeConfiguration()).norm()))
        q = sol;
    }
    ASSERT_TRUE(q.has_value());
    cell->arm().ResetTo(*q);
    cell->clock().Sleep(0.2);
    if (getenv("KITTWIN_DEBUG_GRASP")) {
      const Pose X = Tool();
      std::printf("start: q %s -> tool (%.4f %.4f %.4f) wanted (%.4f %.4f %.4f)\n",
                  ::testing::PrintToString(std::vector<double>(q->data(), q->data() + 6)).c_str(),
                  X.translation().x(), X.translation().y(), X.translation().z(),
                  X_WT.translation().x(), X_WT.translation().y(), X_WT.translation().z());
    }
  }
  // Moves the tool along a straight line to X_WT1.
  hw::MotionResult MoveTo(const Pose& X_WT1, double v, double a) {
    const robot::JointVector q0 = cell->arm().JointPositions();
    const Pose X_WR = cell->world().LinkPose(0);
    auto tr = LineTrajectory(kin, X_WR, X_FT, q0, X_WR * kin.ForwardTool(q0, X_FT), X_WT1, v, a);
    if (!tr) return {hw::MotionStatus::kRejected, "IK failed along the line"};
    return cell->arm().Execute(*tr);
  }
};

scene::Layout PartAt(const scene::Scene& s, int i, double x, double y, double yaw) {
  scene::Layout l = physics::testing::ParkedLayout(s, physics::testing::BoxPose(s));
  l.X_WP[i] = PoseFromXyzRpy(x, y, s.table_top_z(), 0, 0, yaw);
  return l;
}

TEST(SimGripper, ClosingOnNothingReportsNoContact) {
  const scene::Scene& s = S();
  Rig rig(s, physics::testing::ParkedLayout(s, physics::testing::BoxPose(s)), {0});
  rig.StartAt(DownTool(Eigen::Vector3d(0.6, 0.3, s.table_top_z() + 0.3), 0.0));
  SimGripper& g = rig.cell->gripper();
  auto tips = [&](const char* when) {
    const Pose X_TW = rig.Tool().inverse();
    for (const char* f : {"a", "b", "c"})
      for (int k = 1; k <= 3; ++k) {
        const int l =
            rig.cell->world().FindLink(std::string("finger_") + f + "_link_" + std::to_string(k));
        const Pose X = X_TW * rig.cell->world().LinkPose(l);
        const Eigen::Vector3d tip = X * Eigen::Vector3d(k == 1   ? 0.048
                                                        : k == 2 ? 0.037
                                                                 : 0.033,
                                                        0, 0);
        std::printf("%s finger %s link %d: origin (%+.4f %+.4f %+.4f) end (%+.4f %+.4f %+.4f)\n",
                    when, f, k, X.translation().x(), X.translation().y(), X.translation().z(),
                    tip.x(), tip.y(), tip.z());
      }
  };
  tips("open");
  EXPECT_TRUE(g.Activate());
  EXPECT_EQ(g.GetStatus().gIMC, 3);
  g.Command(255, 255, 100);
  const hw::GripperStatus st = g.WaitForMotion(5.0);
  std::printf("closing on nothing: gSTA %d gDT %d %d %d gPO %d %d %d\n", st.gSTA, st.gDT[0],
              st.gDT[1], st.gDT[2], st.gPO[0], st.gPO[1], st.gPO[2]);
  tips("closed");
  EXPECT_EQ(st.gSTA, 3);
  EXPECT_FALSE(st.InContact());
  for (int f = 0; f < 3; ++f) EXPECT_EQ(st.gDT[f], 3);
  for (int f = 0; f < 3; ++f) EXPECT_EQ(st.gPO[f], 255);
  g.Command(0, 255, 100);
  const hw::GripperStatus op = g.WaitForMotion(5.0);
  EXPECT_EQ(op.gSTA, 3);
  EXPECT_EQ(op.gPO[0], 0);
}

// A part that slides out of the hand as it is lifted (no friction at all): the fingers that had
// stopped on it close on to the command and the status stops reporting contact (gDT 3), as the
// real gripper's do, so the task can tell an empty hand from a full one.
TEST(SimGripper, FingersCloseOnWhenThePartSlipsOut) {
  scene::Scene s = S();
  s.parts[0].friction = 0.0;
  Rig rig(s, PartAt(s, 0, 0.65, -0.25, 0.4), {0});
  const auto axes = geometry::ComputePrincipalAxes(s.parts[0].footprint);
  const Eigen::Vector2d c = Eigen::Vector2d(0.65, -0.25) + Eigen::Rotation2Dd(0.4) * axes.centroid;
  Pose X = DownTool(Eigen::Vector3d(c.x(), c.y(), s.table_top_z() + 0.3),
                    0.4 + axes.major_angle_rad + M_PI / 2);
  rig.StartAt(X);
  X.translation().z() =
      s.table_top_z() +
      robot::FingerEnvelopeOf(GripperModel(), 0, 255, robot::GripperMode::kBasic).reach_m + 0.006;
  ASSERT_TRUE(rig.MoveTo(X, 0.25, 1.0).ok());
  SimGripper& g = rig.cell->gripper();
  g.Command(255, 128, 128);
  const hw::GripperStatus closed = g.WaitForMotion(5.0);
  EXPECT_TRUE(closed.InContact());  // stopped on the part
  X.translation().z() += 0.1;
  ASSERT_TRUE(rig.MoveTo(X, 0.25, 1.0).ok());
  rig.cell->clock().Sleep(1.0);
  const hw::GripperStatus lifted = g.GetStatus();
  std::printf(
      "frictionless part after the lift: gSTA %d gDT %d %d %d gPO %d %d %d, part %.1f mm "
      "above the table\n",
      lifted.gSTA, lifted.gDT[0], lifted.gDT[1], lifted.gDT[2], lifted.gPO[0], lifted.gPO[1],
      lifted.gPO[2], (rig.cell->world().TruePartPose(0).translation().z() - s.table_top_z()) * 1e3);
  EXPECT_LT(rig.cell->world().TruePartPose(0).translation().z() - s.table_top_z(), 0.01);
  EXPECT_FALSE(lifted.InContact());
  for (int f = 0; f < 3; ++f) EXPECT_NE(lifted.gDT[f], 2) << f;
  for (int f = 0; f < 3; ++f) EXPECT_GT(lifted.gPO[f], closed.gPO[f]) << f;
}

struct GraspResult {
  bool ok = false;
  hw::GripperStatus status;
  double closure_mm = 0, closure_deg = 0;  // part motion in W while the fingers close
  double carry_mm = 0, carry_deg = 0;      // part motion in the hand from closure to the end
  double drop_z = 0;                       // part height above the table at the end
  physics::PartWatch watch;                // the part's worst speed and depth over it all
};

// How far (m) the gripper's phalanges reach beyond the tool point along the tool axis over the
// whole no-contact closing motion (p = 0..255): the task's own figure (robot/gripper_geometry.h).
// KITTWIN_GRASP_MODE=pinch|wide measures the slips in another mode (default basic).
// KITTWIN_GRASP_FORCE=0..255 (default 128) for measuring the slip at other grip forces.
uint8_t GraspForce() {
  const char* f = getenv("KITTWIN_GRASP_FORCE");
  return f ? static_cast<uint8_t>(std::clamp(std::atoi(f), 0, 255)) : 128;
}

hw::GripperMode GraspMode() {
  const char* m = getenv("KITTWIN_GRASP_MODE");
  if (!m) return hw::GripperMode::kBasic;
  const std::string s = m;
  return s == "pinch"  ? hw::GripperMode::kPinch
         : s == "wide" ? hw::GripperMode::kWide
                       : hw::GripperMode::kBasic;
}

double FingerReach() {
  return robot::FingerEnvelopeOf(GripperModel(), 0, 255,
                                 GraspMode())
      .reach_m;
}

const double kCarryAccel = getenv("KITTWIN_CARRY_A") ? atof(getenv("KITTWIN_CARRY_A")) : 4.0;

// A joint-space move from q0 to q1 on one synchronised trapezoid (vmax rad/s, amax rad/s^2 on
// the joint that moves most), sampled at 125 Hz as the planner's trajectories are.
robot::JointTrajectory JointMove(const robot::JointVector& q0, const robot::JointVector& q1,
                                 double vmax, double amax) {
  const double d = (q1 - q0).cwiseAbs().maxCoeff();
  const double ta = std::min(vmax / amax, std::sqrt(d / amax));
  const double v = amax * ta, T = 2 * ta + (d - amax * ta * ta) / v;
  robot::JointTrajectory tr;
  for (int n = 0;; ++n) {
    const double t = std::min(n * 0.008, T);
    double sd, vd;
    if (t < ta)
      sd = 0.5 * amax * t * t, vd = amax * t;
    else if (t > T - ta)
      sd = d - 0.5 * amax * (T - t) * (T - t), vd = amax * (T - t);
    else
      sd = 0.5 * amax * ta * ta + v * (t - ta), vd = v;
    tr.t_s.push_back(t);
    tr.q.push_back(q0 + (q1 - q0) * (sd / d));
    tr.qd.push_back((q1 - q0) * (vd / d));
    if (t >= T) break;
  }
  return tr;
}

// The part lies at yaw (rad) on the table; the grasp is across its principal axis, from above.
// wrist_turn_deg != 0: after the carry the wrist (joint 6) turns in place by this much, as the
// task turns a part onto its hole (else KITTWIN_WRIST_TURN_DEG, a diagnostic that prints more).
GraspResult GraspAndCarry(const scene::Scene& s, int i, double yaw = 0.4,
                          double wrist_turn_deg = 0.0) {
  GraspResult r;
  const Eigen::Vector2d p_xy(0.65, -0.25);
  Rig rig(s, PartAt(s, i, p_xy.x(), p_xy.y(), yaw), {i});
  physics::World& w = rig.cell->world();
  const auto axes = geometry::ComputePrincipalAxes(s.parts[i].footprint);
  const double close_dir = yaw + axes.major_angle_rad + M_PI / 2;  // across the major axis
  const Eigen::Vector2d c_W = p_xy + Eigen::Rotation2Dd(yaw) * axes.centroid;
  // Tool point height: the fingertips end a few mm above the table.
  Pose X_above = DownTool(Eigen::Vector3d(c_W.x(), c_W.y(), s.table_top_z() + 0.3), close_dir);
  rig.StartAt(X_above);
  // Tool point height: the open fingers' lowest point ends 6 mm above the table.
  const double reach = FingerReach();
  Pose X_grasp = X_above;
  X_grasp.translation().z() = s.table_top_z() + reach + 0.006;
  SimGripper& g = rig.cell->gripper();
  if (GraspMode() != hw::GripperMode::kBasic) {
    g.SetMode(GraspMode());
    g.WaitForMotion(3.0);
  }
  if (auto m = rig.MoveTo(X_grasp, 0.25, 1.0); !m.ok()) {
    std::printf("descent failed: %s\n", m.message.c_str());
    return r;
  }
  const Pose X_WP0 = w.TruePartPose(i);
  g.Command(255, 128, GraspForce());
  r.status = g.WaitForMotion(5.0);
  rig.cell->clock().Sleep(0.3);
  if (getenv("KITTWIN_DEBUG_GRASP")) {
    const Pose X_T = rig.Tool();
    std::printf("debug: part at (%.4f %.4f %.4f), tool at (%.4f %.4f %.4f), reach %.4f\n",
                X_WP0.translation().x(), X_WP0.translation().y(), X_WP0.translation().z(),
                X_T.translation().x(), X_T.translation().y(), X_T.translation().z(), reach);
    for (const char* f : {"a", "b", "c"})
      for (int k = 1; k <= 3; ++k) {
        const int l = w.FindLink(std::string("finger_") + f + "_link_" + std::to_string(k));
        const Pose X = w.LinkPose(l);
        std::printf("  %s%d at (%.4f %.4f %.4f) touches part %d anything %d force %.2f N\n", f, k,
                    X.translation().x(), X.translation().y(), X.translation().z(),
                    w.LinkTouches(l, i), w.LinkTouches(l, -2), w.LinkContactForce(l));
      }
  }
  const Pose X_WP1 = w.TruePartPose(i);
  r.closure_mm = (X_WP1.translation() - X_WP0.translation()).norm() * 1e3;
  r.closure_deg = AngleBetween(X_WP0.linear(), X_WP1.linear()) * 180 / M_PI;
  const Pose X_TP1 = rig.Tool().inverse() * X_WP1;
  Pose X_lift = X_grasp;
  X_lift.translation().z() += 0.2;
  if (!rig.MoveTo(X_lift, 0.5, 2.0).ok()) return r;
  if (getenv("KITTWIN_DEBUG_GRASP")) {
    const Pose X = rig.Tool().inverse() * w.TruePartPose(i);
    const Eigen::Vector3d d = (X.translation() - X_TP1.translation()) * 1e3;
    const Eigen::AngleAxisd aa(X_TP1.linear().transpose() * X.linear());
    std::printf("  after lift: slip (%.2f %.2f %.2f) %.3f mm %.3f deg about T (%.2f %.2f %.2f)\n",
                d.x(), d.y(), d.z(), (X.translation() - X_TP1.translation()).norm() * 1e3,
                AngleBetween(X.linear(), X_TP1.linear()) * 180 / M_PI,
                (X_TP1.linear() * aa.axis()).x(), (X_TP1.linear() * aa.axis()).y(),
                (X_TP1.linear() * aa.axis()).z());
  }
  Pose X_carry = X_lift;
  X_carry.translation() += 0.5 * Eigen::Vector3d(-std::sin(0.0), 1.0, 0.0);
  if (!rig.MoveTo(X_carry, 1.0, kCarryAccel).ok()) return r;
  rig.cell->clock().Sleep(0.5);
  const char* turn_env = getenv("KITTWIN_WRIST_TURN_DEG");
  if (const double turn = wrist_turn_deg != 0 ? wrist_turn_deg : turn_env ? atof(turn_env) : 0.0;
      turn != 0) {
    // KITTWIN_WRIST_TURN_DEG (diagnostic): after the carry, turn the wrist (joint 6) in place as
    // the task does before a place, with a trapezoidal profile (KITTWIN_WRIST_V rad/s,
    // KITTWIN_WRIST_A rad/s^2; URScript movej's 1.05 and 1.4 by default), and print the slip.
    const double vmax = getenv("KITTWIN_WRIST_V") ? atof(getenv("KITTWIN_WRIST_V")) : 1.05;
    const double amax = getenv("KITTWIN_WRIST_A") ? atof(getenv("KITTWIN_WRIST_A")) : 1.4;
    const robot::JointVector q0 = rig.cell->arm().JointPositions();
    auto fingers = [&] {
      std::string o;
      for (int j : w.gripper_joints()) o += std::to_string(w.JointPosition(j)).substr(0, 6) + " ";
      return o;
    };
    std::printf("  fingers before the turn: %s\n", fingers().c_str());
    robot::JointVector q1 = q0;
    q1[5] += turn * M_PI / 180;
    const robot::JointTrajectory tr = JointMove(q0, q1, vmax, amax);
    if (!rig.cell->arm().Execute(tr).ok()) return r;
    std::printf("  fingers after the turn:  %s\n", fingers().c_str());
    rig.cell->clock().Sleep(0.5);
    const Pose X = rig.Tool().inverse() * w.TruePartPose(i);
    const Eigen::AngleAxisd aa(X_TP1.linear().transpose() * X.linear());
    const Eigen::Vector3d ax = X_TP1.linear() * aa.axis();
    std::printf("  after the wrist turn: %.3f mm %.3f deg about T (%.2f %.2f %.2f)\n",
                (X.translation() - X_TP1.translation()).norm() * 1e3, aa.angle() * 180 / M_PI,
                ax.x(), ax.y(), ax.z());
  }
  const Pose X_TP2 = rig.Tool().inverse() * w.TruePartPose(i);
  r.carry_mm = (X_TP2.translation() - X_TP1.translation()).norm() * 1e3;
  r.carry_deg = AngleBetween(X_TP1.linear(), X_TP2.linear()) * 180 / M_PI;
  r.drop_z = w.TruePartPose(i).translation().z() - s.table_top_z();
  r.watch = w.PartWatchOf(i);
  r.ok = true;
  return r;
}

// A part held while the wrist turns it 120 degrees onto its hole stays where the grasp holds it.
// Bullet keeps a persistent contact's normal in W, and friction anchors keep the grasp's points:
// without the normals turned with the hand (physics.contact_normals_follow_bodies) the small
// sprocket No.2 turned 4.1 degrees and moved 1.1 mm in the hand; with them 0.1 degrees.
TEST(SimGripper, APartTheWristTurnsStaysPutInTheHand) {
  const scene::Scene& s = S();
  const GraspResult r = GraspAndCarry(s, 1, 0.4, -120.0);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.carry_deg, 1.0);
  EXPECT_LT(r.carry_mm, 0.5);
}

TEST(SimGripper, ReportsContactWhenClosingOnAPart) {
  const scene::Scene& s = S();
  const GraspResult r = GraspAndCarry(s, 0);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.status.InContact());
  EXPECT_NE(r.status.gSTA, 3);  // stopped early, not at the requested 255
  for (int f = 0; f < 3; ++f) EXPECT_LT(r.status.gPO[f], 250);
  std::printf("closure slip of %s: %.3f mm %.3f deg (measurable, the double grasp's reason)\n",
              s.parts[0].name.c_str(), r.closure_mm, r.closure_deg);
  EXPECT_GT(r.closure_mm + r.closure_deg, 0.0);
}

// A motion that ends while the fingers squeeze a part settles (the flange within 0.02 mm and
// 1e-4 rad of the last knot) soon after the trajectory's end instead of waiting for the 2 s
// timeout: the squeeze leaves the wrist joints a steady few 1e-5 rad off (0.01 mm at the tool),
// which a joint-space 2e-5 rad criterion waited out in 1 of 15 of the benchmark's motions.
TEST(SimGripper, AMotionWithAPartInTheHandSettlesWithoutTheTimeout) {
  const scene::Scene& s = S();
  for (const int i : {0, 2, 6}) {
    Rig rig(s, PartAt(s, i, 0.65, -0.25, 0.0), {i});
    const auto axes = geometry::ComputePrincipalAxes(s.parts[i].footprint);
    const Eigen::Vector2d c = Eigen::Vector2d(0.65, -0.25) + axes.centroid;
    const Pose X_above = DownTool(Eigen::Vector3d(c.x(), c.y(), s.table_top_z() + 0.3),
                                  axes.major_angle_rad + M_PI / 2);
    rig.StartAt(X_above);
    Pose X_grasp = X_above;
    X_grasp.translation().z() = s.table_top_z() + FingerReach() + 0.006;
    ASSERT_TRUE(rig.MoveTo(X_grasp, 0.25, 1.0).ok());
    SimGripper& g = rig.cell->gripper();
    g.Command(255, 128, GraspForce());
    ASSERT_TRUE(g.WaitForMotion(5.0).InContact());
    rig.cell->clock().Sleep(0.3);
    ASSERT_TRUE(rig.MoveTo(X_above, 0.5, 2.0).ok());
    const robot::JointVector q0 = rig.cell->arm().JointPositions();
    robot::JointVector d;
    d << 0.6, 0.1, -0.15, 0.05, 0.0, -1.2;  // to the box, turning the part onto its hole
    for (const robot::JointVector& q1 : {robot::JointVector(q0 + d), q0}) {
      const robot::JointTrajectory tr = JointMove(rig.cell->arm().JointPositions(), q1, 2.0, 3.0);
      const double t0 = rig.cell->clock().Now();
      ASSERT_TRUE(rig.cell->arm().Execute(tr).ok());
      const double waited = rig.cell->clock().Now() - t0 - tr.duration_s();
      const robot::JointVector e = rig.cell->arm().JointPositions() - q1;
      std::printf("%s: settled %.3f s after the trajectory, joints off by up to %.1e rad\n",
                  s.parts[i].name.c_str(), waited, e.cwiseAbs().maxCoeff());
      EXPECT_LT(waited, 0.5) << s.parts[i].name;
      EXPECT_LT(e.cwiseAbs().maxCoeff(), 2e-4) << s.parts[i].name;
      EXPECT_TRUE(g.GetStatus().InContact()) << s.parts[i].name;
    }
  }
}

// Every part stays in the hand (not dropped, still in contact) after the 20 cm lift and the
// 50 cm carry at 1 m/s; the slip per part is printed (the next test asserts the bound).
TEST(SimGripper, EveryPartIsStillHeldAfterTheCarryAt1MetrePerSecond) {
  const scene::Scene& s = S();
  for (int i = 0; i < static_cast<int>(s.parts.size()); ++i) {
    const GraspResult r = GraspAndCarry(s, i);
    std::printf(
        "held %-10s gPO %3d %3d %3d | closure %.3f mm %.3f deg | carry slip %.3f mm "
        "%.3f deg | height %.1f mm\n",
        s.parts[i].name.c_str(), r.status.gPO[0], r.status.gPO[1], r.status.gPO[2], r.closure_mm,
        r.closure_deg, r.carry_mm, r.carry_deg, r.drop_z * 1e3);
    ASSERT_TRUE(r.ok) << s.parts[i].name;
    EXPECT_TRUE(r.status.InContact()) << s.parts[i].name;
    EXPECT_GT(r.drop_z, 0.15) << s.parts[i].name << " dropped";
  }
}

// The benchmark's physics watch raises no false alarm on a grasp, a 20 cm lift and a 50 cm carry
// at 1 m/s: every part's fastest point and deepest contact stay within bench::PhysicsBounds.
TEST(SimGripper, AGraspAndACarryAt1MetrePerSecondAreNoPhysicsFault) {
  const scene::Scene& s = S();
  const bench::PhysicsBounds bounds = bench::DefaultPhysicsBounds();
  for (int i = 0; i < static_cast<int>(s.parts.size()); ++i) {
    const GraspResult r = GraspAndCarry(s, i);
    ASSERT_TRUE(r.ok) << s.parts[i].name;
    std::printf("watch %-10s fastest point %.3f m/s, deepest contact %.3f mm (%s)\n",
                s.parts[i].name.c_str(), r.watch.max_speed_m_s, r.watch.max_penetration_m * 1e3,
                r.watch.deepest_into.c_str());
    bench::AttemptRecord record;
    bench::JudgePhysics({{s.parts[i].name, r.watch}}, bounds, &record);
    EXPECT_FALSE(record.physics_fault) << record.physics_fault_note;
    EXPECT_GT(r.watch.max_speed_m_s, 0.9);  // it was watched: carried at 1 m/s
  }
}

// The bound: after the 20 cm lift and the 50 cm carry at 1 m/s each part has moved in
// the hand by less than 2 mm and 2 degrees (the slip at closure is measured apart).
TEST(SimGripper, EveryPartHoldsByFrictionWhenCarriedAt1MetrePerSecond) {
  const scene::Scene& s = S();
  for (int i = 0; i < static_cast<int>(s.parts.size()); ++i) {
    const GraspResult r = GraspAndCarry(s, i);
    std::printf(
        "grasp %-10s gSTA %d gDT %d%d%d gPO %3d %3d %3d | closure %.3f mm %.3f deg | "
        "carry slip %.3f mm %.3f deg | height %.1f mm\n",
        s.parts[i].name.c_str(), r.status.gSTA, r.status.gDT[0], r.status.gDT[1], r.status.gDT[2],
        r.status.gPO[0], r.status.gPO[1], r.status.gPO[2], r.closure_mm, r.closure_deg, r.carry_mm,
        r.carry_deg, r.drop_z * 1e3);
    ASSERT_TRUE(r.ok) << s.parts[i].name;
    EXPECT_TRUE(r.status.InContact()) << s.parts[i].name;
    EXPECT_GT(r.drop_z, 0.15) << s.parts[i].name << " dropped";
    EXPECT_LT(r.carry_mm, 2.0) << s.parts[i].name;
    EXPECT_LT(r.carry_deg, 2.0) << s.parts[i].name;
  }
}

// The same carry with every part lying at 7 yaws: the grasp meets each part's sides at other
// angles. Every part stays in the hand at every yaw, and at least 42 of the 49 carries are within
// the 2 mm / 2 degree bound. Measured (docs/architecture.md): 43 of 49; the small L (No.7) turns
// 2.4-5.1 degrees at 5 of its 7 yaws, No.4 5.7 degrees at one. Before the fingers held (the
// velocity squeeze all the way): 24 of 49, No.2 turning 8-12 degrees at every yaw.
TEST(SimGripper, SlipOverSevenYawsIsMostlyWithinTheBound) {
  const scene::Scene& s = S();
  int within = 0, total = 0;
  for (const double yaw : {0.4, 1.0, 3.0, -0.7, 2.0, -2.0, 0.0}) {
    for (int i = 0; i < static_cast<int>(s.parts.size()); ++i) {
      const GraspResult r = GraspAndCarry(s, i, yaw);
      const bool ok = r.carry_mm < 2.0 && r.carry_deg < 2.0;
      std::printf("yaw %+.1f %-6s carry slip %6.3f mm %6.3f deg%s\n", yaw,
                  s.parts[i].name.c_str(), r.carry_mm, r.carry_deg, ok ? "" : "  (over)");
      ASSERT_TRUE(r.ok) << s.parts[i].name << " at yaw " << yaw;
      EXPECT_GT(r.drop_z, 0.15) << s.parts[i].name << " dropped at yaw " << yaw;
      within += ok;
      ++total;
    }
  }
  std::printf("%d of %d carries within 2 mm and 2 degrees\n", within, total);
  EXPECT_GE(within, 42);
}

}  // namespace
}  // namespace kittwin::sim
