// Decorators of the task's ports that add the wall time (s) spent inside each call to a stage's
// counter: the camera's capture (render), perception (vision), motion planning (planning). For
// timing.json only: they never change a call or its result, and nothing decides on the times.
#pragma once

#include <optional>
#include <vector>

#include "hw/rgbd_camera.h"
#include "task/motion.h"
#include "task/perception.h"

namespace kittwin::bench {

/// Wall seconds per stage of one iteration; physics is what is left of the iteration's wall time.
struct StageTimes {
  double render = 0, vision = 0, planning = 0;
};

class TimedCamera : public hw::RgbdCamera {
 public:
  TimedCamera(hw::RgbdCamera& inner, double& seconds) : inner_(inner), t_(seconds) {}

 protected:
  CameraIntrinsics DoIntrinsics() override { return inner_.Intrinsics(); }
  DepthFrame DoCapture() override;

 private:
  hw::RgbdCamera& inner_;
  double& t_;
};

class TimedPerception : public task::Perception {
 public:
  TimedPerception(task::Perception& inner, double& seconds) : inner_(inner), t_(seconds) {}
  std::vector<task::Blob> Objects(const PosedFrame& f) override;
  std::vector<task::Blob> Holes(const PosedFrame& f) override;
  std::vector<int> Match(const std::vector<task::Blob>& o, const std::vector<task::Blob>& h,
                         bool global) override;
  std::optional<double> PrincipalAngle(const task::Blob& b) override;
  double HoleRotation(const task::Blob& o, const task::Blob& h, bool robust) override;

 private:
  task::Perception& inner_;
  double& t_;
};

/// The finger calls (position, mode, reach, pads) are passed on untimed: they plan nothing.
class TimedMotion : public task::Motion {
 public:
  TimedMotion(task::Motion& inner, double& seconds) : inner_(inner), t_(seconds) {}
  task::MotionPlan PlanTo(const robot::JointVector& q, const Pose& X, uint64_t seed) override;
  task::MotionPlan PlanLine(const robot::JointVector& q, const Pose& X) override;
  bool Check(const robot::JointTrajectory& t) override;
  void SetObstacles(const std::vector<task::PerceivedObstacle>& o) override;
  void SetHeld(const std::optional<task::PerceivedObstacle>& h, const Pose& X) override;
  void SetFingerPosition(int position) override { inner_.SetFingerPosition(position); }
  void SetFingerMode(robot::GripperMode mode) override { inner_.SetFingerMode(mode); }
  double FingerReach(int from, int to) override { return inner_.FingerReach(from, to); }
  std::optional<robot::FingerPads> FingerPads(int position, robot::GripperMode mode) override {
    return inner_.FingerPads(position, mode);
  }
  bool IsFree(const Pose& X_WF) override;

 private:
  task::Motion& inner_;
  double& t_;
};

}  // namespace kittwin::bench
