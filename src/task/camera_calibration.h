// The camera calibration procedure, written against the hw contracts and the Motion port only,
// so that the same code runs on the twin and on the real cell: the arm visits `poses` camera
// views of a chessboard lying on the table (heights above the plate, tilts up to tilt_max),
// each a planned, collision-checked move; each view's colour frame gives the board's corners;
// then intrinsics and the hand-eye mount X_FC (vision/board_calibration.h). Metres, radians,
// frame W. A view the planner or the arm cannot reach, or without the whole board, is skipped
// and counted; nothing here throws for an expected outcome.
#pragma once

#include <string>
#include <vector>

#include "common/rng.h"
#include "hw/arm.h"
#include "hw/rgbd_camera.h"
#include "task/cell_description.h"
#include "task/motion.h"
#include "vision/board_calibration.h"

namespace kittwin::task {

struct CalibrationPlan {
  vision::BoardGeometry board;
  Pose X_WP = Pose::Identity();  // where the board was laid (its face centre, z up), roughly
  int poses = 15;
  double height_min_m = 0.45, height_max_m = 0.65;  // camera above the board's face
  double tilt_max_rad = 0.44;                       // view direction from the vertical
  double settle_s = 0.5;                            // wait after each move before the capture
};

/// The camera poses X_WC of the plan, looking at points near the board's centre from heights
/// and tilts drawn from `rng` (azimuths spread around the board, image roll within 30 deg).
std::vector<Pose> CalibrationViewPoses(const CalibrationPlan& plan, Rng& rng);

struct CalibrationRun {
  std::vector<Pose> X_WC_planned;       // every view asked for
  std::vector<int> used;                // index into X_WC_planned of each view in `views`
  std::vector<vision::BoardView> views;  // the views with the whole board
  int plan_failures = 0, arm_failures = 0, not_found = 0;
  DepthFrame first_frame;               // the first view's frame (for a picture), if any
  vision::BoardCalibration result;
};

/// Runs the plan from the arm's current configuration. `cell` gives the nominal mount X_FC
/// (to aim the camera) and intrinsics (the first guess); `rng` draws the views and the
/// planner's seeds. `clock` may be null (no settling wait).
CalibrationRun RunCalibration(const CalibrationPlan& plan, const CellDescription& cell,
                              hw::Arm& arm, hw::RgbdCamera& camera, hw::Clock* clock,
                              Motion& motion, Rng rng);

}  // namespace kittwin::task
