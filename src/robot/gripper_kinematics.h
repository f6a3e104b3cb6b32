// Robotiq 3-finger kinematics from its data sheet: the finger joint angles (rad) a position
// command 0..255 gives with no contact (the underactuated table), per operation mode, the
// scissor angles of fingers B and C, and the tool point X_FT. Angles are clamped into the
// joint ranges. Frames: F = UR10 flange; T = tool point, 0.0875 m out of the palm, axes as F.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/pose.h"
#include "robot/gripper_mode.h"

namespace kittwin::robot {

/// Joint ranges (rad) of the data sheet.
struct GripperRanges {
  double proximal_lo = 0.0495, proximal_hi = 1.2218;
  double middle_lo = 0.0, middle_hi = 1.5708;
  double distal_lo = -1.2217, distal_hi = -0.0523;
  double scissor_lo = -0.1784, scissor_hi = 0.192;
};

struct FingerAngles {
  double proximal = 0.0;  // joint_1
  double middle = 0.0;    // joint_2
  double distal = 0.0;    // joint_3
};

/// All joint positions of the gripper URDF for a command. Scissor: positive turns B and C
/// towards each other (pinch), negative spreads them (wide).
struct GripperJoints {
  FingerAngles a, b, c;
  double scissor_b = 0.0, scissor_c = 0.0;

  /// (URDF joint name, position) pairs for assets/robots/robotiq_3f.urdf.
  std::vector<std::pair<std::string, double>> Named() const;
};

/// The data sheet's no-contact closing table for one finger at position p (0..255, clamped;
/// fractional counts allowed), in basic mode, clamped into the ranges.
FingerAngles FingerAnglesAt(double p, const GripperRanges& ranges = GripperRanges());

/// The position command the table uses in `mode`: in pinch mode the range is scaled by 177/255.
double EffectivePosition(double p, GripperMode mode);

/// Scissor angle (rad) of fingers B and C in `mode`: basic 0, pinch +0.1919 (clamped into the
/// range), wide at the spreading limit, scissor mode linear in `scissor_p` over the range
/// (0 = spread, 255 = pinched).
double ScissorAngle(GripperMode mode, double scissor_p = 0.0,
                    const GripperRanges& ranges = GripperRanges());

/// Joint positions for every finger at the same position command (no contact).
GripperJoints GripperJointsAt(double p, GripperMode mode, double scissor_p = 0.0,
                              const GripperRanges& ranges = GripperRanges());

/// X_FT: the tool point in the flange frame of assets/robots/robotiq_3f.urdf, (0, 0, 0.1575) m,
/// identity rotation (0.07 m flange to palm origin, then 0.0875 m out of the palm).
Pose ToolPointInFlange();

/// Tool point offset out of the palm along the approach axis (m), data sheet.
inline constexpr double kToolPointOutOfPalm_m = 0.0875;

}  // namespace kittwin::robot
