// Turns a joint trajectory into the URScript an integrator can read before the first real move
// (`kittwin run --dry-run` writes it to DIR/urscript.script). With the default servoj style the
// program holds exactly the setpoints the real backend (UrArm) streams to kittwin_control: the
// same sampling period, time scale and servoj parameters. Joint values in rad. No exceptions.
#pragma once

#include <string>

#include "robot/joint_trajectory.h"

namespace kittwin::real {

struct UrScriptOptions {
  enum class Style {
    kServoj,  // one servoj per setpoint at period_s: the timing the planner produced (default)
    kMovej,   // one movej per knot with a blend radius: readable, timing left to the controller
  };
  Style style = Style::kServoj;
  std::string program_name = "kittwin_motion";  // a URScript identifier
  std::string comment;                          // written as "# ..." lines above the program
  double period_s = 0.008;                      // servoj t, 125 Hz
  double time_scale = 1.0;                      // >= 1 slows the whole trajectory down
  double lookahead_time_s = 0.1;                // servoj lookahead_time
  double gain = 300;                            // servoj gain
  double stop_decel_rad_s2 = 2.0;               // final stopj
  double movej_accel_rad_s2 = 1.4;              // movej style only
  double movej_speed_rad_s = 1.05;              // movej style only
  double blend_radius_m = 0.0;                  // movej style only (last knot always 0)
};

/// A complete "def <program_name>(): ... end" program for `trajectory`.
std::string TrajectoryToUrScript(const robot::JointTrajectory& trajectory,
                                 const UrScriptOptions& options);

}  // namespace kittwin::real
