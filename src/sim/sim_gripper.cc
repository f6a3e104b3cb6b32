#include "sim/sim_gripper.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/units.h"
#include "robot/gripper_kinematics.h"

namespace kittwin::sim {

namespace {
// The no-contact table's rate of the phalanx that closes first, per count (rad).
constexpr double kProximalRate = (70.0 / 148.0) * kDeg;
constexpr double kMiddleRate = 0.9 * kDeg;
}  // namespace

SimGripper::SimGripper(physics::World& world, SimClock& clock, const SimGripperOptions& options)
    : world_(world), clock_(clock), options_(options) {
  const char* names[3] = {"a", "b", "c"};
  for (int f = 0; f < 3; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::string j = std::string("finger_") + names[f] + "_joint_" + std::to_string(k + 1);
      const std::string l = std::string("finger_") + names[f] + "_link_" + std::to_string(k + 1);
      fingers_[f].joint[k] = world_.FindJoint(j);
      fingers_[f].link[k] = world_.FindLink(l);
      if (fingers_[f].joint[k] < 0 || fingers_[f].link[k] < 0)
        throw InputError("src/sim: the gripper model has no joint '" + j + "' or link '" + l + "'");
    }
  }
  scissor_ = {world_.FindJoint("palm_finger_b_joint"), world_.FindJoint("palm_finger_c_joint")};
  clock_.AddController([this](double t) { Servo(t); });
}

void SimGripper::ResetTo(uint8_t p) {
  const robot::GripperJoints gj = robot::GripperJointsAt(p, mode_);
  const robot::FingerAngles* fa[3] = {&gj.a, &gj.b, &gj.c};
  for (int f = 0; f < 3; ++f) {
    Finger& F = fingers_[f];
    F.g = p;
    F.locked = {false, false, false};
    F.dt = 3;
    world_.ResetJointPosition(F.joint[0], fa[f]->proximal);
    world_.ResetJointPosition(F.joint[1], fa[f]->middle);
    world_.ResetJointPosition(F.joint[2], fa[f]->distal);
  }
  for (int s = 0; s < 2; ++s)
    if (scissor_[s] >= 0)
      world_.ResetJointPosition(scissor_[s], s == 0 ? gj.scissor_b : gj.scissor_c);
  position_ = p;
  active_ = true;
  go_ = true;
  activated_at_ = clock_.Now() - options_.activation_s;
}

std::array<double, 3> SimGripper::Targets(const Finger& F) const {
  // No contact: the data sheet's table at the actuator position. A stopped phalanx keeps its
  // angle; the travel after it stopped goes to the next phalanx, at the rate the stopped one had.
  const double pe = robot::EffectivePosition(F.g, mode_);
  const robot::FingerAngles free = robot::FingerAnglesAt(pe);
  std::array<double, 3> t = {free.proximal, free.middle, free.distal};
  const robot::GripperRanges r;
  if (F.locked[0]) {
    const double extra = std::max(0.0, F.g - F.lock_g[0]);
    t[0] = F.lock_angle[0];
    const robot::FingerAngles at_lock =
        robot::FingerAnglesAt(robot::EffectivePosition(F.lock_g[0], mode_));
    t[1] = std::clamp(at_lock.middle + kProximalRate * extra + (free.middle - at_lock.middle),
                      r.middle_lo, r.middle_hi);
    t[2] = at_lock.distal;  // the tip stops turning back once the base is held
  }
  if (F.locked[1]) {
    const double extra = std::max(0.0, F.g - F.lock_g[1]);
    t[1] = F.lock_angle[1];
    t[2] = std::clamp(F.lock_angle[2] + kMiddleRate * extra, r.distal_lo, r.distal_hi);
  }
  if (F.locked[2]) t[2] = F.lock_angle[2];
  return t;
}

void SimGripper::Servo(double /*t*/) {
  const double force_n =
      options_.min_force_n + (options_.max_force_n - options_.min_force_n) * force_ / 255.0;
  const double dt = clock_.step_s();
  const double speed_m_s =
      options_.min_speed_m_s + (options_.max_speed_m_s - options_.min_speed_m_s) * speed_ / 255.0;
  const double counts_per_s = 255.0 * speed_m_s / options_.finger_stroke_m;
  for (int s = 0; s < 2; ++s) {
    if (scissor_[s] < 0) continue;
    const double target = robot::ScissorAngle(mode_);
    world_.SetJointMotor(scissor_[s], target, 0.0, options_.kp, 1.0, 10.0);
  }
  // Stopped on a part that is no longer there (no finger touches anything): the actuators drive
  // on toward the command. A finger that stopped without touching, beside two that hold the
  // part, stays where it is.
  if (options_.lost_contact_s > 0) {
    bool stopped = false, touching = false;
    for (const Finger& F : fingers_) {
      if (F.dt != 2) continue;
      stopped = true;
      for (int k = 0; k < 3 && !touching; ++k) touching = world_.LinkTouches(F.link[k], -2);
    }
    untouched_s_ = stopped && !touching ? untouched_s_ + dt : 0.0;
    if (untouched_s_ > options_.lost_contact_s) {
      untouched_s_ = 0.0;
      for (Finger& F : fingers_) {
        if (F.dt != 2) continue;
        F.locked = {false, false, false};
        F.dt = 0;
      }
    }
  }
  const bool all_stopped = std::all_of(fingers_.begin(), fingers_.end(),
                                       [](const Finger& F) { return F.dt == 2; });
  all_stopped_s_ = all_stopped ? all_stopped_s_ + dt : 0.0;
  const bool hold = options_.hold_after_s > 0 && all_stopped_s_ >= options_.hold_after_s;
  for (Finger& F : fingers_) {
    const double goal = active_ ? (go_ ? position_ : F.g) : 0.0;
    const bool closing = goal > F.g;
    // Phalanges stop where contact or a blocked joint holds them (closing only).
    if (closing || F.dt == 2) {
      const auto targets = Targets(F);
      for (int k = 0; k < 3; ++k) {
        if (F.locked[k]) continue;
        const double q = world_.JointPosition(F.joint[k]);
        // Proximal and middle close positive; the distal may be driven either way.
        const double lag = k == 2 ? std::abs(targets[k] - q) : targets[k] - q;
        const bool touching = world_.LinkTouches(F.link[k], -2);
        const bool stalled =
            std::abs(world_.JointVelocity(F.joint[k])) < options_.stall_speed_rad_s;
        if ((touching && lag > options_.contact_lag_rad) ||
            (stalled && lag > options_.block_lag_rad)) {
          F.locked[k] = true;
          F.lock_angle[k] = q;
          F.lock_g[k] = F.g;
          if (k == 0) F.lock_angle[2] = world_.JointPosition(F.joint[2]);
        }
      }
    }
    const bool stalled = F.locked[2] || (F.locked[1] && F.locked[0]);
    if (!closing) {
      // Opening (or holding): a new open command releases every phalanx.
      if (goal < F.g - 1e-9) {
        if (!F.opening && options_.smooth_opening) {
          F.opening = true;
          F.open_g0 = F.g;
          const robot::FingerAngles table =
              robot::FingerAnglesAt(robot::EffectivePosition(F.g, mode_));
          const double free[3] = {table.proximal, table.middle, table.distal};
          for (int k = 0; k < 3; ++k) {
            F.open_offset[k] = world_.JointPosition(F.joint[k]) - free[k];
          }
        }
        F.locked = {false, false, false};
        F.g = std::max(goal, F.g - counts_per_s * dt);
        F.dt = F.g <= goal + 1e-9 ? 3 : 0;
      } else if (F.dt == 0) {
        F.dt = 3;
      }
    } else if (stalled) {
      F.opening = false;
      F.dt = 2;
    } else {
      F.g = std::min(goal, F.g + counts_per_s * dt);
      F.dt = F.g >= goal - 1e-9 ? (F.locked[0] || F.locked[1] ? 2 : 3) : 0;
    }
    if (closing) F.opening = false;
    auto targets = Targets(F);
    if (F.opening && F.open_g0 > 1e-9) {
      const double fade = std::clamp(F.g / F.open_g0, 0.0, 1.0);
      for (int k = 0; k < 3; ++k) targets[k] += F.open_offset[k] * fade;
    }
    const bool squeeze_all = options_.squeeze_whole_finger && F.dt == 2;
    // The drive is a worm gear: a finger stopped by contact cannot be pushed open. When it
    // stops, each joint's lower limit is set where the joint is (once: a limit that followed the
    // squeezing phalanges inward would tighten the grasp step by step); opening releases them.
    for (int k = 0; k < 3; ++k) {
      if (options_.non_backdrivable && F.dt == 2) {
        if (!F.ratchet_on[k]) {
          F.ratchet[k] = world_.JointPosition(F.joint[k]);
          F.ratchet_on[k] = true;
          world_.SetJointLimits(F.joint[k], F.ratchet[k], 1e9);
        }
      } else if (F.ratchet_on[k]) {
        F.ratchet_on[k] = false;
        world_.SetJointLimits(F.joint[k], 1.0, 0.0);
      }
    }
    for (int k = 0; k < 3; ++k) {
      const bool squeezing = (F.locked[k] || squeeze_all) && F.dt != 3;
      if (squeezing && hold) {
        if (!F.hold_on[k]) {
          F.hold_on[k] = true;
          F.hold_q[k] = world_.JointPosition(F.joint[k]) + options_.hold_preload_rad;
        }
        world_.SetJointMotor(F.joint[k], F.hold_q[k], 0.0, options_.kp, 1.0,
                             force_n * options_.lever_m[k]);
        continue;
      }
      F.hold_on[k] = false;
      if (squeezing) {
        // Squeeze: a velocity servo toward closing, saturated at the grip torque.
        world_.SetJointMotor(F.joint[k], 0.0, 0.5, 0.0, 1.0, force_n * options_.lever_m[k]);
      } else {
        world_.SetJointMotor(F.joint[k], targets[k], 0.0, options_.kp, 1.0,
                             force_n * options_.lever_m[k]);
      }
    }
  }
}

bool SimGripper::DoActivate(double timeout_s) {
  if (!active_) {
    active_ = true;
    go_ = true;
    position_ = 0;
    activated_at_ = clock_.Now();
  }
  const double deadline = clock_.Now() + timeout_s;
  while (clock_.Now() < activated_at_ + options_.activation_s) {
    if (clock_.Now() >= deadline) return false;
    clock_.Step();
  }
  return true;
}

void SimGripper::DoSetMode(hw::GripperMode mode) { mode_ = mode; }

void SimGripper::DoCommand(uint8_t position, uint8_t speed, uint8_t force) {
  for (Finger& F : fingers_)
    if (position < F.g) F.locked = {false, false, false};
  position_ = position;
  speed_ = speed;
  force_ = force;
  go_ = true;
  for (Finger& F : fingers_)
    if (std::abs(F.g - position) > 1e-9 &&
        !(position > F.g && (F.locked[2] || (F.locked[0] && F.locked[1]))))
      F.dt = 0;
}

hw::GripperStatus SimGripper::DoGetStatus() {
  hw::GripperStatus s;
  s.gACT = active_;
  s.gMOD = static_cast<uint8_t>(mode_);
  s.gGTO = go_;
  s.gIMC = !active_ ? 0 : (clock_.Now() >= activated_at_ + options_.activation_s ? 3 : 1);
  int moving = 0, contact = 0;
  for (int f = 0; f < 3; ++f) {
    const Finger& F = fingers_[f];
    s.gDT[f] = F.dt;
    s.gPR[f] = position_;
    s.gPO[f] = static_cast<uint8_t>(std::lround(std::clamp(F.g, 0.0, 255.0)));
    s.gCU[f] = F.dt == 2 ? static_cast<uint8_t>(10 + force_ / 4) : 0;
    if (F.dt == 0) ++moving;
    if (F.dt == 1 || F.dt == 2) ++contact;
  }
  s.gDT[3] = 3;
  s.gPR[3] = s.gPO[3] = 0;
  if (s.gIMC != 3 || moving > 0)
    s.gSTA = 0;
  else if (contact == 3)
    s.gSTA = 2;
  else if (contact > 0)
    s.gSTA = 1;
  else
    s.gSTA = 3;
  return s;
}

hw::GripperStatus SimGripper::DoWaitForMotion(double timeout_s) {
  const double deadline = clock_.Now() + timeout_s;
  hw::GripperStatus s = DoGetStatus();
  while (s.gSTA == 0 && clock_.Now() < deadline) {
    clock_.Step();
    s = DoGetStatus();
  }
  return s;
}

}  // namespace kittwin::sim
