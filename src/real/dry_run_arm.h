// An hw::Arm decorator for `kittwin run --dry-run`: every trajectory is checked exactly as UrArm
// would check it before sending (start near the actual joints, joint limits, workspace box,
// speed caps after time_scale) and turned into the URScript of TrajectoryToUrScript; accepted
// motions are then executed by the wrapped arm (the twin), refused ones return kRejected as the
// real cell would, with a "# REFUSED" note in the script. Nothing connects to any hardware.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hw/arm.h"
#include "real/ur_arm.h"
#include "real/ur_script_writer.h"

namespace kittwin::real {

/// The script options that match what UrArm streams with `config` (period, time scale, servo).
UrScriptOptions ScriptOptionsFor(const UrArmConfig& config);

class DryRunArm : public hw::Arm {
 public:
  /// `inner` must outlive this object; `config` gives the limits, time scale and servo settings.
  DryRunArm(hw::Arm& inner, UrArmConfig config);

  /// Header (the control program's register map is not repeated) + one program per motion.
  const std::string& script() const { return script_; }
  int motions() const { return motions_; }
  const std::vector<std::string>& refusals() const { return refusals_; }
  /// Writes script() to `path` atomically (RuntimeFailure if it cannot).
  void WriteScript(const std::filesystem::path& path) const;

 protected:
  hw::ArmState DoGetState() override { return inner_.GetState(); }
  hw::MotionResult DoExecute(const robot::JointTrajectory& trajectory) override;
  void DoStop() override { inner_.Stop(); }

 private:
  hw::Arm& inner_;
  UrArmConfig config_;
  std::string script_;
  int motions_ = 0;
  std::vector<std::string> refusals_;
};

}  // namespace kittwin::real
