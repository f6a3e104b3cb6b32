#include "serve/sim_backed_models.h"

namespace kittwin::serve {

// The protocols served here are the real backend's (src/real): its codecs and sockets.
using namespace kittwin::real;  // NOLINT(google-build-using-namespace)

SimArmModel::SimArmModel(sim::SimArm& arm, sim::SimClock& clock, double period_s)
    : arm_(arm), period_s_(period_s) {
  q_ = arm_.JointPositions();
  qd_.setZero();
  clock.AddController([this](double) {
    const robot::JointVector q = arm_.JointPositions();
    std::lock_guard<std::mutex> lock(mutex_);
    qd_ = q - q_;  // per step; only its zero-ness matters to the peer
    q_ = q;
  });
}

SimArmModel::~SimArmModel() {
  if (worker_.joinable()) worker_.join();
}

void SimArmModel::Step(double, const robot::JointVector* target, bool last_setpoint) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (running_ || !target) {
    if (!target && !running_) stream_.clear();
    return;
  }
  if (stream_.empty() || (*target - stream_.back()).cwiseAbs().maxCoeff() > 0) {
    stream_.push_back(*target);
  }
  if (!last_setpoint) return;
  robot::JointTrajectory t;
  for (size_t i = 0; i < stream_.size(); ++i) {
    t.t_s.push_back(static_cast<double>(i) * period_s_);
    t.q.push_back(stream_[i]);
  }
  stream_.clear();
  if (t.t_s.size() < 2) return;  // nothing to move
  running_ = true;
  if (worker_.joinable()) worker_.join();
  worker_ = std::thread([this, t] {
    const hw::MotionResult r = arm_.Execute(t);
    std::lock_guard<std::mutex> l(mutex_);
    results_.push_back(r);
    running_ = false;
  });
}

robot::JointVector SimArmModel::q() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return q_;
}

robot::JointVector SimArmModel::qd() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_ ? qd_ : robot::JointVector::Zero();
}

bool SimArmModel::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

std::vector<hw::MotionResult> SimArmModel::results() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return results_;
}

hw::GripperStatus SimGripperModel::Step(double dt, const real::robotiq::Request& r) {
  const bool changed = first_ || r.rACT != last_.rACT || r.rMOD != last_.rMOD ||
                       r.rGTO != last_.rGTO || r.rPR[0] != last_.rPR[0] ||
                       r.rSP[0] != last_.rSP[0] || r.rFR[0] != last_.rFR[0];
  if (changed && r.rACT) {
    const hw::GripperStatus s = gripper_.GetStatus();
    if (!s.gACT || s.gIMC != 3) gripper_.Activate(5.0);
    if (first_ || r.rMOD != last_.rMOD) gripper_.SetMode(static_cast<hw::GripperMode>(r.rMOD));
    if (r.rGTO) gripper_.Command(r.rPR[0], r.rSP[0], r.rFR[0]);
  }
  last_ = r;
  first_ = false;
  if (dt > 0) clock_.Sleep(dt);
  return gripper_.GetStatus();
}

}  // namespace kittwin::serve
