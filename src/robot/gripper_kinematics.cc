#include "robot/gripper_kinematics.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace kittwin::robot {

std::vector<std::pair<std::string, double>> GripperJoints::Named() const {
  std::vector<std::pair<std::string, double>> out;
  out.emplace_back("palm_finger_b_joint", scissor_b);
  out.emplace_back("palm_finger_c_joint", scissor_c);
  const std::pair<const char*, const FingerAngles*> fingers[] = {{"a", &a}, {"b", &b}, {"c", &c}};
  for (const auto& [n, f] : fingers) {
    const std::string base = std::string("finger_") + n + "_joint_";
    out.emplace_back(base + "1", f->proximal);
    out.emplace_back(base + "2", f->middle);
    out.emplace_back(base + "3", f->distal);
  }
  return out;
}

FingerAngles FingerAnglesAt(double p, const GripperRanges& r) {
  p = std::clamp(p, 0.0, 255.0);
  FingerAngles f;
  if (p <= 140.0) {  // proximal closes, distal keeps the tip orientation
    f.proximal = (70.0 / 148.0) * p * kDeg;
    f.middle = 0.0;
    f.distal = -(70.0 / 140.0) * p * kDeg;
  } else if (p <= 240.0) {  // proximal at its stop, the middle phalanx closes
    f.proximal = 70.0 * kDeg;
    f.middle = 0.9 * (p - 140.0) * kDeg;
    f.distal = -55.0 * kDeg;
  } else {
    f.proximal = 70.0 * kDeg;
    f.middle = 90.0 * kDeg;
    f.distal = -55.0 * kDeg;
  }
  f.proximal = std::clamp(f.proximal, r.proximal_lo, r.proximal_hi);
  f.middle = std::clamp(f.middle, r.middle_lo, r.middle_hi);
  f.distal = std::clamp(f.distal, r.distal_lo, r.distal_hi);
  return f;
}

double EffectivePosition(double p, GripperMode mode) {
  p = std::clamp(p, 0.0, 255.0);
  return mode == GripperMode::kPinch ? p * (177.0 / 255.0) : p;
}

double ScissorAngle(GripperMode mode, double scissor_p, const GripperRanges& r) {
  switch (mode) {
    case GripperMode::kBasic: return 0.0;
    case GripperMode::kPinch: return std::clamp(0.1919, r.scissor_lo, r.scissor_hi);
    case GripperMode::kWide: return r.scissor_lo;
    case GripperMode::kScissor:
      return r.scissor_lo + (r.scissor_hi - r.scissor_lo) * std::clamp(scissor_p, 0.0, 255.0) / 255.0;
  }
  return 0.0;
}

GripperJoints GripperJointsAt(double p, GripperMode mode, double scissor_p,
                              const GripperRanges& ranges) {
  GripperJoints g;
  const FingerAngles f = FingerAnglesAt(EffectivePosition(p, mode), ranges);
  g.a = g.b = g.c = f;
  g.scissor_b = g.scissor_c = ScissorAngle(mode, scissor_p, ranges);
  return g;
}

Pose ToolPointInFlange() {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.0, 0.07 + kToolPointOutOfPalm_m);
  return X;
}

}  // namespace kittwin::robot
