#include "real/dry_run_arm.h"

#include <sstream>

#include "common/file_io.h"
#include "real/motion_guard.h"

namespace kittwin::real {

UrScriptOptions ScriptOptionsFor(const UrArmConfig& c) {
  UrScriptOptions o;
  o.period_s = c.servo_period_s;
  o.time_scale = c.time_scale;
  o.lookahead_time_s = c.servo_lookahead_s;
  o.gain = c.servo_gain;
  o.stop_decel_rad_s2 = c.stop_decel_rad_s2;
  return o;
}

DryRunArm::DryRunArm(hw::Arm& inner, UrArmConfig config) : inner_(inner), config_(std::move(config)) {
  std::ostringstream s;
  s << "# kittwin dry run: the motions the real backend would stream to kittwin_control\n"
    << "# (servoj setpoints at " << 1.0 / config_.servo_period_s << " Hz, time scale "
    << config_.time_scale << ", joint speed cap " << config_.limits.max_joint_speed_rad_s
    << " rad/s, flange speed cap " << config_.limits.max_tcp_speed_m_s << " m/s).\n"
    << "# Each program below is equivalent to one streamed motion; they are not meant to be\n"
    << "# sent as one file.\n\n";
  script_ = s.str();
}

void DryRunArm::WriteScript(const std::filesystem::path& path) const {
  WriteFileAtomic(path, script_);
}

hw::MotionResult DryRunArm::DoExecute(const robot::JointTrajectory& trajectory) {
  const int index = ++motions_;
  const std::string name = "kittwin_motion_" + std::to_string(index);
  const hw::ArmState state = inner_.GetState();
  std::string refusal;
  const double start_error = (trajectory.q.front() - state.q).cwiseAbs().maxCoeff();
  if (start_error > config_.start_tolerance_rad) {
    std::ostringstream m;
    m << "the trajectory starts " << start_error << " rad away from the actual joints";
    refusal = m.str();
  } else {
    const auto setpoints = SampleTrajectory(trajectory, config_.servo_period_s, config_.time_scale);
    if (auto why = CheckSetpoints(setpoints, config_.servo_period_s, config_.limits)) {
      refusal = *why;
    }
  }
  if (!refusal.empty()) {
    script_ += "# " + name + " REFUSED by the real backend: " + refusal + "\n\n";
    refusals_.push_back(name + ": " + refusal);
    return {hw::MotionStatus::kRejected, refusal};
  }
  UrScriptOptions o = ScriptOptionsFor(config_);
  o.program_name = name;
  script_ += TrajectoryToUrScript(trajectory, o) + "\n";
  return inner_.Execute(trajectory);
}

}  // namespace kittwin::real
