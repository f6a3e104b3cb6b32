// `kittwin calibrate`'s machinery: the calibration plan from the scene's calibration: section,
// the procedure (task/camera_calibration.h) on given hardware, and its files in DIR:
// calibration.yaml (bench/calibration_file.h), report.md and board.png (one view's corners).
// In the twin the cell is built with the true camera mount (errors.hand_eye) and the plate, and
// the report compares the result with the truth. InputError for a scene without calibration:,
// RuntimeFailure when too few views of the board were found.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "bench/calibration_file.h"
#include "scene/scene.h"
#include "task/camera_calibration.h"
#include "task/cell_description.h"
#include "task/task_ports.h"

namespace kittwin::bench {

/// The plan of scene.calibration (InputError naming calibration when the section is missing).
task::CalibrationPlan CalibrationPlanFromScene(const scene::Scene& scene);

/// What the twin knows and the real cell does not: the camera as built.
struct CameraTruth {
  Pose X_FC = Pose::Identity();
  CameraIntrinsics K;
};

/// Runs the plan on `hw` (arm, camera; clock may be null) with the nominal cell description
/// of `scene`, writes the files into `out` and returns what calibration.yaml holds.
CameraCalibration CalibrateAndWrite(const scene::Scene& scene, const task::TaskHardware& hw,
                                    uint64_t seed, const std::filesystem::path& out,
                                    const std::optional<CameraTruth>& truth);

/// The same in the twin: the cell laid out as iteration 0 of `seed` lays it, the plate on the
/// table, the camera rendered from the true mount.
CameraCalibration CalibrateInTwin(const scene::Scene& scene, uint64_t seed,
                                  const std::filesystem::path& out);

}  // namespace kittwin::bench
