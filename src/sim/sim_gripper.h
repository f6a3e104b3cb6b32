// The simulated Robotiq 3-finger gripper behind hw::Gripper, in the gripper's own terms:
// modes, position / speed / force 0-255, and gIMC / gSTA / gDTx / gPOx status. Each finger has
// an actuator position that advances at the commanded speed; its phalanges follow the data
// sheet's no-contact table until a phalanx is stopped by contact, which then squeezes with the
// commanded force while the remaining travel goes to the next phalanx (underactuation). Grasps
// hold by contact and friction only. Throws InputError if the world has no 3-finger gripper.
#pragma once

#include <array>

#include "hw/gripper.h"
#include "sim/sim_clock.h"
#include "physics/world.h"

namespace kittwin::sim {

struct SimGripperOptions {
  double kp = 0.3;  // finger position servo, fraction of error per step
  // Joint torque = grip force x lever: the distance from each joint to the fingertip pad
  // (proximal, middle, distal), so that every joint can carry the commanded fingertip force.
  std::array<double, 3> lever_m{0.10, 0.065, 0.03};
  double min_force_n = 15.0;        // force 0 (data sheet 15-60 N)
  double max_force_n = 60.0;        // force 255
  double min_speed_m_s = 0.022;     // speed 0 (data sheet 22-110 mm/s)
  double max_speed_m_s = 0.110;     // speed 255
  double finger_stroke_m = 0.0775;  // fingertip travel of a finger from 0 to 255 (155 mm / 2)
  double block_lag_rad = 0.08;      // a phalanx lagging its target this much, stalled, is blocked
  double stall_speed_rad_s = 0.05;
  double contact_lag_rad = 0.01;  // ... or this much while touching something
  double activation_s = 1.0;
  /// Once a finger is stopped by contact its actuator keeps driving every phalanx with the
  /// grip torque (the linkage pushes the whole finger), not only the stopped one.
  bool squeeze_whole_finger = false;
  /// Opening starts from where the phalanges are, not from the no-contact table: a phalanx
  /// stopped short of the table would otherwise snap closed by the difference as the fingers let
  /// go, and flick the part (measured: released parts moved 5-12 mm, one 12 cm).
  bool smooth_opening = true;
  /// A finger stopped by contact cannot be pushed open (the real drive is a worm gear): its
  /// joints cannot open beyond where they were when it stopped. Off, finger A (alone against B
  /// and C) gave way and small parts slid 8-10 mm in the hand during a carry.
  bool non_backdrivable = true;
  /// Fingers stopped by contact none of whose phalanges has touched anything for this long have
  /// lost their object: they close on to the commanded position (gDT 3 when there), as the real
  /// gripper's fingers do when a part slips out (0: never).
  double lost_contact_s = 0.1;
  /// Once all three fingers have been stopped by contact for this long (0: never), each
  /// squeezing phalanx holds: its drive becomes a position servo, with the same grip torque,
  /// aimed hold_preload_rad beyond where the phalanx is then (the worm gear holds the actuator;
  /// the preload is the squeeze it left). A velocity squeeze kept on turns the pads inward for as
  /// long as they touch: they roll on their edges, push the part against finger A, whose limits
  /// the solver holds only softly, and the part turned 2.4-16 degrees in the hand during a carry
  /// (sim_gripper_test's yaw sweep: 24 of 49 carries within 2 mm / 2 degrees, now 43). Holding
  /// from the first stop (0.05 s) dropped light parts, the fingers having stopped one by one.
  double hold_after_s = 0.2;
  double hold_preload_rad = 0.03;
};

class SimGripper : public hw::Gripper {
 public:
  SimGripper(physics::World& world, SimClock& clock, const SimGripperOptions& options = {});

  /// Puts the fingers at position `p` (open = 0) at rest, activated (initial state).
  void ResetTo(uint8_t p = 0);
  /// The actuator position (counts, fractional) of finger f = 0..2 (A, B, C).
  double FingerPosition(int f) const { return fingers_[f].g; }
  /// True if phalanx k (0 proximal, 1 middle, 2 distal) of finger f is stopped by contact.
  bool PhalanxStopped(int f, int k) const { return fingers_[f].locked[k]; }

 protected:
  bool DoActivate(double timeout_s) override;
  void DoSetMode(hw::GripperMode mode) override;
  void DoCommand(uint8_t position, uint8_t speed, uint8_t force) override;
  hw::GripperStatus DoGetStatus() override;
  hw::GripperStatus DoWaitForMotion(double timeout_s) override;

 private:
  struct Finger {
    std::array<int, 3> joint{};  // world joint indices, proximal..distal
    std::array<int, 3> link{};   // world link indices of the phalanges
    double g = 0.0;              // actuator position, counts
    std::array<bool, 3> locked{};
    std::array<double, 3> lock_angle{};
    std::array<double, 3> lock_g{};  // actuator position at which each phalanx stopped
    std::array<double, 3> ratchet{};
    std::array<bool, 3> ratchet_on{};
    std::array<bool, 3> hold_on{};   // holding (hold_after_s): a position servo at hold_q
    std::array<double, 3> hold_q{};
    // Opening from where contact left the phalanges: their offsets from the no-contact table at
    // the start of the opening, faded out as the actuator returns (no joint snaps to the table).
    bool opening = false;
    double open_g0 = 0.0;
    std::array<double, 3> open_offset{};
    uint8_t dt = 3;  // gDT: 0 moving, 2 contact closing, 1 contact opening, 3 at target
  };
  void Servo(double t);
  std::array<double, 3> Targets(const Finger& f) const;
  physics::World& world_;
  SimClock& clock_;
  SimGripperOptions options_;
  std::array<Finger, 3> fingers_;
  double untouched_s_ = 0.0;  // how long the stopped fingers have touched nothing
  double all_stopped_s_ = 0.0;  // how long all three fingers have been stopped by contact
  std::array<int, 2> scissor_{-1, -1};
  hw::GripperMode mode_ = hw::GripperMode::kBasic;
  bool active_ = false;
  bool go_ = false;
  double activated_at_ = -1.0;
  uint8_t position_ = 0, speed_ = 255, force_ = 128;
};

}  // namespace kittwin::sim
