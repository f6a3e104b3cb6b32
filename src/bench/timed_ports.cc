#include "bench/timed_ports.h"

#include <chrono>

namespace kittwin::bench {

namespace {

using Clock = std::chrono::steady_clock;

// f(), with the wall time it took added to t.
template <typename F>
auto Timed(double& t, F f) {
  const auto t0 = Clock::now();
  auto r = f();
  t += std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace

DepthFrame TimedCamera::DoCapture() {
  return Timed(t_, [&] { return inner_.Capture(); });
}

std::vector<task::Blob> TimedPerception::Objects(const PosedFrame& f) {
  return Timed(t_, [&] { return inner_.Objects(f); });
}
std::vector<task::Blob> TimedPerception::Holes(const PosedFrame& f) {
  return Timed(t_, [&] { return inner_.Holes(f); });
}
std::vector<int> TimedPerception::Match(const std::vector<task::Blob>& o,
                                        const std::vector<task::Blob>& h, bool global) {
  return Timed(t_, [&] { return inner_.Match(o, h, global); });
}
std::optional<double> TimedPerception::PrincipalAngle(const task::Blob& b) {
  return Timed(t_, [&] { return inner_.PrincipalAngle(b); });
}
double TimedPerception::HoleRotation(const task::Blob& o, const task::Blob& h, bool robust) {
  return Timed(t_, [&] { return inner_.HoleRotation(o, h, robust); });
}

task::MotionPlan TimedMotion::PlanTo(const robot::JointVector& q, const Pose& X, uint64_t seed) {
  return Timed(t_, [&] { return inner_.PlanTo(q, X, seed); });
}
task::MotionPlan TimedMotion::PlanLine(const robot::JointVector& q, const Pose& X) {
  return Timed(t_, [&] { return inner_.PlanLine(q, X); });
}
bool TimedMotion::Check(const robot::JointTrajectory& t) {
  return Timed(t_, [&] { return inner_.Check(t); });
}
void TimedMotion::SetObstacles(const std::vector<task::PerceivedObstacle>& o) {
  Timed(t_, [&] {
    inner_.SetObstacles(o);
    return 0;
  });
}
void TimedMotion::SetHeld(const std::optional<task::PerceivedObstacle>& h, const Pose& X) {
  Timed(t_, [&] {
    inner_.SetHeld(h, X);
    return 0;
  });
}
bool TimedMotion::IsFree(const Pose& X_WF) {
  return Timed(t_, [&] { return inner_.IsFree(X_WF); });
}

}  // namespace kittwin::bench
