// The calibration file `kittwin calibrate` writes (DIR/calibration.yaml) and the task's cell
// description reads instead of the scene's nominal camera: image size, pinhole intrinsics
// (px), the mount X_FC (xyz_m, rpy_deg), residuals and the flange poses used. Reading is
// strict: a missing or malformed file, an unknown key, or a file that does not fit the scene
// (another image size, a mount far from the nominal one) throws InputError naming file and key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/depth_frame.h"
#include "common/pose.h"
#include "scene/scene.h"

namespace kittwin::bench {

struct CameraCalibration {
  std::string scene_name;
  CameraIntrinsics K;
  Pose X_FC = Pose::Identity();
  double reprojection_rms_px = 0, hand_eye_rms_mm = 0, hand_eye_rms_deg = 0;
  int views_planned = 0;
  std::vector<Pose> X_BF_used;  // flange in the robot base at each view used
};

/// The file's text (fixed precision: the same calibration gives the same bytes).
std::string CalibrationYaml(const CameraCalibration& c);

/// Reads `path` and checks it against `scene`'s camera: same image size; fx, fy within 20 % of
/// the scene's; the mount within 50 mm and 10 deg of camera.mount_*. `key` names where the path
/// came from (camera.calibration_file or --calibration) in a missing-file message.
CameraCalibration ReadCalibration(const std::filesystem::path& path, const scene::Scene& scene,
                                  const std::string& key);

}  // namespace kittwin::bench
