// The timed ports pass every call and its result through unchanged (the times are for
// timing.json only and are not asserted: the machine's load sets them).
#include "bench/timed_ports.h"

#include <gtest/gtest.h>

namespace kittwin::bench {
namespace {

class FakeCamera : public hw::RgbdCamera {
 protected:
  CameraIntrinsics DoIntrinsics() override {
    CameraIntrinsics K;
    K.width = 4;
    K.height = 3;
    return K;
  }
  DepthFrame DoCapture() override {
    DepthFrame f;
    f.K = DoIntrinsics();
    f.depth_mm.assign(12, 700);
    return f;
  }
};

class FakePerception : public task::Perception {
 public:
  std::vector<task::Blob> Objects(const PosedFrame&) override { return {Blob(1)}; }
  std::vector<task::Blob> Holes(const PosedFrame&) override { return {Blob(2), Blob(3)}; }
  std::vector<int> Match(const std::vector<task::Blob>& o, const std::vector<task::Blob>&,
                         bool global) override {
    return std::vector<int>(o.size(), global ? 1 : 0);
  }
  std::optional<double> PrincipalAngle(const task::Blob& b) override {
    if (b.id == 1) return std::nullopt;
    return 0.25;
  }
  double HoleRotation(const task::Blob& o, const task::Blob& h, bool robust) override {
    return o.id + 10.0 * h.id + (robust ? 100.0 : 0.0);
  }
  static task::Blob Blob(int id) {
    task::Blob b;
    b.id = id;
    return b;
  }
};

class FakeMotion : public task::Motion {
 public:
  task::MotionPlan PlanTo(const robot::JointVector&, const Pose&, uint64_t seed) override {
    task::MotionPlan p;
    p.message = "to " + std::to_string(seed);
    return p;
  }
  task::MotionPlan PlanLine(const robot::JointVector&, const Pose&) override {
    task::MotionPlan p;
    p.outcome = task::PlanOutcome::kSolved;
    return p;
  }
  bool Check(const robot::JointTrajectory&) override { return false; }
  void SetObstacles(const std::vector<task::PerceivedObstacle>& o) override {
    obstacles = static_cast<int>(o.size());
  }
  void SetHeld(const std::optional<task::PerceivedObstacle>& h, const Pose&) override {
    held = h.has_value();
  }
  void SetFingerPosition(int position) override { finger = position; }
  void SetFingerMode(robot::GripperMode m) override { mode = m; }
  double FingerReach(int from, int to) override { return from + to; }
  std::optional<robot::FingerPads> FingerPads(int position, robot::GripperMode) override {
    robot::FingerPads p;
    p.a.hi.x() = position;
    return p;
  }
  bool IsFree(const Pose& X_WF) override { return X_WF.translation().z() > 0; }
  int obstacles = -1, finger = -1;
  bool held = false;
  robot::GripperMode mode = robot::GripperMode::kBasic;
};

TEST(TimedPortsTest, TheCameraPassesItsFramesThrough) {
  FakeCamera inner;
  double t = 0;
  TimedCamera camera(inner, t);
  EXPECT_EQ(camera.Intrinsics().width, 4);
  const DepthFrame f = camera.Capture();
  EXPECT_EQ(f.depth_mm.size(), 12u);
  EXPECT_EQ(f.depth_mm[5], 700);
}

TEST(TimedPortsTest, PerceptionPassesEveryCallAndResultThrough) {
  FakePerception inner;
  double t = 0;
  TimedPerception p(inner, t);
  const PosedFrame frame;
  ASSERT_EQ(p.Objects(frame).size(), 1u);
  const auto holes = p.Holes(frame);
  ASSERT_EQ(holes.size(), 2u);
  EXPECT_EQ(holes[1].id, 3);
  EXPECT_EQ(p.Match({FakePerception::Blob(1)}, holes, true), std::vector<int>{1});
  EXPECT_EQ(p.Match({FakePerception::Blob(1)}, holes, false), std::vector<int>{0});
  EXPECT_FALSE(p.PrincipalAngle(FakePerception::Blob(1)).has_value());
  EXPECT_EQ(p.PrincipalAngle(FakePerception::Blob(2)), 0.25);
  EXPECT_EQ(p.HoleRotation(FakePerception::Blob(1), holes[0], true), 121.0);
}

TEST(TimedPortsTest, MotionPassesEveryCallAndResultThrough) {
  FakeMotion inner;
  double t = 0;
  TimedMotion m(inner, t);
  const robot::JointVector q = robot::JointVector::Zero();
  EXPECT_EQ(m.PlanTo(q, Pose::Identity(), 7).message, "to 7");
  EXPECT_TRUE(m.PlanLine(q, Pose::Identity()).ok());
  EXPECT_FALSE(m.Check(robot::JointTrajectory{}));
  m.SetObstacles(std::vector<task::PerceivedObstacle>(3));
  EXPECT_EQ(inner.obstacles, 3);
  m.SetHeld(task::PerceivedObstacle{}, Pose::Identity());
  EXPECT_TRUE(inner.held);
  m.SetFingerPosition(120);
  EXPECT_EQ(inner.finger, 120);
  m.SetFingerMode(robot::GripperMode::kPinch);
  EXPECT_EQ(inner.mode, robot::GripperMode::kPinch);
  EXPECT_EQ(m.FingerReach(2, 5), 7.0);
  EXPECT_EQ(m.FingerPads(9, robot::GripperMode::kPinch)->a.hi.x(), 9.0);  // passed on
  EXPECT_FALSE(m.IsFree(Pose::Identity()));
}

}  // namespace
}  // namespace kittwin::bench
